/*---------------------------------------------------------------------------*\
Description
    gf::NormalisedMedianTest: the universal outlier detection of Westerweel &
    Scarano (2005). For each valid vector, with the valid vectors of its
    neighbourhood (3x3 or 5x5, the centre excluded):
        r = |u0 - median(u_i)| / (median(|u_i - median(u_i)|) + epsilon)
    per component; the vector is rejected when sqrt(r_u^2 + r_v^2) > threshold
    (components combined as PIVlab does). All residuals are computed from the
    field as given, then the flags are set (the test does not cascade).

    Property      | Description                          | Default
    threshold     | rejection level of r                 | 2
    epsilon       | acceptable fluctuation level [px]    | 0.1
    neighbourhood | 3 (3x3) or 5 (5x5)                   | 3

Usage
    gf::NormalisedMedianTest test(2.0, 0.1, 3);
    std::size_t nRejected = test.apply(field);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/VectorField.hpp"

namespace gf
{

class NormalisedMedianTest
{
public:
    static constexpr double defaultEpsilon = 0.1;   // px, Westerweel & Scarano 2005

    NormalisedMedianTest(double threshold = 2.0, double epsilon = defaultEpsilon,
                         int neighbourhood = 3);

    //- Residual r of vector k (NaN when it has fewer than 3 valid neighbours)
    double residual(const VectorField& field, int i, int j) const;

    //- Mark valid vectors that fail as rejected; returns how many
    std::size_t apply(VectorField& field) const;

private:
    double threshold_;
    double epsilon_;
    int radius_;
};

} // namespace gf
