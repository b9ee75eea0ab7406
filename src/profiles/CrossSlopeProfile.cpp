/*---------------------------------------------------------------------------*\
Description
    gf::CrossSlopeProfile (see the header).
\*---------------------------------------------------------------------------*/
#include "profiles/CrossSlopeProfile.hpp"

#include "caseDict/Error.hpp"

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


void CrossSlopeProfile::addFrame
(
    double time, const std::vector<VelocitySample>& flowing, double flowHeight
)
{
    if (!std::isfinite(flowHeight)) return;
    std::vector<double> volume(std::size_t(bins_), 0.0), momentum(std::size_t(bins_), 0.0);
    const double zMin = baseTop_ + flowHeight - surfaceLayer_;
    const double width = yHigh_ - yLow_;
    for (const VelocitySample& g : flowing)
    {
        if (!(g.z >= zMin) || !(g.y >= yLow_ && g.y <= yHigh_)) continue;
        const std::size_t k = std::size_t(std::min(bins_ - 1, int((g.y - yLow_)/width*bins_)));
        volume[k] += g.weight;
        momentum[k] += g.weight*g.vx;
    }
    times_.push_back(time);
    volume_.push_back(std::move(volume));
    momentum_.push_back(std::move(momentum));
}


CrossSlopeProfile::Table CrossSlopeProfile::pooled(double t0, double t1) const
{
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
        t.volume.push_back(t.frames > 0 ? volume[j]/t.frames : 0.0);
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
