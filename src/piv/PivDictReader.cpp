/*---------------------------------------------------------------------------*\
Description
    PivSettings::read: the correlation chain's part of system/pivDict
    (docs/dictionaries.md, section system/pivDict).

        windowSizes (4 2 1 0.5) [d43];     // or (64 32 16 8) [px], (2.56 1.28) [mm]
        overlap     0.5;
        correlation circular;              // circular | linear
        subPixel    gauss2x3;              // gauss2x3 | gauss2D | centroid
        deformation { interpolation spline; images second; }
        disableAutocorrelation no;
        validation off;                    // or: the last pass as correlated (raw)
        validation
        {
            normalisedMedian { threshold 2; epsilon 0.1 [px]; neighbourhood 3; }
            stdThreshold 7;
            peakRatioThreshold 0;
        }
        mask { maskedFraction 0.5; ... }

    Window sizes in [px] must be even; in [d43] or a length ([mm], [m]) they
    are converted with the pixel size (and d43), then rounded to the nearest
    even number of pixels.
\*---------------------------------------------------------------------------*/
#include "piv/PivSettings.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseTree/Format.hpp"

#include <cmath>
#include <optional>

namespace gf
{

namespace
{

// a threshold beyond 100 (normalised residual, px of fluctuation, standard deviations, peak
// ratio) rejects nothing
constexpr double largestResidual = 100.0;

} // namespace

std::vector<std::string> PivSettings::keywords()
{
    return {
        "windowSizes", "overlap", "correlation", "subPixel", "disableAutocorrelation",
        "deformation/interpolation", "deformation/images",
        "validation/normalisedMedian/enabled", "validation/normalisedMedian/threshold",
        "validation/normalisedMedian/epsilon", "validation/normalisedMedian/neighbourhood",
        "validation/stdThreshold", "validation/peakRatioThreshold", "mask/maskedFraction"};
}

namespace
{

//- windowSizes in px: given in [px] (each even), or in a length or [d43] through the pixel size
std::vector<int> readWindowSizes(const Dictionary& dict, double pixelSize, double d43)
{
    // an unknown unit is an error at windowSizes' line (Dictionary::lookupUnit)
    const std::optional<Unit> unit = dict.lookupUnit("windowSizes");
    if (!unit)
    {
        throw dict.error("keyword 'windowSizes' needs a unit: [px] or [d43]", "windowSizes");
    }
    const std::string& unitText = unit->text;
    std::vector<double> pixels;
    if (unit->dimension == Unit::parse("px").dimension)
    {
        pixels = dict.lookup<std::vector<double>>("windowSizes", "px");
        for (std::size_t p = 0; p < pixels.size(); ++p)
        {
            if (pixels[p] != 2.0 * std::round(0.5 * pixels[p]))
            {
                throw dict.error
                (
                    "keyword 'windowSizes': the window of pass " + std::to_string(p + 1) + ", "
                  + formatNumber(pixels[p], 6) + " px, is not an even number of pixels", "windowSizes"
                );
            }
        }
    }
    else
    {
        if (!(pixelSize > 0.0))
        {
            throw dict.error("windowSizes in [" + unitText + "] need the pixel size", "windowSizes");
        }
        if (unit->d43Power != 0 && !(d43 > 0.0))
        {
            throw dict.error
            (
                "windowSizes in [d43] need d43: give 'd43' in pivDict or run demChuteFoam "
                "(dem/chuteGeometry flowD43)", "windowSizes"
            );
        }
        Dictionary copy = dict;
        if (d43 > 0.0) copy.setD43(d43);
        for (double metres : copy.lookup<std::vector<double>>("windowSizes", "m"))
        {
            pixels.push_back(metres / pixelSize);
        }
    }
    std::vector<int> sizes;
    for (double p : pixels) sizes.push_back(2 * static_cast<int>(std::lround(0.5 * p)));
    return sizes;
}

//- overlap, correlation, subPixel, deformation, disableAutocorrelation
void readCorrelation(const Dictionary& dict, PivSettings& s)
{
    // each number within its documented range at its line (docs/dictionaries.md, pivDict)
    s.overlap = dict.requireRange("overlap", dict.lookupOrDefault<double>("overlap", 0.5), 0, 1, true, "", true);
    s.correlation = FftCorrelator::modeFromName
    (
        dict.lookupChoiceOrDefault("correlation", FftCorrelator::modeNames(), "circular")
    );
    s.subPixel = SubPixelFit::methodFromName
    (
        dict.lookupChoiceOrDefault("subPixel", SubPixelFit::methodNames(), "gauss2x3")
    );
    const Dictionary deformation = dict.subOrEmptyDict("deformation");
    s.interpolation = ImageDeformer::interpolationFromName
    (
        deformation.lookupChoiceOrDefault
        (
            "interpolation", ImageDeformer::interpolationNames(), "spline"
        )
    );
    s.symmetricDeformation =
        deformation.lookupChoiceOrDefault("images", {"second", "symmetric"}, "second")
     == "symmetric";
    s.disableAutocorrelation = dict.lookupOrDefault<bool>("disableAutocorrelation", false);
}

//- validation { normalisedMedian; stdThreshold; peakRatioThreshold; } (or `validation off;`) and
//  mask/maskedFraction
void readValidation(const Dictionary& dict, PivSettings& s)
{
    // `validation off;`: the raw vectors of the last pass
    if (dict.found("validation") && !dict.isDict("validation"))
    {
        s.validateLastPass = dict.lookup<bool>("validation");
    }
    const Dictionary validation = dict.isDict("validation") ? dict.subDict("validation")
                                                            : Dictionary("validation");
    if (validation.found("normalisedMedian") && !validation.isDict("normalisedMedian"))
    {
        s.medianTest = validation.lookup<bool>("normalisedMedian");
    }
    else
    {
        const Dictionary median = validation.subOrEmptyDict("normalisedMedian");
        s.medianTest = median.lookupOrDefault<bool>("enabled", true);
        s.medianThreshold = median.lookupOrDefault<double>("threshold", 2.0);
        s.medianEpsilon = median.found("epsilon")
            ? median.lookup<double>("epsilon", "px") : 0.1;
        s.medianNeighbourhood = median.lookupOrDefault<int>("neighbourhood", 3);
        if (s.medianTest)   // a test switched off does not use them
        {
            median.requireRange("threshold", s.medianThreshold, 0, largestResidual);
            median.requireRange("epsilon", s.medianEpsilon, 0, largestResidual, true, "px");
        }
        median.requireRange("neighbourhood", s.medianNeighbourhood, 3, 5, true);
    }
    // <= 0 (stdThreshold), <= 1 (peakRatioThreshold) switch the filter off
    s.stdThreshold = validation.requireRange("stdThreshold",
        validation.lookupOrDefault<double>("stdThreshold", 7.0), -largestResidual, largestResidual, true);
    s.peakRatioThreshold = validation.requireRange("peakRatioThreshold",
        validation.lookupOrDefault<double>("peakRatioThreshold", 0.0), -largestResidual, largestResidual, true);
    const Dictionary mask = dict.subOrEmptyDict("mask");
    s.maskedFractionLimit = mask.requireRange("maskedFraction", mask.lookupOrDefault<double>("maskedFraction", 0.5),
                                              0, 1, true);
}

} // namespace


PivSettings PivSettings::read(const Dictionary& dict, double pixelSize, double d43)
{
    PivSettings s;
    s.windowSizes = readWindowSizes(dict, pixelSize, d43);
    readCorrelation(dict, s);
    readValidation(dict, s);
    try
    {
        s.check();
    }
    catch (const Error& e)
    {
        throw located(e, dict);
    }
    return s;
}

} // namespace gf
