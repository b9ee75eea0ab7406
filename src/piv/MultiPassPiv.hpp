/*---------------------------------------------------------------------------*\
Description
    gf::MultiPassPiv: multi-pass window-deformation PIV of one image pair,
    following PIVlab's piv_FFTmulti (Thielicke & Stamhuis 2014):

      pass 1   plain FFT cross-correlation on the first window size
      then     validate (normalised median, global std, peak ratio), replace
               rejected vectors by interpolation, interpolate the field to
               every pixel (predictor), deform A and/or B by it, correlate
               the next, smaller windows and add the correction
      finally  validate and replace once more; flag every vector

    Each window: extract, remove mean, correlate (FftCorrelator), find peak
    (border peaks rejected), sub-pixel fit, peak ratio and correlation
    coefficient. Texture-free windows and windows with a non-finite result
    are rejected (then replaced or, with no valid neighbour, masked), never
    written as valid. Windows threaded with OpenMP, two neighbouring unmasked
    windows per correlation call (FftCorrelator::correlateRawPair: one complex
    transform per window, one inverse for both).

Usage
    gf::PivSettings s; s.windowSizes = {64, 32, 16, 8};
    gf::MultiPassPiv piv(s);
    gf::VectorField f = piv.process(a, b);          // or (a, b, mask)
    const auto& passes = piv.passFields();          // each pass, validated
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/PivImage.hpp"
#include "piv/PivSettings.hpp"
#include "piv/VectorField.hpp"

#include <vector>

namespace gf
{

class DisplacementPredictor;

class MultiPassPiv
{
public:
    explicit MultiPassPiv(const PivSettings& settings);

    const PivSettings& settings() const { return settings_; }

    //- Throws gf::Error for images of different sizes or windows that do not fit
    VectorField process(const PivImage& a, const PivImage& b, const PivMask& mask = {});

    //- One correlation pass (no validation) on the given, already deformed images
    VectorField correlatePass
    (
        const PivImage& a, const PivImage& b, const PivMask& mask, int windowSize,
        const DisplacementPredictor& predictor
    ) const;

    //- Validation + replacement as done between passes and at the end
    void validate(VectorField& field) const;

    //- Make the FFTW plans of every pass on every OpenMP thread now (FFTW_ESTIMATE:
    //  milliseconds, and the same plans every run), so that process() only
    //  executes them
    void planTransforms() const;

    //- The validated field of every pass of the last process() call
    const std::vector<VectorField>& passFields() const { return passFields_; }

private:
    PivSettings settings_;
    std::vector<VectorField> passFields_;
    PivImage deformedA_, deformedB_;   // reused from pass to pass and pair to pair
};

} // namespace gf
