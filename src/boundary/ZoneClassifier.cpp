/*---------------------------------------------------------------------------*\
Description
    Zone classification of one velocity profile; the rules are in
    ZoneClassifier.hpp.
\*---------------------------------------------------------------------------*/
#include "boundary/ZoneClassifier.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace gf
{

namespace
{

struct SortedProfile
{
    std::vector<double> z, u, weight;
};

SortedProfile validPoints(const VelocityProfile& p)
{
    if (p.u.size() != p.z.size() || (!p.sigma.empty() && p.sigma.size() != p.z.size()))
    {
        std::ostringstream msg;
        msg << "velocity profile arrays differ in length: z " << p.z.size() << ", u "
            << p.u.size() << ", sigma " << p.sigma.size();
        throw Error(msg.str());
    }
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < p.z.size(); ++i)
    {
        if (std::isfinite(p.z[i]) && std::isfinite(p.u[i])) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.z[a] < p.z[b]; });
    SortedProfile s;
    for (std::size_t i : order)
    {
        s.z.push_back(p.z[i]);
        s.u.push_back(p.u[i]);
        const bool hasSigma = !p.sigma.empty() && std::isfinite(p.sigma[i]) && p.sigma[i] > 0.0;
        s.weight.push_back(hasSigma ? 1.0/(p.sigma[i]*p.sigma[i]) : 1.0);
    }
    if (!p.sigma.empty())
    {
        // Points without a usable sigma get the median weight, not an arbitrary one
        std::vector<double> known;
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            const double sg = p.sigma[order[k]];
            if (std::isfinite(sg) && sg > 0.0) known.push_back(s.weight[k]);
        }
        if (!known.empty())
        {
            std::nth_element(known.begin(), known.begin() + known.size()/2, known.end());
            const double median = known[known.size()/2];
            for (std::size_t k = 0; k < order.size(); ++k)
            {
                const double sg = p.sigma[order[k]];
                if (!(std::isfinite(sg) && sg > 0.0)) s.weight[k] = median;
            }
        }
    }
    return s;
}

double median3(double a, double b, double c)
{
    return std::max(std::min(a, b), std::min(std::max(a, b), c));
}

// Grows a zone whose fit is given by `fitOf(points)`: starting from the
// points [first, seedEnd), adds the points below `limit` one by one. A point
// within `threshold` of the zone's fit joins it; so does a point that the fit
// of the zone plus that point brings within threshold of every point (an early
// fit of few points extrapolates poorly). Otherwise the point departs, and the
// zone ends there when the departure persists for `persistence` points.
// Returns the index of the last point of the zone; `fit` is left as the fit of
// the zone's points (isolated outliers excluded).
template<class Fit, class FitOf>
std::size_t growZone
(
    const SortedProfile& p, std::size_t first, std::size_t seedEnd, std::size_t limit,
    double threshold, int persistence, const FitOf& fitOf, Fit& fit
)
{
    std::vector<std::size_t> points(seedEnd - first);
    std::iota(points.begin(), points.end(), first);
    fit = fitOf(points);
    auto within = [&](const Fit& f, std::size_t i) { return std::abs(p.u[i] - f(p.z[i])) <= threshold; };
    std::size_t last = seedEnd - 1;
    for (std::size_t k = seedEnd; k < limit; ++k)
    {
        points.push_back(k);
        if (within(fit, k))
        {
            fit = fitOf(points);
            last = k;
            continue;
        }
        const Fit refit = fitOf(points);
        if (std::all_of(points.begin(), points.end(), [&](std::size_t i) { return within(refit, i); }))
        {
            fit = refit;
            last = k;
            continue;
        }
        points.pop_back();
        bool persistent = true;
        for (std::size_t q = k + 1; q < k + std::size_t(persistence) && q < limit; ++q)
        {
            if (within(fit, q))
            {
                persistent = false;
                break;
            }
        }
        if (persistent) break;
        last = k;   // an isolated outlier: inside the zone, outside its fit
    }
    return last;
}

double midpointAbove(const SortedProfile& p, std::size_t last)
{
    return last + 1 < p.z.size() ? 0.5*(p.z[last] + p.z[last + 1]) : p.z[last];
}

} // namespace


