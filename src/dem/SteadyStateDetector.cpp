#include "dem/SteadyStateDetector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gf
{

namespace
{

double relativeChange(double a, double b)
{
    const double scale = std::max(std::abs(a), std::abs(b));
    return scale > 0 ? std::abs(b - a)/scale : 0.0;
}

} // namespace

SteadyStateDetector::SteadyStateDetector(SteadyStateCriteria criteria)
:
    criteria_(criteria)
{}

void SteadyStateDetector::add(const FlowInterval& interval)
{
    intervals_.push_back(interval);
}

std::vector<double> SteadyStateDetector::lastChanges() const
{
    const std::size_t n = intervals_.size();
    const std::size_t w = static_cast<std::size_t>(criteria_.intervals);
    std::vector<double> c(3, std::numeric_limits<double>::quiet_NaN());
    if (n < w)
    {
        return c;
    }
    c.assign(3, 0.0);
    for (std::size_t i = n - w + 1; i < n; ++i)
    {
        const FlowInterval& a = intervals_[i - 1];
        const FlowInterval& b = intervals_[i];
        c[0] = std::max(c[0], relativeChange(a.meanVelocity, b.meanVelocity));
        c[1] = std::max(c[1], relativeChange(a.velocityStd, b.velocityStd));
        c[2] = std::max(c[2], relativeChange(a.flowHeight, b.flowHeight));
    }
    return c;
}

double SteadyStateDetector::trend() const
{
    const std::size_t n = intervals_.size();
    const std::size_t w = static_cast<std::size_t>(criteria_.intervals);
    if (n < w)
    {
        return std::numeric_limits<double>::quiet_NaN();
    }
    double st = 0, sv = 0, stt = 0, stv = 0;
    for (std::size_t i = n - w; i < n; ++i)
    {
        const double t = intervals_[i].endTime, v = intervals_[i].meanVelocity;
        st += t; sv += v; stt += t*t; stv += t*v;
    }
    const double denom = w*stt - st*st;
    const double slope = denom > 0 ? (w*stv - st*sv)/denom : 0.0;
    const double mean = sv/w;
    const double span = intervals_[n - 1].endTime - intervals_[n - w].endTime;
    return mean != 0 ? std::abs(slope*span/mean) : std::numeric_limits<double>::infinity();
}

bool SteadyStateDetector::stopped() const
{
    const std::size_t n = intervals_.size();
    return n >= 2 && std::abs(intervals_[n - 1].meanVelocity) < criteria_.stoppedVelocity
        && std::abs(intervals_[n - 2].meanVelocity) < criteria_.stoppedVelocity;
}

bool SteadyStateDetector::steady() const
{
    if (intervals_.size() < static_cast<std::size_t>(criteria_.intervals) || stopped())
    {
        return false;
    }
    if (std::abs(intervals_.back().meanVelocity) < criteria_.stoppedVelocity)
    {
        return false;
    }
    // intervals end on whole frames: a tolerance of a microsecond on the interval's end
    if (intervals_.back().endTime < criteria_.earliestTime - 1e-6)
    {
        return false;
    }
    const std::vector<double> c = lastChanges();
    return c[0] < criteria_.tolerance && c[1] < criteria_.stdTolerance
        && c[2] < criteria_.heightTolerance && trend() < criteria_.trendTolerance;
}

std::string SteadyStateDetector::report() const
{
    std::ostringstream os;
    os.precision(4);
    if (intervals_.empty())
    {
        return "no interval measured";
    }
    const FlowInterval& f = intervals_.back();
    os << "t = " << f.endTime << " s: mean velocity " << f.meanVelocity << " m/s, std "
       << f.velocityStd << " m/s, flow height " << f.flowHeight << " m";
    const std::vector<double> c = lastChanges();
    if (!std::isnan(c[0]))
    {
        os << "; changes over the last " << criteria_.intervals << " intervals: velocity "
           << 100*c[0] << " % (< " << 100*criteria_.tolerance << "), std " << 100*c[1]
           << " % (< " << 100*criteria_.stdTolerance << "), height " << 100*c[2] << " % (< "
           << 100*criteria_.heightTolerance << "), trend " << 100*trend() << " % (< "
           << 100*criteria_.trendTolerance << ")";
    }
    return os.str();
}

} // namespace gf
