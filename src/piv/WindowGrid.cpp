/*---------------------------------------------------------------------------*\
Description
    gf::WindowGrid (see WindowGrid.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/WindowGrid.hpp"

#include "caseDict/Error.hpp"

#include <cmath>
#include <string>

namespace gf
{

WindowGrid WindowGrid::make(int width, int height, int windowSize, double overlap)
{
    if (windowSize < 4)
    {
        throw Error("window size " + std::to_string(windowSize) + " px is below 4 px");
    }
    if (windowSize > width || windowSize > height)
    {
        throw Error
        (
            "window size " + std::to_string(windowSize) + " px is larger than the image ("
          + std::to_string(width) + "x" + std::to_string(height) + " px)"
        );
    }
    if (!(overlap >= 0.0 && overlap < 1.0))
    {
        throw Error("overlap " + std::to_string(overlap) + " is outside [0, 1)");
    }
    WindowGrid g;
    g.windowSize = windowSize;
    g.step = std::max(1, static_cast<int>(std::lround(windowSize * (1.0 - overlap))));
    g.nx = (width - windowSize) / g.step + 1;
    g.ny = (height - windowSize) / g.step + 1;
    g.originX = (width - ((g.nx - 1) * g.step + windowSize)) / 2;
    g.originY = (height - ((g.ny - 1) * g.step + windowSize)) / 2;
    return g;
}

} // namespace gf
