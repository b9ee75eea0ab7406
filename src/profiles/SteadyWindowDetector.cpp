#include "profiles/SteadyWindowDetector.hpp"

#include "caseDict/Error.hpp"
#include "profiles/WeightedMoments.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

bool within(double previous, double next, double tolerance)
{
    return std::isfinite(previous) && std::isfinite(next)
        && std::abs(next - previous) <= tolerance*std::abs(previous);
}

//- Least-squares slope of y against x
double slope(const std::vector<double>& x, const std::vector<double>& y)
{
    const double n = double(x.size());
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        mx += x[i]/n;
        my += y[i]/n;
    }
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        sxy += (x[i] - mx)*(y[i] - my);
        sxx += (x[i] - mx)*(x[i] - mx);
    }
    return sxx > 0 ? sxy/sxx : 0.0;
}

} // namespace


SteadyWindowDetector::Sample SteadyWindowDetector::sampleOf
(
    double time, const std::vector<VelocitySample>& samples, double baseTop
)
{
    Sample out;
    out.time = time;
    WeightedMoments vx;
    std::vector<std::pair<double, double>> heights;
    heights.reserve(samples.size());
    for (const VelocitySample& s : samples)
    {
        vx.add(s.vx, s.weight);
        if (s.weight > 0 && std::isfinite(s.z))
        {
            heights.emplace_back(s.z, s.weight);
        }
    }
    out.meanVelocity = vx.mean();
    out.velocityStd = std::sqrt(vx.variance());
    out.flowHeight = NAN;
    if (!heights.empty())
    {
        std::sort(heights.begin(), heights.end());
        const double target = flowHeightQuantile*vx.weight();
        double cumulative = 0;
        for (const auto& [z, w] : heights)
        {
            cumulative += w;
            out.flowHeight = z - baseTop;
            if (cumulative >= target)
            {
                break;
            }
        }
    }
    return out;
}


SteadyWindowDetector::SteadyWindowDetector(const Options& options)
:
    options_(options)
{
    if (!(options.interval > 0) || !(options.tolerance > 0) || !(options.heightTolerance > 0))
    {
        throw Error("steady-state interval, tolerance and heightTolerance must be positive");
    }
    if (options.minimumIntervals < 2)
    {
        throw Error("steady state needs at least 2 intervals to compare, minimumIntervals is "
                    + std::to_string(options.minimumIntervals));
    }
}


std::vector<SteadyWindowDetector::Interval>
SteadyWindowDetector::intervals(const std::vector<Sample>& samples) const
{
    std::vector<Interval> out;
    if (samples.size() < 2)
    {
        return out;
    }
    for (std::size_t i = 1; i < samples.size(); ++i)
    {
        if (!(samples[i].time > samples[i - 1].time))
        {
            std::ostringstream msg;
            msg << "steady-state samples are not in increasing time order at t = "
                << samples[i].time << " s";
            throw Error(msg.str());
        }
    }
    const double t0 = samples.front().time;
    const double spacing = (samples.back().time - t0)/double(samples.size() - 1);
    // the record covers [t0, tLast + spacing): only whole intervals inside it
    const int count = int(std::floor((samples.back().time - t0 + spacing)/options_.interval + 1e-9));
    out.resize(std::max(count, 0));
    for (int k = 0; k < int(out.size()); ++k)
    {
        out[k].start = t0 + k*options_.interval;
        out[k].end = t0 + (k + 1)*options_.interval;
    }
    for (const Sample& s : samples)
    {
        const int k = intervalOf(s.time, t0);
        if (k < 0 || k >= int(out.size()))
        {
            continue;
        }
        Interval& iv = out[k];
        ++iv.samples;
        iv.meanVelocity += s.meanVelocity;
        iv.velocityStd += s.velocityStd;
        iv.flowHeight += s.flowHeight;
    }
    for (std::size_t k = 0; k < out.size(); ++k)
    {
        Interval& iv = out[k];
        if (iv.samples > 0)
        {
            iv.meanVelocity /= iv.samples;
            iv.velocityStd /= iv.samples;
            iv.flowHeight /= iv.samples;
        }
        else
        {
            iv.meanVelocity = iv.velocityStd = iv.flowHeight = NAN;
        }
        iv.agreesWithPrevious = k > 0 && agree(out[k - 1], iv);
    }
    return out;
}


int SteadyWindowDetector::intervalOf(double t, double t0) const
{
    return int(std::floor((t - t0)/options_.interval + 1e-9));
}


bool SteadyWindowDetector::agree(const Interval& previous, const Interval& next) const
{
    return within(previous.meanVelocity, next.meanVelocity, options_.tolerance)
        && within(previous.velocityStd, next.velocityStd, options_.tolerance)
        && within(previous.flowHeight, next.flowHeight, options_.heightTolerance);
}


bool SteadyWindowDetector::trendOk
(
    const std::vector<Interval>& ivs, int first, int last
) const
{
    if (options_.trendDuration <= 0)
    {
        return true;
    }
    std::vector<double> t, u, h;
    double meanU = 0, meanH = 0;
    for (int k = first; k <= last; ++k)
    {
        t.push_back(0.5*(ivs[k].start + ivs[k].end));
        u.push_back(ivs[k].meanVelocity);
        h.push_back(ivs[k].flowHeight);
        meanU += ivs[k].meanVelocity/(last - first + 1);
        meanH += ivs[k].flowHeight/(last - first + 1);
    }
    const double driftU = std::abs(slope(t, u))*options_.trendDuration;
    const double driftH = std::abs(slope(t, h))*options_.trendDuration;
    return driftU <= options_.tolerance*std::abs(meanU)
        && driftH <= options_.heightTolerance*std::abs(meanH);
}


SteadyWindowDetector::Window SteadyWindowDetector::detect(const std::vector<Sample>& samples) const
{
    Window w;
    w.intervals = intervals(samples);
    const int n = int(w.intervals.size());
    if (n < options_.minimumIntervals)
    {
        std::ostringstream msg;
        msg << "the record holds " << n << " whole interval(s) of " << options_.interval
            << " s, fewer than the " << options_.minimumIntervals << " needed";
        w.reason = msg.str();
        return w;
    }
    bool sawRun = false;
    for (int first = 0; first + 1 < n; ++first)
    {
        int last = first;
        while (last + 1 < n && w.intervals[last + 1].agreesWithPrevious)
        {
            ++last;
        }
        if (last - first + 1 < options_.minimumIntervals)
        {
            continue;
        }
        sawRun = true;
        if (!trendOk(w.intervals, first, last))
        {
            continue;
        }
        w.found = true;
        w.firstInterval = first;
        w.lastInterval = last;
        w.start = w.intervals[first].start;
        w.end = w.intervals[last].end;
        if (options_.maximumDuration > 0)
        {
            const int whole = std::max
            (
                options_.minimumIntervals,
                int(std::floor(options_.maximumDuration/options_.interval + 1e-9))
            );
            w.lastInterval = std::min(last, first + whole - 1);
            w.end = w.intervals[w.lastInterval].end;
        }
        return w;
    }
    std::ostringstream msg;
    if (sawRun)
    {
        msg << "consecutive intervals agree within " << 100*options_.tolerance
            << " % but the mean velocity or flow height still drifts by more than that over "
            << options_.trendDuration << " s (still accelerating?)";
    }
    else
    {
        msg << "no " << options_.minimumIntervals << " consecutive intervals of "
            << options_.interval << " s agree within " << 100*options_.tolerance
            << " % (velocity, spread) and " << 100*options_.heightTolerance << " % (height)";
    }
    w.reason = msg.str();
    return w;
}

} // namespace gf
