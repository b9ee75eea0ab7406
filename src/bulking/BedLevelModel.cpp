/*---------------------------------------------------------------------------*\
Description
    Bed-level prediction and calibration (BedLevelModel.hpp).
\*---------------------------------------------------------------------------*/
#include "bulking/BedLevelModel.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gf
{

BedLevelPrediction predictBedLevel
(
    const ErosionLaw& law, const FlowSeries& series, const DebulkingTerm& debulking
)
{
    const std::size_t n = series.size();
    if (series.acceleration.size() != n)
    {
        throw Error("bulking: the flow series has no acceleration (call differentiate)");
    }
    BedLevelPrediction p;
    p.erosionDepth.resize(n);
    double depth = 0.0;
    if (!series.observedErosion.empty() && std::isfinite(series.observedErosion[0]))
    {
        depth = series.observedErosion[0];
    }
    double previousRate = n ? law.erosionRate(series.state(0)) : 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (i > 0)
        {
            const double rate = law.erosionRate(series.state(i));
            const double dt = series.time[i] - series.time[i - 1];
            const bool bulked = depth > 0.0;
            const double kPrevious = bulked ? debulking.relaxation(series.state(i - 1)) : 0.0;
            const double k = bulked ? debulking.relaxation(series.state(i)) : 0.0;
            depth = (depth + 0.5*dt*(previousRate + rate) - 0.5*dt*kPrevious*depth)/(1.0 + 0.5*dt*k);
            previousRate = rate;
        }
        p.erosionDepth[i] = depth;
        p.maxErosionDepth = std::max(p.maxErosionDepth, depth);
    }
    p.bedLevel.resize(n);
    for (std::size_t i = 0; i < n; ++i) p.bedLevel[i] = series.initialBedLevel - p.erosionDepth[i];
    return p;
}


ErosionCalibration calibrateToMaxDepth
(
    ErosionLaw& law, const FlowSeries& series, const std::string& parameter, double targetMaxDepth,
    const DebulkingTerm& debulking
)
{
    const auto [low, high] = law.parameterRange(parameter);
    const bool logScale = law.logarithmicRange(parameter);
    constexpr int scanPoints = 48;
    auto at = [&](int k)
    {
        const double t = double(k)/(scanPoints - 1);
        return logScale ? std::exp(std::log(low) + t*(std::log(high) - std::log(low))) : low + t*(high - low);
    };
    auto misfit = [&](double value)
    {
        law.setParameter(parameter, value);
        return predictBedLevel(law, series, debulking).maxErosionDepth - targetMaxDepth;
    };

    ErosionCalibration c;
    c.parameter = parameter;
    c.target = targetMaxDepth;
    double bestValue = at(0), bestMisfit = std::numeric_limits<double>::max();
    double previousValue = at(0), previous = misfit(previousValue);
    bool bracketed = false;
    double a = 0, b = 0, fa = 0;
    for (int k = 0; k < scanPoints; ++k)
    {
        const double value = at(k);
        const double f = k == 0 ? previous : misfit(value);
        if (std::abs(f) < bestMisfit) { bestMisfit = std::abs(f); bestValue = value; }
        if (f == 0.0) { bracketed = true; a = b = value; fa = 0.0; break; }
        if (k > 0 && (f > 0.0) != (previous > 0.0))
        {
            bracketed = true; a = previousValue; b = value; fa = previous;
            break;
        }
        previous = f;
        previousValue = value;
    }
    if (!bracketed)
    {
        c.value = bestValue;
        law.setParameter(parameter, c.value);
        c.maxDepth = predictBedLevel(law, series, debulking).maxErosionDepth;
        c.converged = false;
        return c;
    }
    for (int it = 0; it < 200 && std::abs(b - a) > 1e-10*std::max(std::abs(a), std::abs(b)); ++it)
    {
        const double mid = logScale && a > 0.0 ? std::sqrt(a*b) : 0.5*(a + b);
        const double fm = misfit(mid);
        if (fm == 0.0) { a = b = mid; break; }
        if ((fm > 0.0) == (fa > 0.0)) { a = mid; fa = fm; }
        else b = mid;
    }
    c.value = 0.5*(a + b);
    law.setParameter(parameter, c.value);
    c.maxDepth = predictBedLevel(law, series, debulking).maxErosionDepth;
    c.converged = true;
    return c;
}


BedLevelErrors predictionErrors(const BedLevelPrediction& prediction, const FlowSeries& series)
{
    BedLevelErrors e;
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < series.observedErosion.size() && i < prediction.erosionDepth.size(); ++i)
    {
        if (!std::isfinite(series.observedErosion[i])) continue;
        const double d = prediction.erosionDepth[i] - series.observedErosion[i];
        sum += d*d;
        ++count;
    }
    e.rms = count ? std::sqrt(sum/count) : std::numeric_limits<double>::quiet_NaN();
    e.maxDepthError = prediction.maxErosionDepth - series.maxObservedErosion();
    return e;
}

} // namespace gf
