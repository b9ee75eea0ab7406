/*---------------------------------------------------------------------------*\
Description
    gf::PivSettings: everything the multi-pass chain needs, in pixels, and
    its check against an image size. Read from system/pivDict by
    PivSettings::read (PivDictReader.cpp), or filled in code (tests, bench).

    Property              | Description                                | Default
    windowSizes           | per pass, <= 4, non-increasing, even [px]  | (64 32 16)
    overlap               | window overlap fraction                    | 0.5
    correlation           | circular | linear (zero-padded)            | circular
    subPixel              | gauss2x3 | gauss2D | centroid              | gauss2x3
    interpolation         | image deformation: spline|bicubic|bilinear | spline
                            (bilinear/bicubic leave a 0.02-0.03 px bias on
                            3 px particles: measured, test_piv_multipass)
    deformation           | second (B only) | symmetric (A, B by half)   | second
                            (second: lower bias and RMS on our synthetic
                            tests, and half the interpolation work)
    disableAutocorrelation| suppress the 5x5 cells where a pattern that| no
                            does not move correlates (0, then -predictor)
    median{threshold, epsilon [px], neighbourhood 3|5}                 | 2, 0.1, 3
    stdThreshold          | global std filter, <= 0 disables           | 7
    peakRatioThreshold    | reject below, <= 1 disables                | 0
    maskedFractionLimit   | windows more masked than this get no vector| 0.5

Usage
    gf::PivSettings s;  s.windowSizes = {64, 32, 16};
    s.check(width, height);          // gf::Error on a bad configuration
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/FftCorrelator.hpp"
#include "piv/ImageDeformer.hpp"
#include "piv/SubPixelFit.hpp"

#include <string>
#include <vector>

namespace gf
{

class Dictionary;
class Error;

struct PivSettings
{
    static constexpr int maxPasses = 4;   // paper §2.4: at most 4 passes

    std::vector<int> windowSizes{64, 32, 16};
    double overlap = 0.5;
    FftCorrelator::Mode correlation = FftCorrelator::Mode::circular;
    SubPixelFit::Method subPixel = SubPixelFit::Method::gauss2x3;
    ImageDeformer::Interpolation interpolation = ImageDeformer::Interpolation::spline;
    bool symmetricDeformation = false;
    bool disableAutocorrelation = false;

    //- false (`validation off;`): the last pass is written as correlated: no test, no
    //  replacement; a window whose correlation fails is no data. The passes before it are
    //  still validated, as the predictor of the next pass needs a field without outliers
    bool validateLastPass = true;
    bool medianTest = true;
    double medianThreshold = 2.0;
    double medianEpsilon = 0.1;            // px, Westerweel & Scarano 2005
    int medianNeighbourhood = 3;
    double stdThreshold = 7.0;             // PIVlab's default
    double peakRatioThreshold = 0.0;
    double maskedFractionLimit = 0.5;

    //- Throws gf::Error for an empty, too long or growing pass list, odd or
    //  too small windows, or a window larger than the image; the error's
    //  keyword is the pivDict path of the offending setting ("overlap")
    void check(int width, int height) const;
    void check() const;
    //- The validation part of check(): median threshold > 0, epsilon >= 0,
    //  finite std and peak-ratio thresholds
    void checkValidation() const;

    //- An error of check() placed at its keyword's file and line in pivDict
    //  (the file alone for a setting left at its default)
    static Error located(const Error& e, const Dictionary& pivDict);

    //- quarterRule adapt (paper §2.4): the first window becomes at least
    //  `first` px; each pass before the last two then at least half of the
    //  one before (rounded up to even), the paper's halving; the last two
    //  passes, which set the resolution, stay as configured.
    //  (4 2 1 0.5) d43 = 88/44/22/10 px with first 140 -> 140/70/22/10.
    void enlargeFirstWindow(int first);

    //- The smallest even window [px] not below `px` (windows are even)
    static int evenAtLeast(double px);

    //- From a pivDict; window sizes in [px] or [d43] (needs d43 and pixelSize)
    static PivSettings read(const Dictionary& pivDict, double pixelSize, double d43);

    //- The pivDict keywords read, as slash paths (Dictionary::checkKeywords)
    static std::vector<std::string> keywords();
};

} // namespace gf
