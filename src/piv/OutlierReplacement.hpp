/*---------------------------------------------------------------------------*\
Description
    gf::OutlierReplacement: fills rejected vectors by interpolation from their
    neighbours, layer by layer inwards (each pass gives every rejected vector
    touching known ones the mean of its known 3x3 neighbours), then relaxes
    the filled values a few Laplace sweeps so that holes are smooth. Filled
    vectors are flagged `replaced`; rejected vectors that no known vector can
    reach (e.g. a texture-free image) become `masked` with u = v = NaN.
    Masked vectors are never used and never filled.

Usage
    gf::OutlierReplacement().apply(field);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/VectorField.hpp"

namespace gf
{

class OutlierReplacement
{
public:
    explicit OutlierReplacement(int smoothingSweeps = 10) : sweeps_(smoothingSweeps) {}
    //- Returns the number of vectors replaced
    std::size_t apply(VectorField& field) const;

private:
    int sweeps_;
};

} // namespace gf
