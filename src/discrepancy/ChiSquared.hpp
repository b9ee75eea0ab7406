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

//- Regularised incomplete beta function I_x(a, b)
double betaIncomplete(double a, double b, double x);

struct ScaledChiSquared
{
    double scale = 1.0;   //!< c
    double dof = 1.0;     //!< ν
    //- ν₂ > 0: the heavier tail of a χ² divided by an estimated variance,
    //  c·χ²_ν/(χ²_ν₂/ν₂) (c ν F(ν, ν₂)); 0: the plain c χ²_ν
    double denominatorDof = 0.0;

    double mean() const
    {
        return denominatorDof > 2.0 ? scale*dof*denominatorDof/(denominatorDof - 2.0) : scale*dof;
    }
    double survival(double x) const;
    //- The x whose survival is p (0 < p < 1), by bisection in log x
    double criticalValue(double p) const;

    //- c and ν with c ν = mean and 2 c² ν = variance of the samples
    static ScaledChiSquared match(const std::vector<double>& samples);

    //- A statistic with `dof` degrees of freedom whitened by an estimated noise:
    //  c and ν₂ of c ν F(ν, ν₂) from the samples' mean and variance (ν fixed), whose
    //  tail is heavier than a χ² of the same two moments; c χ²_ν (c from the mean)
    //  when the samples vary no more than a χ²_ν, whose tail is the lightest such a
    //  statistic has (a lighter one would be the samples' scatter)
    static ScaledChiSquared matchWithEstimatedNoise(const std::vector<double>& samples, double dof);
};

} // namespace gf
