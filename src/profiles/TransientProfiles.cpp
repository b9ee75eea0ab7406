#include "profiles/TransientProfiles.hpp"

#include "caseDict/Error.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

TransientProfiles::TransientProfiles
(
    const HeightBins& bins, double columnCentre, double columnWidth, double regionWidth
)
:
    bins_(bins),
    centre_(columnCentre),
    columnHalfWidth_(0.5*columnWidth),
    regionHalfWidth_(0.5*regionWidth)
{
    if (!(columnWidth > 0) || !(regionWidth > 0))
    {
        std::ostringstream msg;
        msg << "transient columnWidth (" << columnWidth << " m) and regionWidth ("
            << regionWidth << " m) must be positive";
        throw Error(msg.str());
    }
}


void TransientProfiles::addFrame(double time, const std::vector<VelocitySample>& samples)
{
    ProfileAccumulator column(bins_), region(bins_);
    for (const VelocitySample& s : samples)
    {
        const double offset = std::abs(s.x - centre_);
        if (offset <= columnHalfWidth_)
        {
            column.add(s);
        }
        if (offset <= regionHalfWidth_)
        {
            region.add(s);
        }
    }
    const Profile c = column.profile();
    const Profile r = region.profile();
    times_.push_back(time);
    meanX_.push_back(c.meanX);
    meanZ_.push_back(c.meanZ);
    columnSamples_.push_back(c.samples);
    temperature_.push_back(r.T2D);
    regionSamples_.push_back(r.samples);
}

} // namespace gf
