/*---------------------------------------------------------------------------*\
Description
    χ² and normal distribution functions (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/ChiSquared.hpp"

#include "caseDict/Error.hpp"

#include <cmath>
#include <limits>

namespace gf
{

double gammaQ(double a, double x)
{
    if (!(a > 0.0))
    {
        throw Error("gammaQ needs a > 0");
    }
    if (x <= 0.0)
    {
        return 1.0;
    }
    const double logPrefactor = -x + a*std::log(x) - std::lgamma(a);
    if (x < a + 1.0)
    {
        // series for P(a, x)
        double term = 1.0/a, sum = term;
        for (int n = 1; n < 1000; ++n)
        {
            term *= x/(a + n);
            sum += term;
            if (std::abs(term) < std::abs(sum)*1e-15) break;
        }
        return std::max(0.0, 1.0 - sum*std::exp(logPrefactor));
    }
    // Lentz continued fraction for Q(a, x)
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0/tiny, d = 1.0/b, h = d;
    for (int i = 1; i < 1000; ++i)
    {
        const double an = -i*(i - a);
        b += 2.0;
        d = an*d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an/c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0/d;
        const double delta = d*c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-15) break;
    }
    return std::exp(logPrefactor)*h;
}


double chiSquaredSurvival(double x, double dof)
{
    return gammaQ(0.5*dof, 0.5*x);
}


double normalQuantile(double p)
{
    if (!(p > 0.0 && p < 1.0))
    {
        throw Error("normalQuantile needs 0 < p < 1");
    }
    double lo = -40.0, hi = 40.0;
    for (int i = 0; i < 200; ++i)
    {
        const double mid = 0.5*(lo + hi);
        const double cdf = 0.5*std::erfc(-mid/std::sqrt(2.0));
        (cdf < p ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


double ScaledChiSquared::survival(double x) const
{
    return chiSquaredSurvival(x/scale, dof);
}


ScaledChiSquared ScaledChiSquared::match(const std::vector<double>& samples)
{
    if (samples.size() < 10)
    {
        throw Error("a null distribution needs at least 10 samples");
    }
    double mean = 0.0;
    for (double s : samples) mean += s;
    mean /= samples.size();
    double variance = 0.0;
    for (double s : samples) variance += (s - mean)*(s - mean);
    variance /= samples.size() - 1;
    ScaledChiSquared null;
    if (!(mean > 0.0) || !(variance > 0.0))
    {
        null.scale = std::max(mean, std::numeric_limits<double>::min());
        null.dof = 1.0;
        return null;
    }
    null.scale = variance/(2.0*mean);
    null.dof = 2.0*mean*mean/variance;
    return null;
}

} // namespace gf
