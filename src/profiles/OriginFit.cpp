#include "profiles/OriginFit.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace gf
{

namespace
{

void finitePairs(const std::vector<double>& x, const std::vector<double>& y,
                 std::vector<double>& fx, std::vector<double>& fy)
{
    if (x.size() != y.size())
    {
        throw Error("fit through the origin: " + std::to_string(x.size()) + " x values but "
                    + std::to_string(y.size()) + " y values");
    }
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        if (std::isfinite(x[i]) && std::isfinite(y[i]))
        {
            fx.push_back(x[i]);
            fy.push_back(y[i]);
        }
    }
}

double slopeOf(const std::vector<double>& x, const std::vector<double>& y)
{
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        sxy += x[i]*y[i];
        sxx += x[i]*x[i];
    }
    return sxx > 0 ? sxy/sxx : NAN;
}

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    const double rank = p*(v.size() - 1);
    const std::size_t lo = std::size_t(std::floor(rank));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (rank - lo)*(v[hi] - v[lo]);
}

} // namespace


double OriginFit::shareWithin
(
    const std::vector<double>& x, const std::vector<double>& y, double slope, double fraction
)
{
    std::vector<double> fx, fy;
    finitePairs(x, y, fx, fy);
    if (fx.empty())
    {
        return NAN;
    }
    std::size_t inside = 0;
    for (std::size_t i = 0; i < fx.size(); ++i)
    {
        const double predicted = slope*fx[i];
        if (std::abs(fy[i] - predicted) <= fraction*std::abs(predicted))
        {
            ++inside;
        }
    }
    return double(inside)/double(fx.size());
}


OriginFit OriginFit::fit(const std::vector<double>& x, const std::vector<double>& y)
{
    std::vector<double> fx, fy;
    finitePairs(x, y, fx, fy);
    if (fx.size() < 2)
    {
        throw Error("fit through the origin needs at least 2 finite pairs, got "
                    + std::to_string(fx.size()));
    }
    OriginFit f;
    f.points = fx.size();
    f.slope = slopeOf(fx, fy);
    if (!std::isfinite(f.slope))
    {
        throw Error("fit through the origin: every x is zero");
    }
    double ssRes = 0, syy = 0, my = 0;
    for (double v : fy)
    {
        my += v/fy.size();
    }
    double ssTot = 0;
    for (std::size_t i = 0; i < fx.size(); ++i)
    {
        const double r = fy[i] - f.slope*fx[i];
        ssRes += r*r;
        syy += fy[i]*fy[i];
        ssTot += (fy[i] - my)*(fy[i] - my);
    }
    f.r2 = syy > 0 ? 1.0 - ssRes/syy : NAN;
    f.r2Centred = ssTot > 0 ? 1.0 - ssRes/ssTot : NAN;
    f.within10 = shareWithin(fx, fy, f.slope, 0.10);
    f.within20 = shareWithin(fx, fy, f.slope, 0.20);
    f.ciLow = f.ciHigh = NAN;
    return f;
}


void OriginFit::bootstrap
(
    const std::vector<double>& x, const std::vector<double>& y, OriginFit& fit,
    int resamples, std::uint64_t seed
)
{
    std::vector<double> fx, fy;
    finitePairs(x, y, fx, fy);
    if (fx.size() < 2 || resamples < 10)
    {
        throw Error("bootstrap needs at least 2 finite pairs and 10 resamples");
    }
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::size_t> pick(0, fx.size() - 1);
    std::vector<double> slopes;
    slopes.reserve(resamples);
    std::vector<double> bx(fx.size()), by(fx.size());
    for (int r = 0; r < resamples; ++r)
    {
        for (std::size_t i = 0; i < fx.size(); ++i)
        {
            const std::size_t k = pick(rng);
            bx[i] = fx[k];
            by[i] = fy[k];
        }
        const double s = slopeOf(bx, by);
        if (std::isfinite(s))
        {
            slopes.push_back(s);
        }
    }
    fit.ciLow = percentile(slopes, 0.025);
    fit.ciHigh = percentile(slopes, 0.975);
}

} // namespace gf
