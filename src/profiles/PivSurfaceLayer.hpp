/*---------------------------------------------------------------------------*\
Description
    gf::PivSurfaceLayer: the height bins near the free surface where PIV
    cannot measure the granular temperature (issue 16, item 3). Decided from
    PIV's own data only (its free surface and its window sequence, never the
    DEM truth), so the same rule applies to DEM renders and to lab footage.
    A bin is in the layer when

      - its centre lies within half the largest (first-pass) window of PIV's
        free surface: z > baseTop + flowHeight - W_1 px/2, flowHeight the
        PIV profiles' own (window mean of each field's 99 % valid-vector
        height). The first pass's windows there straddle the surface: part
        background, they lose pairs and give outliers, and the predictor
        they hand to the finer passes carries that into the final field.
        At 40° (windows 140/70/22/10 px at 21.9 px per d43) that is the top
        3.2 d43, where T_DEM2D/T_PIV fell to 1.5-1.1 against 1.6-1.8 below;
      - or its mean displacement breaks the quarter rule of that window
        (|u| > W_1/4 px per frame, paper §2.4): beyond it the first pass
        loses the pairs the later passes refine (footage processed with
        `quarterRule warn`; `adapt` enlarges W_1 until the rule holds).

    granularProfiles marks those bins (column surfaceLayer = 1), leaves
    Tcorrected out there (nan) and names the rule in the table's header;
    calibratePIV leaves them out of the fit (-keepSurfaceLayer keeps them).

Usage
    const gf::PivSurfaceLayer layer = gf::PivSurfaceLayer::of(baseTop, flowHeight, pixelSize, {88, 44, 22, 10});
    if (layer.contains(zCentre, uPx)) ...
\*---------------------------------------------------------------------------*/
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace gf
{

struct PivSurfaceLayer
{
    double from = NAN;           //!< z [m] (chute frame) above which a bin centre is in the layer
    int largestWindow = 0;       //!< px

    //- px per frame: a quarter of the largest window
    double quarterLimit() const { return 0.25*largestWindow; }

    //- The layer of PIV profiles whose free surface is flowHeight [m] above baseTop [m]
    //  (NaN: unknown, only the quarter rule applies), at pixelSize [m], with these windows
    static PivSurfaceLayer of(double baseTop, double flowHeight, double pixelSize,
                              const std::vector<int>& windowSizes);

    bool contains(double zCentre, double displacementPx) const;

    //- The header line of a PIV profiles table: "surfaceLayer ..."
    std::string comment() const;
};

} // namespace gf
