/*---------------------------------------------------------------------------*\
Description
    Window extraction (see WindowExtractor.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/WindowExtractor.hpp"

#include <cstring>

namespace gf
{

double maskedFraction(const PivMask& mask, int width, int x0, int y0, int windowSize)
{
    if (mask.empty()) return 0.0;
    long n = 0;
    for (int y = y0; y < y0 + windowSize; ++y)
    {
        const std::uint8_t* m = mask.data() + static_cast<std::size_t>(y) * width + x0;
        for (int x = 0; x < windowSize; ++x) n += (m[x] != 0);
    }
    return static_cast<double>(n) / (static_cast<double>(windowSize) * windowSize);
}

WindowStats extractWindow
(
    const PivImage& image, int x0, int y0, int windowSize, const PivMask& mask, float* out
)
{
    const int W = windowSize;
    const int width = image.width();
    WindowStats s;
    double sum = 0.0;
    long n = 0;
    for (int y = 0; y < W; ++y)
    {
        const float* src = image.row(y0 + y) + x0;
        float* dst = out + y * W;
        if (mask.empty())
        {
            std::memcpy(dst, src, sizeof(float) * W);
            for (int x = 0; x < W; ++x) sum += dst[x];
            n += W;
        }
        else
        {
            const std::uint8_t* m = mask.data() + static_cast<std::size_t>(y0 + y) * width + x0;
            for (int x = 0; x < W; ++x)
            {
                if (m[x])
                {
                    dst[x] = 0.0f;
                }
                else
                {
                    dst[x] = src[x];
                    sum += src[x];
                    ++n;
                }
            }
        }
    }
    s.maskedFraction = 1.0 - static_cast<double>(n) / (static_cast<double>(W) * W);
    if (n == 0) return s;
    s.mean = sum / n;
    const float mean = static_cast<float>(s.mean);
    double ss = 0.0;
    for (int y = 0; y < W; ++y)
    {
        float* dst = out + y * W;
        const std::uint8_t* m =
            mask.empty() ? nullptr : mask.data() + static_cast<std::size_t>(y0 + y) * width + x0;
        for (int x = 0; x < W; ++x)
        {
            if (m && m[x]) continue;
            dst[x] -= mean;
            ss += static_cast<double>(dst[x]) * dst[x];
        }
    }
    s.sumSquares = ss;
    return s;
}

} // namespace gf
