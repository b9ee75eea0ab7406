/*---------------------------------------------------------------------------*\
Description
    gf::PeakRatioFilter: rejects valid vectors whose correlation peak ratio
    (first/second peak) is below `threshold`. threshold <= 1 disables it
    (the ratio is never below 1).

Usage
    std::size_t n = gf::PeakRatioFilter(1.3).apply(field);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/VectorField.hpp"

namespace gf
{

class PeakRatioFilter
{
public:
    explicit PeakRatioFilter(double threshold = 0.0) : threshold_(threshold) {}
    std::size_t apply(VectorField& field) const;

private:
    double threshold_;
};

} // namespace gf
