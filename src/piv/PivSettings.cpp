/*---------------------------------------------------------------------------*\
Description
    gf::PivSettings checks (see PivSettings.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PivSettings.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/Format.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gf
{

void PivSettings::check() const
{
    if (windowSizes.empty()) throw Error("the pass list (windowSizes) is empty").forKeyword("windowSizes");
    if (static_cast<int>(windowSizes.size()) > maxPasses)
    {
        throw Error
        (
            std::to_string(windowSizes.size()) + " passes given; at most "
          + std::to_string(maxPasses) + " are allowed"
        ).forKeyword("windowSizes");
    }
    for (std::size_t p = 0; p < windowSizes.size(); ++p)
    {
        const int w = windowSizes[p];
        if (w < 4 || w % 2 != 0)
        {
            throw Error("window size " + std::to_string(w) + " px must be even and at least 4 px")
                .forKeyword("windowSizes");
        }
        if (p > 0 && w > windowSizes[p - 1])
        {
            throw Error
            (
                "the pass list grows: pass " + std::to_string(p + 1) + " has window "
              + std::to_string(w) + " px after " + std::to_string(windowSizes[p - 1])
              + " px; windows must not grow from pass to pass"
            ).forKeyword("windowSizes");
        }
    }
    if (!(overlap >= 0.0 && overlap < 1.0))
    {
        throw Error("overlap " + formatNumber(overlap, 6) + " is outside [0, 1)").forKeyword("overlap");
    }
    if (medianNeighbourhood != 3 && medianNeighbourhood != 5)
    {
        throw Error("median neighbourhood " + std::to_string(medianNeighbourhood) + " is not one of 3, 5")
            .forKeyword("validation/normalisedMedian/neighbourhood");
    }
    checkValidation();
}

//- The validation values NormalisedMedianTest and the filters would refuse, checked with the
//  rest of pivDict (before any pair, so that the error is located in pivDict, not at an image)
void PivSettings::checkValidation() const
{
    if (medianTest && !(medianThreshold > 0.0 && std::isfinite(medianThreshold)))
    {
        throw Error("normalised median threshold " + formatNumber(medianThreshold, 6) + " must be > 0")
            .forKeyword("validation/normalisedMedian/threshold");
    }
    if (medianTest && !(medianEpsilon >= 0.0 && std::isfinite(medianEpsilon)))
    {
        throw Error("normalised median epsilon " + formatNumber(medianEpsilon, 6) + " px must be >= 0")
            .forKeyword("validation/normalisedMedian/epsilon");
    }
    if (!std::isfinite(stdThreshold))
    {
        throw Error("stdThreshold " + formatNumber(stdThreshold, 6) + " is not a finite number")
            .forKeyword("validation/stdThreshold");
    }
    if (!std::isfinite(peakRatioThreshold))
    {
        throw Error("peakRatioThreshold " + formatNumber(peakRatioThreshold, 6) + " is not a finite number")
            .forKeyword("validation/peakRatioThreshold");
    }
}

void PivSettings::check(int width, int height) const
{
    check();
    for (int w : windowSizes)
    {
        if (w > width || w > height)
        {
            throw Error
            (
                "window size " + std::to_string(w) + " px is larger than the image ("
              + std::to_string(width) + "x" + std::to_string(height) + " px)"
            ).forKeyword("windowSizes");
        }
    }
}

Error PivSettings::located(const Error& e, const Dictionary& pivDict)
{
    const Entry* entry = e.keyword().empty() ? nullptr : pivDict.findPath(e.keyword());
    const std::string slash = e.keyword().rfind('/') == std::string::npos
        ? std::string() : e.keyword().substr(0, e.keyword().rfind('/'));
    Error out(entry ? "keyword '" + entry->keyword + "': " + e.message() : e.message());
    out.at(entry ? entry->file : pivDict.file(), entry ? entry->line : 0)
       .inDictionary(pivDict.path() + (slash.empty() ? "" : "/" + slash));
    if (!e.keyword().empty()) out.forKeyword(entry ? entry->keyword : e.keyword());
    return out;
}

int PivSettings::evenAtLeast(double px)
{
    return 2 * static_cast<int>(std::ceil(0.5 * px - 1e-9));
}


void PivSettings::enlargeFirstWindow(int first)
{
    if (windowSizes.empty()) return;
    windowSizes[0] = std::max(windowSizes[0], first);
    for (std::size_t p = 1; p + 2 < windowSizes.size(); ++p)
    {
        windowSizes[p] = std::max(windowSizes[p], evenAtLeast(0.5 * windowSizes[p - 1]));
    }
}

} // namespace gf
