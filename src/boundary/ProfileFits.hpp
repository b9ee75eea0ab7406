/*---------------------------------------------------------------------------*\
Description
    The two fits of the zone classification (paper §2.5, Fig 3): a straight
    line for the true substrate, u = a + b z, and an exponential rise for the
    buffer zone, u = c + A exp(k (z - z0)) with A >= 0 and k > 0 (z0 is the
    lowest height of the fitted points). Both are weighted least squares
    (weights 1/sigma^2, or 1 when no sigma is given). The exponential rate k
    is found by a 1-D search on a log grid refined by golden sections; for a
    given k, c and A are linear.

Usage
    std::vector<std::size_t> points{0, 1, 2, 3};           // indices fitted
    gf::LineFit line = gf::fitLine(z, u, weight, points);
    double r = u[4] - line(z[4]);
    gf::ExponentialFit e = gf::fitExponential(z, u, weight, points);
    double R2 = e.rSquared;  double curvature = e.chordDeviation(zLow, zHigh);
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <vector>

namespace gf
{

struct LineFit
{
    double intercept = 0.0;
    double slope = 0.0;

    double operator()(double z) const { return intercept + slope*z; }
};

struct ExponentialFit
{
    double offset = 0.0;      //!< c
    double amplitude = 0.0;   //!< A (>= 0)
    double rate = 0.0;        //!< k [1/length] (> 0)
    double z0 = 0.0;
    double rSquared = 0.0;    //!< unweighted, over the fitted points

    double operator()(double z) const;
    //- Largest distance between the curve and its chord over [zLow, zHigh]:
    //  how far the fitted rise is from a straight line
    double chordDeviation(double zLow, double zHigh) const;
};

//- Weighted line through the points whose indices are in `include`
LineFit fitLine(const std::vector<double>& z, const std::vector<double>& u,
                const std::vector<double>& weight, const std::vector<std::size_t>& include);

ExponentialFit fitExponential(const std::vector<double>& z, const std::vector<double>& u,
                              const std::vector<double>& weight,
                              const std::vector<std::size_t>& include);

} // namespace gf
