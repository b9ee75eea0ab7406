/*---------------------------------------------------------------------------*\
Description
    gf::CrossSlopeProfile (see the header).
\*---------------------------------------------------------------------------*/
#include "profiles/CrossSlopeProfile.hpp"

#include "caseDict/Error.hpp"
#include "profiles/DemProfile.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

CrossSlopeProfile::CrossSlopeProfile
(
    double yLow, double yHigh, double binWidth, double surfaceLayer, double baseTop
)
:
    yLow_(yLow), yHigh_(yHigh), surfaceLayer_(surfaceLayer), baseTop_(baseTop), bins_(1)
{
    if (!(yHigh > yLow) || !(binWidth > 0) || !(surfaceLayer > 0))
    {
        throw Error("cross-slope profile: needs yHigh > yLow, binWidth > 0 and surfaceLayer > 0");
    }
    bins_ = std::max(1, int(std::lround((yHigh - yLow)/binWidth)));
}


void CrossSlopeProfile::addFrame(const Frame& f, double flowHeight)
{
    if (!std::isfinite(flowHeight)) return;
    std::vector<double> volume(std::size_t(bins_), 0.0), momentum(std::size_t(bins_), 0.0);
    const double zMin = baseTop_ + flowHeight - surfaceLayer_;
    const double width = yHigh_ - yLow_;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (int(std::lround(f.type[i])) != DemProfile::flowingType || !(f.z[i] >= zMin)) continue;
        const double y = f.y[i];
        if (!(y >= yLow_ && y <= yHigh_)) continue;
        const int k = std::min(bins_ - 1, int((y - yLow_)/width*bins_));
        const double d = f.d[i];
        const double v = d*d*d;      // volume up to pi/6; the ratio is what counts
        volume[std::size_t(k)] += v;
        momentum[std::size_t(k)] += v*f.vx[i];
    }
    times_.push_back(f.time);
    volume_.push_back(std::move(volume));
    momentum_.push_back(std::move(momentum));
}


CrossSlopeProfile::Table CrossSlopeProfile::pooled(double t0, double t1) const
{
    constexpr double pi = 3.14159265358979323846;
    Table t;
    std::vector<double> volume(std::size_t(bins_), 0.0), momentum(std::size_t(bins_), 0.0);
    for (std::size_t n = 0; n < times_.size(); ++n)
    {
        if (times_[n] < t0 || times_[n] > t1) continue;
        ++t.frames;
        for (std::size_t k = 0; k < volume.size(); ++k)
        {
            volume[k] += volume_[n][k];
            momentum[k] += momentum_[n][k];
        }
    }
    for (int k = 0; k < bins_; ++k)
    {
        const std::size_t j = std::size_t(k);
        t.y.push_back(yLow_ + (k + 0.5)*binWidth());
        t.volume.push_back(t.frames > 0 ? pi/6.0*volume[j]/t.frames : 0.0);
        t.u.push_back(volume[j] > 0 ? momentum[j]/volume[j] : std::nan(""));
    }
    return t;
}


CrossSlopeProfile::Table CrossSlopeProfile::half(const Table& full, bool lowWall)
{
    Table h;
    h.frames = full.frames;
    const std::size_t n = full.y.size(), m = n/2;
    if (n == 0) return h;
    const double binWidth = n > 1 ? full.y[1] - full.y[0] : 0.0;
    for (std::size_t k = 0; k < m; ++k)
    {
        const std::size_t j = lowWall ? k : n - 1 - k;
        h.y.push_back((k + 0.5)*binWidth);
        h.volume.push_back(full.volume[j]);
        h.u.push_back(full.u[j]);
    }
    return h;
}

} // namespace gf
