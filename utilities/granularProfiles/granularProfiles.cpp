/*---------------------------------------------------------------------------*\
Application
    granularProfiles

Description
    Velocity, variance and granular-temperature profiles of a case at height
    intervals of binHeight (1 d43) above the rough base (paper §2.5):

    -source dem        DEM truth from dem/frames: volume-weighted means and
                       variances, T_2D (eq 2), T_3D (eq 1), solid fraction, for
                       the whole domain (subset dem) and the near-wall slices
                       seen by the side views (demSV1, demSV2: centres within
                       depthOfField of the wall); crossSlope.dat in each: the free
                       surface's velocity across the chute (what a camera above
                       the flow sees; the half next to each view's wall)
    -source piv        PIV of one view (-view SV1, subset pivSV1): valid vectors
                       only, T_PIV = 1/2 <u'^2 + w'^2> (eqs 3-4) about each bin's
                       time mean; also k T_PIV when constant/pivCalibration exists
    -transient         frame by frame instead (flows that never become steady):
                       mean velocity over a columnWidth column, T from the
                       spatial variance in a regionWidth region of the same frame

    The steady window is system/postProcessDict's steadyWindow, or for PIV of
    synthetic footage the window of the DEM profiles (like for like), or the
    paper's criterion (SteadyWindowDetector). It is written in each header.

    Output: postProcessing/granularProfiles/<subset>/profiles.dat (or
    transient.dat), steadyState.dat (interval statistics), a gnuplot script
    beside each and the PNG it draws.

Usage
    granularProfiles -case cases/chuteFixed38 -source dem
    granularProfiles -case cases/chuteFixed38 -source piv -view SV1
    granularProfiles -case cases/erodible -source piv -view SV1 -transient

    The driver is gf::GranularProfilesCase (src/profiles).
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "caseTree/Application.hpp"
#include "profiles/GranularProfilesCase.hpp"

using namespace gf;

int main(int argc, char** argv)
{
    ArgSpec spec(GranularProfilesCase::stage, "Velocity, variance and granular-temperature profiles (DEM truth or PIV).");
    spec.addOption("source", "dem|piv", "DEM frames or PIV fields (default dem)");
    spec.addOption("view", "NAME", "the side view of -source piv (default SV1)");
    spec.addBoolOption("transient", "frame-by-frame maps instead of steady-window averages");
    spec.addBoolOption("detectWindow", "PIV: detect the steady window even when DEM profiles give one");
    spec.addBoolOption("allFrames", "average over every frame (the record is steady already, as "
                       "demChuteFoam samples it); as 'steadyWindow all;'");
    spec.addDictionary("system/postProcessDict");
    spec.addDictionary("constant/cameraProperties");
    spec.addDictionary("constant/pivCalibration");
    spec.addExample("granularProfiles -case cases/chuteFixed38 -source dem");
    spec.addExample("granularProfiles -case cases/chuteFixed38 -source piv -view SV2");
    spec.addExample("granularProfiles -case cases/erodible -source piv -transient");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        const CaseTree tree(args.caseDir());
        const std::string source = args.optionOrDefault("source", "dem");
        if (source != "dem" && source != "piv")
        {
            throw Error("-source must be one of: dem piv (got '" + source + "')");
        }
        const std::string view = args.optionOrDefault("view", "SV1");
        ProfileSettings settings = ProfileSettings::read(tree, source, source == "piv" ? view : "");
        if (args.found("allFrames"))
        {
            settings.steadyWindow = ProfileSettings::allFrames();
        }
        // one run per output folder: dem, piv<view>, each steady or transient
        const StageLock lock(tree, GranularProfilesCase::stage, {(source == "dem" ? "dem" : "piv" + view)
                                             + (args.found("transient") ? ".transient" : "")}, log);
        GranularProfilesCase run(tree, settings, log);
        if (source == "dem")
        {
            return run.dem(args.found("transient"));
        }
        return run.piv(view, args.found("transient"), args.found("detectWindow"));
    });
}
