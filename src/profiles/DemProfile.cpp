#include "profiles/DemProfile.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

constexpr double pi = 3.14159265358979323846;

//- Integral of pi (r^2 - s^2) ds from -r to s
double capVolume(double s, double r)
{
    s = std::clamp(s, -r, r);
    return pi*(r*r*(s + r) - (s*s*s + r*r*r)/3.0);
}

bool isFlowing(float type)
{
    return std::lround(type) == DemProfile::flowingType;
}

} // namespace


DemProfile::DemProfile(const HeightBins& bins, double yMin, double yMax, double xLength)
:
    bins_(bins), yMin_(yMin), yMax_(yMax), xLength_(xLength)
{
    if (!(yMax > yMin) || !(xLength > 0.0))
    {
        std::ostringstream msg;
        msg << "empty DEM slice: y from " << yMin << " to " << yMax << " m, x length "
            << xLength << " m";
        throw Error(msg.str());
    }
}


double DemProfile::sphereSlabVolume(double zc, double radius, double z0, double z1)
{
    if (!(radius > 0.0) || z1 <= z0)
    {
        return 0.0;
    }
    return capVolume(z1 - zc, radius) - capVolume(z0 - zc, radius);
}


std::vector<VelocitySample> DemProfile::samples(const Frame& frame) const
{
    std::vector<VelocitySample> out;
    out.reserve(frame.size());
    for (std::size_t p = 0; p < frame.size(); ++p)
    {
        if (!isFlowing(frame.type[p]) || !inSlice(frame.y[p]))
        {
            continue;
        }
        const double d = frame.d[p];
        out.push_back({frame.x[p], frame.y[p], frame.z[p], frame.vx[p], frame.vy[p],
                       frame.vz[p], pi*d*d*d/6.0});
    }
    return out;
}


ProfileAccumulator DemProfile::accumulate(const Frame& frame) const
{
    ProfileAccumulator acc(bins_);
    acc.addFrame();
    for (std::size_t p = 0; p < frame.size(); ++p)
    {
        if (!inSlice(frame.y[p]))
        {
            continue;
        }
        const double d = frame.d[p];
        const double r = 0.5*d;
        const double z = frame.z[p];
        if (isFlowing(frame.type[p]))
        {
            acc.add({frame.x[p], frame.y[p], z, frame.vx[p], frame.vy[p], frame.vz[p],
                     pi*d*d*d/6.0});
        }
        const long first = std::max(0L, bins_.unboundedIndex(z - r));
        const long last = std::min(long(bins_.size()) - 1, bins_.unboundedIndex(z + r));
        for (long i = first; i <= last; ++i)
        {
            acc.addSolidVolume
            (
                int(i), sphereSlabVolume(z, r, bins_.lower(int(i)), bins_.upper(int(i)))
            );
        }
    }
    return acc;
}

} // namespace gf
