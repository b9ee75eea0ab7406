/*---------------------------------------------------------------------------*\
Description
    gf::PivImage: a single-channel float image as the PIV chain sees it.
    Pixel (x, y) is column x, row y; row 0 is the top of the picture. The
    centre of pixel (x, y) is at the coordinates (x, y), so a window of size
    W starting at column x0 has its centre at x0 + (W - 1)/2.

Usage
    gf::PivImage img(width, height);
    img(x, y) = 0.5f;
    float v = img.at(x, y);
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstdint>
#include <vector>

namespace gf
{

class PivImage
{
public:
    PivImage() = default;
    PivImage(int width, int height, float value = 0.0f)
    :
        width_(width), height_(height),
        pixels_(static_cast<std::size_t>(width) * height, value)
    {}

    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return pixels_.empty(); }
    std::size_t size() const { return pixels_.size(); }

    float& operator()(int x, int y) { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
    float operator()(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }
    float at(int x, int y) const { return (*this)(x, y); }

    float* data() { return pixels_.data(); }
    const float* data() const { return pixels_.data(); }
    const float* row(int y) const { return pixels_.data() + static_cast<std::size_t>(y) * width_; }
    float* row(int y) { return pixels_.data() + static_cast<std::size_t>(y) * width_; }

private:
    int width_ = 0;
    int height_ = 0;
    std::vector<float> pixels_;
};

//- Per-pixel mask: 1 where the pixel must not be measured (outside the ROI,
//  above the free surface, inside the wall), 0 elsewhere. Empty = no mask.
using PivMask = std::vector<std::uint8_t>;

} // namespace gf
