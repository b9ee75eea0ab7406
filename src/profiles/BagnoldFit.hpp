/*---------------------------------------------------------------------------*\
Description
    Fit of the Bagnold velocity profile of a steady dense flow down a rough
    incline,

        v(z) = A (h^{3/2} - (h - z)^{3/2}),   0 <= z <= h,

    z the height above the base (baseTop), h the flow depth, A a prefactor
    [m^-1/2 s^-1]. For a given h the best A is linear least squares; h is
    found by a scan of [max z, 4 max z] refined by golden-section search on
    the residual. R^2 is the centred coefficient of determination
    1 - SSres/sum((v - mean v)^2). Non-finite points are skipped.

Usage
    gf::BagnoldFit fit = gf::BagnoldFit::fit(zAboveBase, vx);
    EXPECT_GE(fit.r2, 0.95);
    double v = fit.velocity(z);
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <vector>

namespace gf
{

struct BagnoldFit
{
    double prefactor = 0;   //!< A [m^-1/2 s^-1]
    double depth = 0;       //!< h [m]
    double r2 = 0;
    std::size_t points = 0;

    double velocity(double z) const;

    //- Throws gf::Error with fewer than 3 finite points or no positive height
    static BagnoldFit fit(const std::vector<double>& z, const std::vector<double>& v);
};

} // namespace gf
