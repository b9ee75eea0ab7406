/*---------------------------------------------------------------------------*\
Description
    gf::PivFoamCase: pivFoam's work on a case directory. For every view it opens
    the image sequence (images/<view>/, or the view's `footage` file named in
    constant/cameraProperties), forms the pairs, runs MultiPassPiv on each and
    writes piv/<view>/NNNNNN.vti (NNNNNN = index of the first image) and
    piv/<view>/piv.pvd. A pair whose .vti exists is skipped (resume) unless
    `overwrite`; every file is written atomically. One run per case at a
    time: pivFoam holds <case>/.pivFoam.lock (gf::StageLock; .pivFoam.rankN.lock for the
    other ranks of a -parallel run) while it runs. piv.pvd lists every
    NNNNNN.vti of the folder, also those outside this run's frame range. With several ranks each
    process takes every ranks-th pair; each then waits for the others' files
    (up to twice its own time + 60 s) and writes the same piv.pvd.

    Reads: system/pivDict (docs/dictionaries.md), constant/cameraProperties
    (pixelSize, frameRate, views/<v>/{pixelSize frameRate footage}, lens),
    images/<view>/viewInfo (pixelSize, origin, frameRate, flowD43) and
    times.dat when present, dem/chuteGeometry (flowD43) for [d43] windows.

    A pair with fewer valid vectors (flag 0, of all) than pivDict
    validation/minValidFraction (default 0.5) is counted, and a view with
    such pairs warned about with the shares.

    Before a view's first pair is skipped or computed, and before anything
    is written: pivDict read and checked, the windows against the size of
    the first image of the range, times.dat (every listed image present,
    a positive interval for every pair) and a range with at least one pair.

    quarterRule (pivDict): `warn` (default) warns when the first window is
    below 4x the largest displacement of the first pair; `adapt` first runs
    the chain on quarterRuleProbes pairs spread over the range and enlarges
    the first window to the smallest even size at least 4x the largest valid
    displacement measured with it, repeating with the new window until it
    holds (paper §2.4; the passes between keep halving, the last two stay:
    PivSettings::enlargeFirstWindow); the windows used are in the summary.

    Output arrays per vector (VTK ImageData in metres, x-z plane, origin =
    centre of the first window, j = 0 the lowest z, x fastest): u, w
    [px/frame, w positive up], U [m/s] (x, 0, z), flag (0 valid, 1 replaced,
    2 masked/no data), peakRatio, correlation.

Usage
    gf::PivFoamCase::Options o;  o.views = {"SV1"};
    gf::PivFoamCase piv(gf::CaseTree(caseDir), o);
    gf::PivFoamCase::Summary s = piv.run(log.progressSink(), [&](auto& w) { log.warning(w); });
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/Progress.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gf
{

class PivFoamCase
{
public:
    //- quarterRule adapt: pairs the first window is measured on
    static constexpr std::size_t quarterRuleProbes = 8;

    struct Options
    {
        std::vector<std::string> views;   //!< empty: pivDict `views`, else every view found
        bool overwrite = false;
        //- Override pivDict frames (unset: keep); the constructor rejects
        //  start < 0, end < 0, stride < 1 and start after end, naming the option;
        //  run() a range that selects no pair of a view (naming its number of images)
        std::optional<long> start, end, stride;
        std::string pairing;                    //!< override: timeResolved | pairwise
        //- Frame-range split between processes (pivFoam -parallel under mpirun):
        //  this process computes the pairs p with p % ranks == rank
        int rank = 0, ranks = 1;
    };

    struct ViewSummary
    {
        std::string name;
        long pairs = 0, computed = 0, skipped = 0;
        int width = 0, height = 0;
        int nx = 0, nz = 0;                     //!< vectors per pair
        std::vector<int> windowSizes;          //!< as used (after quarterRule adapt)
        int adaptedFrom = 0;                    //!< quarterRule adapt: the first window asked [px]
        double probeDisplacement = 0.0;         //!< quarterRule adapt: largest on the probe pairs [px]
        double pixelSize = 0.0, dt = 0.0, d43 = 0.0;
        double seconds = 0.0;                   //!< wall time of computed pairs
        double pivSeconds = 0.0;                //!< of which the correlation chain
        double pivCpuSeconds = 0.0;             //!< CPU time of the chain (all threads)
        double planSeconds = 0.0;               //!< FFTW planning, once before the first pair
        double validFraction = 0.0;             //!< mean over computed pairs
        long pairsBelowValid = 0;               //!< computed pairs below validation/minValidFraction
        bool undistorted = false;               //!< frames corrected with cameraProperties lens
        bool raw = false;                       //!< `validation off;`: the last pass as correlated
    };

    struct Summary
    {
        std::vector<ViewSummary> views;
    };

    using Warn = std::function<void(const std::string&)>;

    PivFoamCase(const CaseTree& tree, const Options& options);

    //- Every keyword of system/pivDict, as slash paths ("deformation/interpolation")
    static std::vector<std::string> pivDictKeywords();

    //- rank and size from the launcher's environment (Open MPI, MPICH/PMI,
    //  MVAPICH, Slurm); (0, 1) when not launched by one
    static std::pair<int, int> launcherRank();

    Summary run(const Progress::Sink& progress, const Warn& warn) const;

private:
    CaseTree tree_;
    Options options_;
};

} // namespace gf
