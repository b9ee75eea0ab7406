#include "profiles/HeightBins.hpp"

#include "caseDict/Error.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

HeightBins::HeightBins(double baseTop, double binHeight, int count)
:
    baseTop_(baseTop),
    binHeight_(binHeight),
    count_(count)
{
    if (!(binHeight > 0.0) || !std::isfinite(binHeight))
    {
        std::ostringstream msg;
        msg << "bin height must be positive, got " << binHeight << " m";
        throw Error(msg.str());
    }
    if (count < 1)
    {
        throw Error("a height profile needs at least one bin, got " + std::to_string(count));
    }
}


HeightBins HeightBins::covering(double baseTop, double binHeight, double zTop)
{
    if (!(zTop >= baseTop))
    {
        std::ostringstream msg;
        msg << "no height above the base: top " << zTop << " m is below baseTop "
            << baseTop << " m";
        throw Error(msg.str());
    }
    HeightBins probe(baseTop, binHeight, 1);
    return HeightBins(baseTop, binHeight, static_cast<int>(probe.unboundedIndex(zTop)) + 1);
}


long HeightBins::unboundedIndex(double z) const
{
    return static_cast<long>(std::floor((z - baseTop_)/binHeight_ + edgeTolerance));
}


int HeightBins::index(double z) const
{
    if (!std::isfinite(z))
    {
        return -1;
    }
    const long i = unboundedIndex(z);
    return (i < 0 || i >= count_) ? -1 : static_cast<int>(i);
}


bool HeightBins::compatible(const HeightBins& other, double relativeTolerance) const
{
    const double tol = relativeTolerance*binHeight_;
    return std::abs(binHeight_ - other.binHeight_) <= tol
        && std::abs(baseTop_ - other.baseTop_) <= tol;
}

} // namespace gf
