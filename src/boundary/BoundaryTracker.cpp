/*---------------------------------------------------------------------------*\
Description
    Time series of zone tops (BoundaryTracker.hpp).
\*---------------------------------------------------------------------------*/
#include "boundary/BoundaryTracker.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

BoundaryTracker::BoundaryTracker(double initialBedLevel)
:
    initialBedLevel_(initialBedLevel)
{
    if (!std::isfinite(initialBedLevel))
    {
        throw Error("boundary: the initial bed level is not a number").forKeyword("initialBedLevel");
    }
}


void BoundaryTracker::add(double time, const ZoneProfile& zones)
{
    if (!times_.empty() && !(time > times_.back()))
    {
        std::ostringstream msg;
        msg << "boundary: frame at t = " << time << " s does not follow t = " << times_.back() << " s";
        throw Error(msg.str());
    }
    times_.push_back(time);
    zones_.push_back(zones);
}


double BoundaryTracker::erosionDepth(std::size_t frame) const
{
    return initialBedLevel_ - zones_.at(frame).substrateTop;
}


double BoundaryTracker::maxErosionDepth() const
{
    double deepest = 0.0;
    for (std::size_t i = 0; i < zones_.size(); ++i) deepest = std::max(deepest, erosionDepth(i));
    return deepest;
}


double BoundaryTracker::bufferFraction(double r2) const
{
    std::size_t flowing = 0, buffered = 0;
    for (const ZoneProfile& z : zones_)
    {
        if (!z.hasFlow) continue;
        ++flowing;
        if (z.hasBuffer && z.bufferRSquared >= r2) ++buffered;
    }
    return flowing ? double(buffered)/double(flowing) : 0.0;
}


DatTable BoundaryTracker::table() const
{
    DatTable t({{"time", "s"}, {"substrateTop", "m"}, {"bufferTop", "m"}, {"flowTop", "m"},
                {"maxVelocityHeight", "m"}, {"erosionDepth", "m"}, {"flowThickness", "m"},
                {"flowVelocity", "m/s"}, {"maxVelocity", "m/s"}, {"bufferR2", ""},
                {"hasBuffer", ""}, {"hasFlow", ""}});
    std::ostringstream bed;
    bed.precision(9);
    bed << "initialBedLevel " << initialBedLevel_ << " [m]";
    t.addComment(bed.str());
    t.addComment("heights from the flume base; erosionDepth = initialBedLevel - substrateTop;"
                 " flowThickness = flowTop - substrateTop");
    t.addComment("hasBuffer 0: no buffer zone (bufferTop = substrateTop, bufferR2 nan);"
                 " hasFlow 0: nothing moves above the threshold");
    for (std::size_t i = 0; i < zones_.size(); ++i)
    {
        const ZoneProfile& z = zones_[i];
        const double nan = ZoneProfile::none;
        t.addRow({times_[i], z.substrateTop, z.bufferTop, z.hasFlow ? z.flowTop : nan,
                  z.maxVelocityHeight, erosionDepth(i), z.flowThickness(),
                  z.hasFlow ? z.flowVelocity : 0.0, z.hasFlow ? z.maxVelocity : 0.0,
                  z.bufferRSquared, z.hasBuffer ? 1.0 : 0.0, z.hasFlow ? 1.0 : 0.0});
    }
    return t;
}

} // namespace gf
