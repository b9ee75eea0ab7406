/*---------------------------------------------------------------------------*\
Description
    gf::GlobalStdFilter: rejects valid vectors farther than `threshold`
    standard deviations from the mean of the valid vectors, per component
    (PIVlab's "stdev filter", default 7 there too). threshold <= 0 disables it.

Usage
    std::size_t n = gf::GlobalStdFilter(7.0).apply(field);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/VectorField.hpp"

namespace gf
{

class GlobalStdFilter
{
public:
    explicit GlobalStdFilter(double threshold = 7.0) : threshold_(threshold) {}
    std::size_t apply(VectorField& field) const;

private:
    double threshold_;
};

} // namespace gf
