/*---------------------------------------------------------------------------*\
Description
    gf::PivSetup: the camera and PIV settings a view's PIV fields were made
    with, written by pivFoam beside them (piv/<view>/pivSetup), carried by
    calibratePIV into constant/pivCalibration (its `setup` sub-dictionary),
    and compared by granularProfiles before it applies k (issue 19, item 4:
    k depends on the pixels per grain, the time between the frames of a
    pair and the window sequence, so a k made with other settings is not
    this footage's k).

        pixelSize     [m]    metres per pixel
        d43           [m]    the flow d43 (0: unknown)
        pairInterval  [s]    time between the two frames of a pair
        windowSizes   [px]   the window sequence as used (after quarterRule adapt)

    mismatches() lists, one line each, what differs between two setups:
    pixels per d43 and the pair interval beyond a relative tolerance (2 %),
    the window sequence when not equal. A quantity unknown on either side
    is not compared.

Usage
    gf::PivSetup s{pixelSize, d43, dt, {64, 32, 16}};
    gf::atomicWriteText(tree.piv("SV1")/"pivSetup", s.dictionaryText());
    gf::PivSetup c = gf::PivSetup::fromDict(dict.subDict("setup"));
    for (const std::string& m : c.mismatches(s)) log.warning(m);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"

#include <string>
#include <vector>

namespace gf
{

struct PivSetup
{
    double pixelSize = 0.0;
    double d43 = 0.0;
    double pairInterval = 0.0;
    std::vector<int> windowSizes;

    static constexpr double tolerance = 0.02;

    //- d43/pixelSize, 0 when either is unknown
    double pixelsPerD43() const { return pixelSize > 0.0 && d43 > 0.0 ? d43/pixelSize : 0.0; }

    //- The entries alone (no FoamFile header), indented by `indent` spaces
    std::string entriesText(int indent = 0) const;
    //- A whole dictionary file (FoamFile header, object pivSetup)
    std::string dictionaryText() const;

    static PivSetup fromDict(const Dictionary& dict);
    static PivSetup read(const std::string& path);

    //- What differs between this setup (`thisName`, e.g. "the calibration") and `other`
    std::vector<std::string> mismatches(const PivSetup& other, const std::string& thisName,
                                        const std::string& otherName) const;
};

} // namespace gf
