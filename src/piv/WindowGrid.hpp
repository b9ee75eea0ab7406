/*---------------------------------------------------------------------------*\
Description
    gf::WindowGrid: where the interrogation windows of one pass sit. Windows
    of `windowSize` pixels, `step` = windowSize·(1 - overlap) apart, as many as
    fit, the whole grid centred in the image (the same rule for every pass so
    that grids of successive passes nest).

Usage
    gf::WindowGrid g = gf::WindowGrid::make(width, height, 32, 0.5);
    int x0 = g.windowX(i);  double xc = g.centreX(i);
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>

namespace gf
{

struct WindowGrid
{
    int windowSize = 0;
    int step = 0;
    int nx = 0, ny = 0;
    int originX = 0, originY = 0;   //!< left/top pixel of window (0, 0)

    //- Throws gf::Error when the window does not fit in the image
    static WindowGrid make(int width, int height, int windowSize, double overlap);

    std::size_t count() const { return static_cast<std::size_t>(nx) * ny; }
    int windowX(int i) const { return originX + i * step; }
    int windowY(int j) const { return originY + j * step; }
    double centreX(int i) const { return windowX(i) + 0.5 * (windowSize - 1); }
    double centreY(int j) const { return windowY(j) + 0.5 * (windowSize - 1); }
};

} // namespace gf
