/*---------------------------------------------------------------------------*\
Description
    gf::PivSurfaceLayer (see the header).
\*---------------------------------------------------------------------------*/
#include "profiles/PivSurfaceLayer.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace gf
{

PivSurfaceLayer PivSurfaceLayer::of
(
    double baseTop, double flowHeight, double pixelSize, const std::vector<int>& windowSizes
)
{
    if (windowSizes.empty() || !(pixelSize > 0.0))
    {
        throw Error("the PIV surface layer needs the window sequence and the pixel size");
    }
    PivSurfaceLayer l;
    l.largestWindow = *std::max_element(windowSizes.begin(), windowSizes.end());
    if (std::isfinite(flowHeight)) l.from = baseTop + flowHeight - 0.5*l.largestWindow*pixelSize;
    return l;
}


bool PivSurfaceLayer::contains(double zCentre, double displacementPx) const
{
    return (std::isfinite(from) && zCentre > from)
        || (std::isfinite(displacementPx) && std::abs(displacementPx) > quarterLimit());
}


std::string PivSurfaceLayer::comment() const
{
    std::ostringstream s;
    s << std::setprecision(8) << "surfaceLayer from ";
    if (std::isfinite(from)) s << from << " [m]";
    else s << "(no free surface: the quarter rule alone)";
    s << " or |uPx| > " << quarterLimit()
      << " [px/frame]: within half the largest window (" << largestWindow
      << " px) of PIV's free surface, or beyond its quarter rule (bins flagged surfaceLayer 1,"
      << " no Tcorrected; calibratePIV leaves them out)";
    return s.str();
}

} // namespace gf
