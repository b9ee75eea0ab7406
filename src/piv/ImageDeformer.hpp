/*---------------------------------------------------------------------------*\
Description
    gf::ImageDeformer: resamples an image along a per-pixel displacement,
        out(x, y) = in(x + f du(x, y), y + f dv(x, y)),
    with `f` the fraction of the displacement applied (B only: A with f = 0,
    B with f = 1; symmetric: A with f = -1/2, B with f = +1/2). Samples
    outside the image take the nearest edge pixel.

    Interpolation (run-time selection by keyword):
        bilinear   2x2 (default)
        bicubic    4x4 cubic convolution, a = -0.5 (Keys 1981)
        spline     cubic B-spline with exact prefilter (Unser 1999), as
                   OpenPIV's map_coordinates(order=3); far less phase error on
                   small (3 px) particle images than the two above

Usage
    gf::ImageDeformer deformer(gf::ImageDeformer::Interpolation::bilinear);
    gf::PivImage b2 = deformer.deform(b, du, dv, 0.5);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/PivImage.hpp"

#include <string>
#include <vector>

namespace gf
{

class ImageDeformer
{
public:
    enum class Interpolation { bilinear, bicubic, spline };

    explicit ImageDeformer(Interpolation method = Interpolation::bilinear) : method_(method) {}

    PivImage deform
    (
        const PivImage& in, const PivImage& du, const PivImage& dv, double fraction
    ) const;

    //- What the interpolation samples: the B-spline coefficients of `in`
    //  (spline) or `in` itself. Made once per image, reused by every pass.
    PivImage prepare(const PivImage& in) const;
    //- deform() from a prepared image
    PivImage deformPrepared
    (
        const PivImage& prepared, const PivImage& du, const PivImage& dv, double fraction
    ) const;

    //- One sample at a real position (edge pixels repeated outside)
    float sample(const PivImage& in, double x, double y) const;

    static Interpolation interpolationFromName(const std::string& name);
    static std::vector<std::string> interpolationNames();   //!< sorted

private:
    Interpolation method_;
};

} // namespace gf
