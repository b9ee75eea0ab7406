/*---------------------------------------------------------------------------*\
Description
    Copy one interrogation window out of an image, remove its mean (over the
    unmasked pixels) and set masked pixels to zero, so that they add nothing
    to the correlation. Returns the statistics the chain needs: the sum of
    squares (for the correlation coefficient; 0 = no texture) and the masked
    fraction.

Usage
    gf::WindowStats s = gf::extractWindow(image, x0, y0, 32, mask, buffer);
    if (s.sumSquares <= 0) ... // texture-free window
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/PivImage.hpp"

namespace gf
{

struct WindowStats
{
    double mean = 0.0;
    double sumSquares = 0.0;      //!< sum of (I - mean)^2 over the unmasked pixels
    double maskedFraction = 0.0;
};

//- `mask` may be empty; `out` holds windowSize^2 floats
WindowStats extractWindow
(
    const PivImage& image, int x0, int y0, int windowSize, const PivMask& mask, float* out
);

//- Fraction of masked pixels in a window (0 for an empty mask)
double maskedFraction(const PivMask& mask, int width, int x0, int y0, int windowSize);

} // namespace gf
