/*---------------------------------------------------------------------------*\
Description
    gf::CorrelationPeak (see CorrelationPeak.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/CorrelationPeak.hpp"

#include <cstdlib>
#include <limits>

namespace gf
{

double CorrelationPeak::peakRatio() const
{
    const double first = value - minValue;
    const double second = secondValue - minValue;
    if (first <= 0.0) return 0.0;
    constexpr double maxRatio = 1e6;
    if (second <= first / maxRatio) return maxRatio;
    return first / second;
}

CorrelationPeak CorrelationPeak::find(const float* plane, int P, int exclusionRadius)
{
    CorrelationPeak p;
    float best = -std::numeric_limits<float>::infinity();
    float lowest = std::numeric_limits<float>::infinity();
    int bestIndex = 0;
    const int n = P * P;
    for (int k = 0; k < n; ++k)
    {
        const float v = plane[k];
        if (v > best) { best = v; bestIndex = k; }
        if (v < lowest) lowest = v;
    }
    p.ix = bestIndex % P;
    p.iy = bestIndex / P;
    p.value = best;
    p.minValue = lowest;
    p.onBorder = (p.ix == 0 || p.iy == 0 || p.ix == P - 1 || p.iy == P - 1);

    float second = lowest;
    for (int y = 0; y < P; ++y)
    {
        const bool nearY = std::abs(y - p.iy) <= exclusionRadius;
        const float* row = plane + y * P;
        for (int x = 0; x < P; ++x)
        {
            if (nearY && std::abs(x - p.ix) <= exclusionRadius) continue;
            if (row[x] > second) second = row[x];
        }
    }
    p.secondValue = second;
    return p;
}

} // namespace gf
