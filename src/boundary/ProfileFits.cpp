/*---------------------------------------------------------------------------*\
Description
    Weighted line and exponential-rise fits of ProfileFits.hpp.
\*---------------------------------------------------------------------------*/
#include "boundary/ProfileFits.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gf
{

namespace
{

// Range of the exponential rate searched, as k times the extent of the fitted
// points: from a curve indistinguishable from a line to a 40-fold e-folding.
constexpr double minRateTimesExtent = 1e-3;
constexpr double maxRateTimesExtent = 40.0;
constexpr int rateGridPoints = 64;
constexpr int goldenIterations = 40;

struct LinearInExponential
{
    double offset = 0.0, amplitude = 0.0, residual = 0.0;
};

// For a fixed rate, u = c + A phi with phi = exp(k (z - z0)) is linear in c, A.
LinearInExponential solveForRate
(
    const std::vector<double>& z, const std::vector<double>& u, const std::vector<double>& w,
    const std::vector<std::size_t>& include, double z0, double rate
)
{
    double sw = 0, sp = 0, spp = 0, su = 0, spu = 0;
    for (std::size_t i : include)
    {
        const double p = std::exp(rate*(z[i] - z0));
        sw += w[i]; sp += w[i]*p; spp += w[i]*p*p; su += w[i]*u[i]; spu += w[i]*p*u[i];
    }
    LinearInExponential s;
    const double det = sw*spp - sp*sp;
    if (det > 1e-300*std::max(1.0, sw*spp))
    {
        s.amplitude = (sw*spu - sp*su)/det;
        s.offset = (su - s.amplitude*sp)/sw;
    }
    if (!(s.amplitude > 0.0))  // a falling or flat curve is no exponential rise
    {
        s.amplitude = 0.0;
        s.offset = su/sw;
    }
    for (std::size_t i : include)
    {
        const double r = u[i] - s.offset - s.amplitude*std::exp(rate*(z[i] - z0));
        s.residual += w[i]*r*r;
    }
    return s;
}

} // namespace


LineFit fitLine
(
    const std::vector<double>& z, const std::vector<double>& u,
    const std::vector<double>& weight, const std::vector<std::size_t>& include
)
{
    if (include.empty())
    {
        throw Error("a line fit needs at least one point");
    }
    double sw = 0, sz = 0, szz = 0, su = 0, szu = 0;
    for (std::size_t i : include)
    {
        const double w = weight[i];
        sw += w; sz += w*z[i]; szz += w*z[i]*z[i]; su += w*u[i]; szu += w*z[i]*u[i];
    }
    LineFit fit;
    const double det = sw*szz - sz*sz;
    if (include.size() >= 2 && det > 1e-12*sw*szz)
    {
        fit.slope = (sw*szu - sz*su)/det;
        fit.intercept = (su - fit.slope*sz)/sw;
    }
    else
    {
        fit.intercept = su/sw;
    }
    return fit;
}


double ExponentialFit::operator()(double z) const
{
    return offset + amplitude*std::exp(rate*(z - z0));
}


double ExponentialFit::chordDeviation(double zLow, double zHigh) const
{
    const double fLow = (*this)(zLow), fHigh = (*this)(zHigh);
    double deviation = 0.0;
    constexpr int samples = 64;
    for (int s = 1; s < samples; ++s)
    {
        const double t = double(s)/samples;
        const double z = zLow + t*(zHigh - zLow);
        deviation = std::max(deviation, std::abs(fLow + t*(fHigh - fLow) - (*this)(z)));
    }
    return deviation;
}


ExponentialFit fitExponential
(
    const std::vector<double>& z, const std::vector<double>& u,
    const std::vector<double>& weight, const std::vector<std::size_t>& include
)
{
    if (include.size() < 3)
    {
        throw Error("an exponential fit needs at least 3 points, got "
                    + std::to_string(include.size()));
    }
    double zLow = std::numeric_limits<double>::max(), zHigh = -zLow;
    for (std::size_t i : include)
    {
        zLow = std::min(zLow, z[i]);
        zHigh = std::max(zHigh, z[i]);
    }
    const double extent = zHigh - zLow;
    if (!(extent > 0.0))
    {
        throw Error("an exponential fit needs points at different heights");
    }

    // Grid on log(rate), then golden sections around the best grid point
    const double logLow = std::log(minRateTimesExtent/extent);
    const double logHigh = std::log(maxRateTimesExtent/extent);
    const double step = (logHigh - logLow)/(rateGridPoints - 1);
    auto cost = [&](double logRate)
    {
        return solveForRate(z, u, weight, include, zLow, std::exp(logRate)).residual;
    };
    int best = 0;
    double bestCost = std::numeric_limits<double>::max();
    for (int g = 0; g < rateGridPoints; ++g)
    {
        const double c = cost(logLow + g*step);
        if (c < bestCost) { bestCost = c; best = g; }
    }
    double a = logLow + std::max(best - 1, 0)*step;
    double b = logLow + std::min(best + 1, rateGridPoints - 1)*step;
    const double ratio = 0.5*(std::sqrt(5.0) - 1.0);
    double x1 = b - ratio*(b - a), x2 = a + ratio*(b - a);
    double f1 = cost(x1), f2 = cost(x2);
    for (int it = 0; it < goldenIterations; ++it)
    {
        if (f1 < f2) { b = x2; x2 = x1; f2 = f1; x1 = b - ratio*(b - a); f1 = cost(x1); }
        else         { a = x1; x1 = x2; f1 = f2; x2 = a + ratio*(b - a); f2 = cost(x2); }
    }
    double logRate = 0.5*(a + b);
    if (bestCost < cost(logRate)) logRate = logLow + best*step;

    ExponentialFit fit;
    fit.z0 = zLow;
    fit.rate = std::exp(logRate);
    const LinearInExponential s = solveForRate(z, u, weight, include, zLow, fit.rate);
    fit.offset = s.offset;
    fit.amplitude = s.amplitude;

    double mean = 0.0;
    for (std::size_t i : include) mean += u[i];
    mean /= double(include.size());
    double ssRes = 0.0, ssTot = 0.0;
    for (std::size_t i : include)
    {
        ssRes += (u[i] - fit(z[i]))*(u[i] - fit(z[i]));
        ssTot += (u[i] - mean)*(u[i] - mean);
    }
    fit.rSquared = ssTot > 0.0 ? 1.0 - ssRes/ssTot : 0.0;
    return fit;
}

} // namespace gf
