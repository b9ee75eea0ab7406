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


double betaIncomplete(double a, double b, double x)
{
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    // continued fraction (modified Lentz), on the side where it converges fast
    auto fraction = [](double a, double b, double x)
    {
        constexpr double tiny = 1e-300;
        double c = 1.0, d = 1.0 - (a + b)*x/(a + 1.0);
        if (std::abs(d) < tiny) d = tiny;
        d = 1.0/d;
        double h = d;
        for (int m = 1; m <= 500; ++m)
        {
            const double m2 = 2.0*m;
            double aa = m*(b - m)*x/((a - 1.0 + m2)*(a + m2));
            d = 1.0 + aa*d; if (std::abs(d) < tiny) d = tiny;
            c = 1.0 + aa/c; if (std::abs(c) < tiny) c = tiny;
            d = 1.0/d; h *= d*c;
            aa = -(a + m)*(a + b + m)*x/((a + m2)*(a + 1.0 + m2));
            d = 1.0 + aa*d; if (std::abs(d) < tiny) d = tiny;
            c = 1.0 + aa/c; if (std::abs(c) < tiny) c = tiny;
            d = 1.0/d;
            const double delta = d*c;
            h *= delta;
            if (std::abs(delta - 1.0) < 1e-14) break;
        }
        return h;
    };
    const double logFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b)
                          + a*std::log(x) + b*std::log1p(-x);
    if (x < (a + 1.0)/(a + b + 2.0)) return std::exp(logFront)*fraction(a, b, x)/a;
    return 1.0 - std::exp(logFront)*fraction(b, a, 1.0 - x)/b;
}


double ScaledChiSquared::survival(double x) const
{
    if (denominatorDof > 0.0)
    {
        // P(c ν F > x) = P(F > f) = I_{ν₂/(ν₂ + ν f)}(ν₂/2, ν/2), f = x/(c ν)
        if (x <= 0.0) return 1.0;
        const double f = x/(scale*dof);
        return betaIncomplete(0.5*denominatorDof, 0.5*dof, denominatorDof/(denominatorDof + dof*f));
    }
    return chiSquaredSurvival(x/scale, dof);
}


double ScaledChiSquared::criticalValue(double p) const
{
    if (!(p > 0.0 && p < 1.0))
    {
        throw Error("a critical value needs 0 < p < 1");
    }
    // survival falls from 1 to 0 over x > 0; bracket in powers of 2 of the mean
    double lo = mean() > 0.0 ? mean() : 1.0, hi = lo;
    while (survival(lo) < p) lo *= 0.5;
    while (survival(hi) > p) hi *= 2.0;
    for (int i = 0; i < 60 && hi > lo*(1.0 + 1e-12); ++i)
    {
        const double mid = std::sqrt(lo*hi);
        (survival(mid) > p ? lo : hi) = mid;
    }
    return std::sqrt(lo*hi);
}


ScaledChiSquared ScaledChiSquared::matchWithEstimatedNoise(const std::vector<double>& samples, double dof)
{
    const ScaledChiSquared plain = match(samples);
    const double mean = plain.mean(), variance = 2.0*plain.scale*plain.scale*plain.dof;
    const double R = variance/(mean*mean);
    if (!(dof > 0.0)) return plain;
    if (!(R*dof > 2.0 + 1e-6))
    {
        // a quadratic form of ν normal variates varies at least as much as a χ²_ν
        // (var/mean² ≥ 2/ν, equal when its weights are equal): samples that vary
        // less do so by their own scatter, which must not lighten the tail
        ScaledChiSquared null;
        null.dof = dof;
        null.scale = mean/dof;
        return null;
    }
    // var/mean² of c ν F(ν, ν₂) = 2 (ν + ν₂ - 2)/(ν (ν₂ - 4))
    ScaledChiSquared null;
    null.dof = dof;
    null.denominatorDof = (4.0*R*dof + 2.0*dof - 4.0)/(R*dof - 2.0);
    null.scale = mean*(null.denominatorDof - 2.0)/(dof*null.denominatorDof);
    return null;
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
