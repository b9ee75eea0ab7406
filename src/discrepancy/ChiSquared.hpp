/*---------------------------------------------------------------------------*\
Description
    Distribution functions used by the detection and naming tests: the
    χ² survival function (regularised upper incomplete gamma, series and
    continued fraction as in Numerical Recipes §6.2), the standard normal
    quantile, and a scaled χ² (c·χ²_ν) matched to the mean and variance of
    a simulated null distribution (Satterthwaite 1946).

Usage
    double p = gf::chiSquaredSurvival(x, 10);          // P(χ²_10 > x)
    double z = gf::normalQuantile(0.995);               // 2.5758
    gf::ScaledChiSquared null = gf::ScaledChiSquared::match(samples);
    double p2 = null.survival(x);
\*---------------------------------------------------------------------------*/
#pragma once

#include <vector>

namespace gf
{

//- Regularised upper incomplete gamma Q(a, x)
double gammaQ(double a, double x);

//- P(χ²_dof > x)
double chiSquaredSurvival(double x, double dof);

//- Φ^{-1}(p), 0 < p < 1
double normalQuantile(double p);

struct ScaledChiSquared
{
    double scale = 1.0;   //!< c
    double dof = 1.0;     //!< ν

    double mean() const { return scale*dof; }
    double survival(double x) const;

    //- c and ν with c ν = mean and 2 c² ν = variance of the samples
    static ScaledChiSquared match(const std::vector<double>& samples);
};

} // namespace gf
