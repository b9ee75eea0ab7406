/*---------------------------------------------------------------------------*\
Description
    Time-averaged profiles over a steady window, in one pass over the frames.
    Each frame brings one ProfileAccumulator per subset (e.g. whole domain,
    SV1 slice, SV2 slice) and one steady-state sample. Frames are pooled per
    steady-state interval as they come (WeightedMoments merge exactly), so the
    frames need not be kept; once the window is known its intervals are
    pooled into the profile of each subset. With a given window, frames with
    t0 <= t <= t1 are pooled and no detection is done.

    Flow height of a subset: the mean, over the frames of the window, of each
    frame's flow height (SteadyWindowDetector::sampleOf: the height above
    baseTop below which 99 % of the sample weight lies). A frame may bring one
    flow height per subset; without them the steady-state sample's is used
    for every subset.

Usage
    gf::WindowedProfiles w(bins, 3, settings.steadyState, settings.steadyWindow);
    for (frame ...) w.addFrame(t, {whole, sv1, sv2}, gf::SteadyWindowDetector::sampleOf(...));
    gf::WindowedProfiles::Result r = w.finish();     // gf::Error when no steady window
    r.window.start, r.window.end, r.profiles[1], r.frames, r.flowHeight[1]
\*---------------------------------------------------------------------------*/
#pragma once

#include "profiles/ProfileAccumulator.hpp"
#include "profiles/SteadyWindowDetector.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace gf
{

class WindowedProfiles
{
public:
    struct Result
    {
        SteadyWindowDetector::Window window;
        bool windowGiven = false;
        std::vector<ProfileAccumulator> profiles;   //!< pooled over the window, per subset
        std::vector<double> flowHeight;             //!< [m] above baseTop, window mean, per subset (NaN: none)
        int frames = 0;                             //!< frames in the window
        int framesSeen = 0;
        double firstTime = 0, lastTime = 0;
    };

    WindowedProfiles(const HeightBins& bins, int subsets,
                     const SteadyWindowDetector::Options& options,
                     const std::optional<std::pair<double, double>>& window = std::nullopt);

    //- Frames in increasing time order; one accumulator per subset, and
    //  optionally one flow height per subset (default: sample.flowHeight)
    void addFrame(double time, const std::vector<ProfileAccumulator>& subsets,
                  const SteadyWindowDetector::Sample& sample,
                  const std::vector<double>& flowHeights = {});

    //- Throws gf::Error (with the detector's reason) when no window holds frames
    Result finish() const;

private:
    HeightBins bins_;
    int subsets_;
    SteadyWindowDetector detector_;
    std::optional<std::pair<double, double>> given_;
    //- Mean per subset of the finite flow heights of the frames marked in inWindow
    std::vector<double> meanFlowHeight(const std::vector<bool>& inWindow) const;

    std::vector<SteadyWindowDetector::Sample> samples_;
    std::vector<std::vector<double>> flowHeights_;                 //!< [frame][subset]
    std::vector<bool> inGiven_;                                    //!< [frame]
    std::vector<std::vector<ProfileAccumulator>> perInterval_;   //!< [interval][subset]
    std::vector<ProfileAccumulator> inGivenWindow_;
    int framesInGiven_ = 0;
};

} // namespace gf
