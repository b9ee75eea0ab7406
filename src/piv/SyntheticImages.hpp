/*---------------------------------------------------------------------------*\
Description
    gf::SyntheticImages: seeded image pairs with a known displacement, for
    tests, tutorials and the benchmark.

    particles  Gaussian particles (e^-2 diameter `diameter` px), intensity
               integrated exactly over each pixel (erf), so that a sub-pixel
               shift is rendered without interpolation error
    discs      dense, shaded grain-like discs (diameter `diameter` px,
               random albedo, painted in order), like side views of sand

    Image B is rendered from the same particles moved by displacement(x, y)
    (image coordinates, y down, evaluated at the particle's position in A).

Usage
    gf::SyntheticImages gen({.seed = 1});
    auto [a, b] = gen.pair(256, 256, [](double, double) { return std::pair{3.3, 1.7}; });
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/PivImage.hpp"

#include <functional>
#include <utility>

namespace gf
{

class SyntheticImages
{
public:
    enum class Kind { particles, discs };

    struct Options
    {
        unsigned seed = 1;
        Kind kind = Kind::particles;
        double density = 0.05;      //!< particles per pixel (discs: area fraction)
        double diameter = 3.0;      //!< px
        double intensity = 1.0;     //!< peak intensity
        double noise = 0.0;         //!< std of additive Gaussian noise
    };

    using Displacement = std::function<std::pair<double, double>(double x, double y)>;

    explicit SyntheticImages(const Options& options) : options_(options) {}

    std::pair<PivImage, PivImage> pair(int width, int height, const Displacement& d) const;

private:
    Options options_;
};

} // namespace gf