ZoneClassifier::ZoneClassifier(double threshold, int persistence, int minBufferPoints)
:
    threshold_(threshold),
    persistence_(persistence),
    minBufferPoints_(minBufferPoints)
{
    if (!(threshold > 0.0))
    {
        std::ostringstream msg;
        msg << "boundary: threshold " << threshold
            << " must be > 0 (the paper uses the PIV error floor, " << pivErrorFloor << " px/frame)";
        throw Error(msg.str()).forKeyword("threshold");
    }
    if (persistence < 1)
    {
        throw Error("boundary: persistence " + std::to_string(persistence) + " must be >= 1")
            .forKeyword("persistence");
    }
    if (minBufferPoints < 2)
    {
        throw Error("boundary: minBufferPoints " + std::to_string(minBufferPoints)
                    + " must be >= 2").forKeyword("minBufferPoints");
    }
}


ZoneProfile ZoneClassifier::operator()(const VelocityProfile& profile) const
{
    const SortedProfile p = validPoints(profile);
    const std::size_t n = p.z.size();
    constexpr std::size_t minSubstratePoints = 3;
    if (n < minSubstratePoints + 1)
    {
        throw Error("velocity profile has " + std::to_string(n)
                    + " valid points; the zone classification needs at least 4");
    }

    ZoneProfile zones;

    // 1. The maximum, on the 3-point running median
    std::vector<double> smooth(n);
    smooth[0] = std::min(p.u[0], p.u[1]);
    smooth[n - 1] = std::min(p.u[n - 1], p.u[n - 2]);
    for (std::size_t i = 1; i + 1 < n; ++i) smooth[i] = median3(p.u[i - 1], p.u[i], p.u[i + 1]);
    const std::size_t iMax = std::max_element(smooth.begin(), smooth.end()) - smooth.begin();
    const double uMax = smooth[iMax];

    // 2. True substrate: a line from the base
    auto lineOf = [&](const std::vector<std::size_t>& pts) { return fitLine(p.z, p.u, p.weight, pts); };
    const std::size_t substrateEnd = growZone(p, 0, minSubstratePoints, n, threshold_, persistence_,
                                              lineOf, zones.substrateFit);
    if (substrateEnd >= iMax || substrateEnd + 1 >= n)
    {
        // One line from the base to the top: nothing moves above the error floor
        zones.substrateTop = p.z[substrateEnd];
        zones.bufferTop = zones.substrateTop;
        zones.flowTop = zones.substrateTop;
        return zones;
    }
    zones.hasFlow = true;
    zones.substrateTop = midpointAbove(p, substrateEnd);
    zones.maxVelocity = uMax;
    zones.maxVelocityHeight = p.z[iMax];

    // 3. Buffer zone: an exponential rise anchored on the last substrate point
    std::size_t bufferEnd = substrateEnd;
    const std::size_t seedEnd = substrateEnd + std::size_t(minBufferPoints_) + 1;
    if (seedEnd <= iMax)
    {
        auto exponentialOf = [&](const std::vector<std::size_t>& pts)
        {
            return fitExponential(p.z, p.u, p.weight, pts);
        };
        std::vector<std::size_t> seed(seedEnd - substrateEnd);
        std::iota(seed.begin(), seed.end(), substrateEnd);
        const ExponentialFit seedFit = exponentialOf(seed);
        bool seedFits = seedFit.amplitude > 0.0;
        for (std::size_t i : seed) seedFits = seedFits && std::abs(p.u[i] - seedFit(p.z[i])) <= threshold_;

        if (seedFits)
        {
            ExponentialFit fit;
            const std::size_t end = growZone(p, substrateEnd, seedEnd, iMax, threshold_, persistence_,
                                             exponentialOf, fit);
            if (fit.amplitude > 0.0 && fit.chordDeviation(p.z[substrateEnd], p.z[end]) > threshold_)
            {
                bufferEnd = end;
                zones.hasBuffer = true;
                zones.bufferFit = fit;
                zones.bufferRSquared = fit.rSquared;
            }
        }
    }
    zones.bufferTop = zones.hasBuffer ? midpointAbove(p, bufferEnd) : zones.substrateTop;

    // 4. Flow zone up to the last point before the velocity drops below the maximum
    std::size_t flowEnd = iMax;
    for (std::size_t k = iMax + 1; k < n; ++k)
    {
        if (p.u[k] >= uMax - threshold_)
        {
            flowEnd = k;
            continue;
        }
        bool persistent = true;
        for (std::size_t q = k + 1; q < k + std::size_t(persistence_) && q < n; ++q)
        {
            if (p.u[q] >= uMax - threshold_) { persistent = false; break; }
        }
        if (persistent) break;
        flowEnd = k;
    }
    zones.flowTop = midpointAbove(p, flowEnd);

    double sum = 0.0;
    for (std::size_t i = substrateEnd + 1; i <= flowEnd; ++i) sum += p.u[i];
    zones.flowVelocity = sum/double(flowEnd - substrateEnd);
    return zones;
}

} // namespace gf
