/*---------------------------------------------------------------------------*\
Description
    The output of granularProfiles: profile tables (postProcessing/
    granularProfiles/<subset>/profiles.dat), transient maps (transient.dat)
    and the gnuplot scripts drawn from them (Figs 4, 6 and 9 of the paper).

    Columns of every profile table begin with
        z [m]     bin centre in the chute frame (z = 0 is the floor)
        zD43 []   bin centre above baseTop, in flow d43
        samples []  observations in the bin (particles x frames, or valid vectors)
    DEM:  vx vy vz [m/s], varX varY varZ [m^2/s^2], T2D T3D [m^2/s^2] (eqs 2, 1),
          solidFraction []
    PIV:  u w [m/s], varU varW [m^2/s^2], T [m^2/s^2] (eqs 3-4), the same in px/frame
          (uPx wPx varUPx varWPx TPx), and Tcorrected = k T [m^2/s^2] when
          constant/pivCalibration gives k.
    Bins above the highest bin with samples are left out; empty bins inside
    the profile are written as nan, never as zero.

    Surface velocity (a header line of profiles.dat): the mean velocity of
    the top of the flow, the bins whose centres lie less than surfaceBins
    bin heights below the flow height (the 99 % weight height above baseTop),
    each weighted by its sample weight.

Usage
    gf::DatTable t = gf::ProfileTables::demTable(profile, d43);
    gf::DatTable p = gf::ProfileTables::pivTable(profile, d43, pixelSize*frameRate, k);
    double v = gf::ProfileTables::surfaceVelocity(profile, flowHeight);   // units of meanX
    std::string gp = gf::ProfileTables::demPlot({"dem", "demSV1"}, "profiles.png");
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/DatWriter.hpp"
#include "profiles/PivSurfaceLayer.hpp"
#include "profiles/ProfileAccumulator.hpp"
#include "profiles/TransientProfiles.hpp"

#include <optional>
#include <string>
#include <vector>

namespace gf
{

class ProfileTables
{
public:
    static DatTable demTable(const Profile& p, double d43);
    //- With a surface layer: a last column surfaceLayer (1 in the layer, else 0), and no
    //  Tcorrected (nan) in the layer's bins
    static DatTable pivTable(const Profile& p, double d43, double metresPerSecondPerPx,
                             const std::optional<double>& temperatureFactor,
                             const std::optional<PivSurfaceLayer>& surfaceLayer = std::nullopt);

    //- Long format with a blank line between frames (gnuplot maps):
    //  t z zD43 u w T columnSamples regionSamples [Tcorrected = k T]
    static std::string transientText(const TransientProfiles& maps, double d43,
                                     double velocityToSI, const std::vector<std::string>& comments,
                                     const std::optional<double>& temperatureFactor = std::nullopt);

    //- 1-based column of `name` in the table layout
    static int column(const DatTable& t, const std::string& name);

    //- Fig 4 style: vx, T2D, T3D, variances against zD43 for each subset folder
    //  (paths relative to the script) that exists
    static std::string demPlot(const std::vector<std::string>& subsetFiles,
                               const std::vector<std::string>& titles, const std::string& png);
    //- Fig 6 style: PIV u, T (and k T) against DEM vx, T2D of the matching slice
    static std::string pivPlot(const std::string& pivFile, const std::string& demFile,
                               bool corrected, const std::string& png, const std::string& view);
    //- Fig 9 style maps of u and T over time and height, log colour scale
    static std::string transientPlot(const std::string& file, const std::string& png,
                                     const std::string& title);

    //- Last bin with samples (-1 when none)
    static int lastFilledBin(const Profile& p);

    //- Bins below the flow height that make up the surface velocity
    static constexpr int surfaceBins = 2;

    //- Weighted mean meanX of the bins whose centres lie in
    //  [flowHeight - surfaceBins binHeight, flowHeight) above baseTop; NaN when
    //  none of them has samples or flowHeight is not finite
    static double surfaceVelocity(const Profile& p, double flowHeight);
};

} // namespace gf
