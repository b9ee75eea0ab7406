/*---------------------------------------------------------------------------*\
Application
    trackBoundary

Description
    Frame-by-frame flow-substrate boundary of a transient (erodible-bed) case
    (paper §2.5, §3.3.2, Figs 3 and 9): the velocity profile of a column of
    columnWidth (23 d43) in every PIV field, or in every DEM frame, divided into
    true substrate, buffer, flow and gaseous zones. Writes
    postProcessing/trackBoundary/zones.dat, velocityMap.dat, trackBoundary.gp,
    and the maps velocityMap.png and temperatureMap.png (gnuplot).
    Settings in system/postProcessDict, sub-dictionary boundary
    (docs/trackBoundary.md, docs/dictionaries.md).

Usage
    trackBoundary -case cases/chuteErodible31
    trackBoundary -case cases/chuteErodible31 -source dem
    trackBoundary -case cases/chuteErodible31 -view SV2 -x 0.004
\*---------------------------------------------------------------------------*/
#include "boundary/TrackBoundary.hpp"
#include "caseTree/Application.hpp"
#include "caseTree/Gnuplot.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

using namespace gf;

int main(int argc, char** argv)
{
    ArgSpec spec("trackBoundary",
                 "Track the flow-substrate boundary (substrate, buffer, flow zones) frame by frame.");
    spec.addOption("source", "piv|dem", "profiles from PIV fields (default) or DEM truth frames");
    spec.addOption("view", "NAME", "the PIV view (default SV1, or boundary/view)");
    spec.addOption("x", "METRES", "x of the column centre (default: centre of the field)");
    spec.addBoolOption("noPlot", "write the gnuplot script but do not run gnuplot");
    spec.addDictionary("system/postProcessDict");
    spec.addExample("trackBoundary -case cases/chuteErodible31");
    spec.addExample("trackBoundary -case cases/chuteErodible31 -source dem");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        CaseTree tree(args.caseDir());
        TrackBoundaryOptions options;
        options.source = args.optionOrDefault("source", "");
        options.view = args.optionOrDefault("view", "");
        if (args.found("x"))
        {
            options.columnCentre = args.optionDouble("x");
            if (!std::isfinite(*options.columnCentre))
            {
                throw Error("-x must be a finite x of the column centre in metres (got '"
                            + args.option("x") + "')");
            }
        }
        const TrackBoundary stage(tree, options);
        // one run per output folder (the source, and the view of piv)
        const StageLock lock(tree, "trackBoundary", {stage.source() + (stage.source() == "piv" ? stage.view() : "")}, log);

        std::ostringstream what;
        what << stage.frames() << " " << stage.source() << " frames"
             << (stage.source() == "piv" ? " of view " + stage.view() : "")
             << ", column " << stage.columnWidth() << " m, threshold "
             << stage.thresholdPxPerFrame() << " px/frame (" << stage.threshold() << " m/s)";
        log.info(what.str());
        Progress progress("trackBoundary", stage.frames(), log.progressSink());
        std::vector<fs::path> skipped;
        const BoundaryTracker tracker = stage.run([&] { progress.advance(); }, &skipped);
        progress.finish();
        if (!skipped.empty())
        {
            log.warning(std::to_string(skipped.size()) + " frames left out: fewer than 4 heights with data"
                        " in the column (first: " + tree.display(skipped.front()) + ")");
        }
        std::size_t noBuffer = 0;
        for (const ZoneProfile& z : tracker.zones()) noBuffer += z.hasFlow && !z.hasBuffer;

        std::ostringstream summary;
        summary << "initial bed level " << tracker.initialBedLevel() << " m (median of "
                << stage.framesBeforeFront() << " frames before the front), maximum erosion depth "
                << tracker.maxErosionDepth() << " m; buffer zone with R^2 >= 0.9 in "
                << 100.0*tracker.bufferFraction(0.9) << " % of the frames with flow; no buffer zone in "
                << noBuffer << " frames";
        log.info(summary.str());
        const fs::path out = stage.outputDir();
        log.info("wrote " + tree.display(out / "zones.dat"));

        if (!args.found("noPlot"))
        {
            const GnuplotRun plot = runGnuplot(out / "trackBoundary.gp");
            if (!plot.ok) log.warning(plot.message);
            for (const fs::path& image : plot.images) log.info("wrote " + tree.display(image));
        }
        return 0;
    });
}
