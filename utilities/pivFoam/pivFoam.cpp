/*---------------------------------------------------------------------------*\
Application
    pivFoam

Description
    Multi-pass window-deformation PIV of a case's side-view images, after
    PIVlab's piv_FFTmulti (paper section 2.4): up to 4 passes, windows in px
    or d43 (paper: 4/2/1/0.5 d43), 50 % overlap, FFT correlation, 2x3-point
    Gaussian sub-pixel, normalised median validation, image deformation.

    Reads   system/pivDict, constant/cameraProperties, images/<view>/ (image
            files, a multi-page TIFF or a video), viewInfo, times.dat,
            dem/chuteGeometry (flowD43, for windows in [d43])
    Writes  piv/<view>/NNNNNN.vti per pair (NNNNNN = first image) and
            piv/<view>/piv.pvd (every .vti of the folder, also those of other
            ranges). Pairs whose output exists are skipped.
    pivDict quarterRule adapt: the first window is measured on 8 probe pairs
    and enlarged to 4x the largest displacement (paper section 2.4).
    Threads: OMP_NUM_THREADS over the windows; with -parallel under mpirun the
    ranks split the pairs (no MPI library needed). See docs/pivFoam.md.
    One run per case at a time: a second pivFoam on the case exits with a
    message naming the holder's pid and host (<case>/.pivFoam.lock).

Usage
    pivFoam -case cases/chuteFixed38
    pivFoam -case cases/chuteFixed38 -view SV1 -start 100 -end 400 -stride 2
    pivFoam -case cases/experiment -pairing pairwise -overwrite
    mpirun -np 4 pivFoam -case cases/chuteFixed38 -parallel    (ranks split the pairs)
\*---------------------------------------------------------------------------*/
#include "caseTree/Application.hpp"
#include "caseTree/Format.hpp"
#include "piv/PivFoamCase.hpp"

#include <cstdio>
#include <tuple>

using namespace gf;

namespace
{

//- The summary of a view: pairs, windows, the grid (that of the existing fields when every
//  pair was done already; left out when none can be read) and, of computed pairs, % valid
std::string viewLine(const PivFoamCase::ViewSummary& v)
{
    std::string windows;
    for (int w : v.windowSizes) windows += (windows.empty() ? "" : "/") + std::to_string(w);
    std::string line = "view " + v.name + ": " + std::to_string(v.pairs) + " pairs ("
        + std::to_string(v.computed) + " computed, " + std::to_string(v.skipped)
        + " already done), windows " + windows + " px";
    if (v.nx > 0 && v.nz > 0)
    {
        line += ", " + std::to_string(v.nx) + " x " + std::to_string(v.nz) + " vectors";
    }
    if (v.computed > 0) line += ", " + formatFixed(100.0 * v.validFraction, 1) + " % valid";
    return line + (v.raw ? " (validation off: the last pass as correlated, nothing replaced)" : "");
}

} // namespace

int main(int argc, char** argv)
{
    ArgSpec spec("pivFoam", "Multi-pass window-deformation PIV of the image sequences of a case.");
    spec.addOption("view", "NAME", "process only this view (default: pivDict views, else all)");
    spec.addOption("start", "N", "first image of the range (position in the sequence, >= 0)");
    spec.addOption("end", "N", "last image of the range (inclusive, not before -start)");
    spec.addOption("stride", "N", "use every N-th pair (N >= 1)");
    spec.addOption("pairing", "MODE", "timeResolved (i, i+1) or pairwise (1-2, 3-4)");
    spec.addBoolOption("overwrite", "recompute pairs whose output exists");
    spec.allowParallel();
    spec.addDictionary("system/pivDict");
    spec.addDictionary("constant/cameraProperties");
    spec.addExample("pivFoam -case cases/chuteFixed38");
    spec.addExample("pivFoam -case cases/chuteFixed38 -view SV1 -start 100 -end 400 -stride 2");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        PivFoamCase::Options options;
        if (args.found("view")) options.views = {args.option("view")};
        if (args.found("start")) options.start = args.optionInt("start");
        if (args.found("end")) options.end = args.optionInt("end");
        if (args.found("stride")) options.stride = args.optionInt("stride");
        if (args.found("pairing")) options.pairing = args.option("pairing");
        options.overwrite = args.found("overwrite");
        if (args.parallel())
        {
            std::tie(options.rank, options.ranks) = PivFoamCase::launcherRank();
            log.info("rank " + std::to_string(options.rank) + " of " + std::to_string(options.ranks)
                     + ": pairs p with p mod " + std::to_string(options.ranks) + " = "
                     + std::to_string(options.rank));
        }

        const CaseTree tree(args.caseDir());
        const PivFoamCase pivCase(tree, options);   // checks the options before the case is locked
        // one lock per rank: <case>/.pivFoam.lock, .pivFoam.rankN.lock (PivFoamCase::lockFile)
        const StageLock lock(tree, "pivFoam", {options.rank == 0 ? "" : "rank" + std::to_string(options.rank)}, log);
        const PivFoamCase::Summary s = pivCase.run
        (
            log.progressSink(), [&log](const std::string& w) { log.warning(w); }
        );
        for (const PivFoamCase::ViewSummary& v : s.views)
        {
            log.info(viewLine(v));
            if (v.adaptedFrom > 0 && v.adaptedFrom != v.windowSizes[0])
            {
                log.info("view " + v.name + ": quarterRule adapt: first window " + std::to_string(v.adaptedFrom)
                         + " -> " + std::to_string(v.windowSizes[0]) + " px (largest displacement "
                         + formatFixed(v.probeDisplacement, 2) + " px on "
                         + std::to_string(gf::PivFoamCase::quarterRuleProbes) + " probe pairs)");
            }
            else if (v.adaptedFrom > 0)
            {
                log.info("view " + v.name + ": quarterRule adapt: first window " + std::to_string(v.adaptedFrom)
                         + " px kept (largest displacement " + formatFixed(v.probeDisplacement, 2)
                         + " px on the probe pairs)");
            }
            if (v.undistorted)
            {
                log.info("view " + v.name + ": frames undistorted with the lens model of constant/cameraProperties");
            }
            if (v.computed > 0)
            {
                log.info("view " + v.name + ": " + formatFixed(v.seconds / v.computed, 3)
                         + " s per pair (" + formatFixed(v.pivSeconds / v.computed, 3)
                         + " s correlation chain, " + formatFixed(v.pivCpuSeconds / v.computed, 3)
                         + " s CPU) on " + std::to_string(v.width) + " x "
                         + std::to_string(v.height) + " px; FFTW plans " + formatFixed(v.planSeconds, 3)
                         + " s once");
            }
        }
        return 0;
    });
}
