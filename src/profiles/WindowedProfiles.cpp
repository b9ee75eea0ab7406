#include "profiles/WindowedProfiles.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

WindowedProfiles::WindowedProfiles
(
    const HeightBins& bins, int subsets, const SteadyWindowDetector::Options& options,
    const std::optional<std::pair<double, double>>& window
)
:
    bins_(bins),
    subsets_(subsets),
    detector_(options),
    given_(window),
    inGivenWindow_(subsets, ProfileAccumulator(bins))
{}


void WindowedProfiles::addFrame
(
    double time, const std::vector<ProfileAccumulator>& subsets,
    const SteadyWindowDetector::Sample& sample, const std::vector<double>& flowHeights
)
{
    if (int(subsets.size()) != subsets_)
    {
        throw Error("a frame brings " + std::to_string(subsets.size()) + " subsets, expected "
                    + std::to_string(subsets_));
    }
    if (!flowHeights.empty() && int(flowHeights.size()) != subsets_)
    {
        throw Error("a frame brings " + std::to_string(flowHeights.size()) + " flow heights, "
                    "expected " + std::to_string(subsets_));
    }
    if (!samples_.empty() && !(time > samples_.back().time))
    {
        std::ostringstream msg;
        msg << "frames are not in increasing time order at t = " << time << " s";
        throw Error(msg.str());
    }
    SteadyWindowDetector::Sample s = sample;
    s.time = time;
    samples_.push_back(s);
    flowHeights_.push_back(flowHeights.empty()
                           ? std::vector<double>(subsets_, sample.flowHeight) : flowHeights);

    if (given_)
    {
        const double span = given_->second - given_->first;
        const double tiny = std::isfinite(span) ? 1e-9*span : 0.0;
        const bool in = time >= given_->first - tiny && time <= given_->second + tiny;
        inGiven_.push_back(in);
        if (in)
        {
            for (int k = 0; k < subsets_; ++k) inGivenWindow_[k].merge(subsets[k]);
            ++framesInGiven_;
        }
        return;
    }
    const int interval = detector_.intervalOf(time, samples_.front().time);
    while (int(perInterval_.size()) <= interval)
    {
        perInterval_.emplace_back(subsets_, ProfileAccumulator(bins_));
    }
    for (int k = 0; k < subsets_; ++k) perInterval_[interval][k].merge(subsets[k]);
}


WindowedProfiles::Result WindowedProfiles::finish() const
{
    Result r;
    r.framesSeen = int(samples_.size());
    if (samples_.empty())
    {
        throw Error("no frames to average");
    }
    r.firstTime = samples_.front().time;
    r.lastTime = samples_.back().time;
    r.profiles.assign(subsets_, ProfileAccumulator(bins_));
    if (given_)
    {
        r.windowGiven = true;
        r.window.found = true;
        // an unbounded window (steadyWindow all) is reported as the record it covers
        const double spacing = r.framesSeen > 1
            ? (r.lastTime - r.firstTime)/(r.framesSeen - 1) : 0.0;
        r.window.start = std::max(given_->first, r.firstTime);
        r.window.end = std::isfinite(given_->second) ? given_->second : r.lastTime + spacing;
        r.window.intervals = detector_.intervals(samples_);
        if (framesInGiven_ == 0)
        {
            std::ostringstream msg;
            msg << "no frame lies in the steady window " << given_->first << " to "
                << given_->second << " s (frames span " << r.firstTime << " to " << r.lastTime
                << " s)";
            throw Error(msg.str()).forKeyword("steadyWindow");
        }
        r.profiles = inGivenWindow_;
        r.frames = framesInGiven_;
        r.flowHeight = meanFlowHeight(inGiven_);
        return r;
    }
    r.window = detector_.detect(samples_);
    if (!r.window.found)
    {
        std::ostringstream msg;
        msg << "no steady window in " << r.firstTime << " to " << r.lastTime << " s: "
            << r.window.reason << " (give one as steadyWindow (t0 t1) [s] in "
            << "system/postProcessDict; steadyWindow all or -allFrames when every frame is "
            << "steady, as demChuteFoam records them; or use -transient)";
        throw Error(msg.str());
    }
    for (int i = r.window.firstInterval; i <= r.window.lastInterval; ++i)
    {
        for (int k = 0; k < subsets_; ++k) r.profiles[k].merge(perInterval_[i][k]);
    }
    r.frames = r.profiles.front().frames();
    std::vector<bool> inWindow;
    for (const SteadyWindowDetector::Sample& s : samples_)
    {
        const int i = detector_.intervalOf(s.time, samples_.front().time);
        inWindow.push_back(i >= r.window.firstInterval && i <= r.window.lastInterval);
    }
    r.flowHeight = meanFlowHeight(inWindow);
    return r;
}


std::vector<double> WindowedProfiles::meanFlowHeight(const std::vector<bool>& inWindow) const
{
    std::vector<double> sum(subsets_, 0.0);
    std::vector<int> count(subsets_, 0);
    for (std::size_t f = 0; f < flowHeights_.size(); ++f)
    {
        if (!inWindow[f]) continue;
        for (int k = 0; k < subsets_; ++k)
        {
            if (std::isfinite(flowHeights_[f][k]))
            {
                sum[k] += flowHeights_[f][k];
                ++count[k];
            }
        }
    }
    std::vector<double> mean(subsets_, NAN);
    for (int k = 0; k < subsets_; ++k)
    {
        if (count[k] > 0) mean[k] = sum[k]/count[k];
    }
    return mean;
}

} // namespace gf
