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
    // in the chain: the interpolation's view of B once per pair, the predictor
    // evaluated row by row inside the resampling, the output buffer reused
    const gf::PivImage prepared = deformer.prepare(b);
    deformer.deformPrepared(prepared, predictor, 1.0, b2);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/PivImage.hpp"

#include <string>
#include <vector>

namespace gf
{

class DisplacementPredictor;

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
    //- Resample `prepared` along the predictor's displacement into `out`
    //  (resized when needed); the same values as toPixels + deformPrepared
    void deformPrepared
    (
        const PivImage& prepared, const DisplacementPredictor& predictor, double fraction,
        PivImage& out
    ) const;

    float sample(const PivImage& in, double x, double y) const;
    //- One sample of an image already through prepare()
    float samplePrepared(const PivImage& prepared, double x, double y) const;

    static Interpolation interpolationFromName(const std::string& name);
    static std::vector<std::string> interpolationNames();   //!< sorted

private:
    //- One output row from the displacement of that row
    void resampleRow
    (
        const PivImage& prepared, int y, const float* du, const float* dv, double fraction,
        float* out
    ) const;

    Interpolation method_;
};

} // namespace gf
