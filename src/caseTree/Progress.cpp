#include "caseTree/Progress.hpp"

#include <cmath>
#include <cstdio>

namespace gf
{

Progress::Progress(std::string label, long total, Sink sink, double intervalSeconds)
:
    label_(std::move(label)),
    total_(total),
    sink_(std::move(sink)),
    interval_(intervalSeconds),
    start_(std::chrono::steady_clock::now()),
    lastReport_(start_)
{}

std::string Progress::formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0) return "?";
    const long s = static_cast<long>(std::lround(seconds));
    char text[32];
    if (s >= 3600)
    {
        std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", s/3600, (s/60)%60, s%60);
    }
    else
    {
        std::snprintf(text, sizeof(text), "%ld:%02ld", s/60, s%60);
    }
    return text;
}

std::string Progress::line() const
{
    const long done = done_.load();
    const double elapsed = secondsSince(start_);
    // the rate of this run: what a resumed run found done took the killed run's time
    const double rate = elapsed > 0 ? (done - resumed_.load())/elapsed : 0.0;
    char text[256];
    if (total_ > 0)
    {
        const double eta = rate > 0 ? (total_ - done)/rate : NAN;
        std::snprintf(text, sizeof(text), "%s: %ld/%ld (%d%%) %.3g/s, elapsed %s, ETA %s",
                      label_.c_str(), done, total_, static_cast<int>(100.0*done/total_), rate,
                      formatDuration(elapsed).c_str(), formatDuration(eta).c_str());
    }
    else
    {
        std::snprintf(text, sizeof(text), "%s: %ld %.3g/s, elapsed %s", label_.c_str(), done, rate,
                      formatDuration(elapsed).c_str());
    }
    return text;
}

void Progress::advance(long n)
{
    done_ += n;
    if (!sink_) return;
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    if (std::chrono::duration<double>(now - lastReport_).count() >= interval_)
    {
        lastReport_ = now;
        sink_(line(), false);
    }
}

void Progress::resumedFrom(long n)
{
    done_ += n;
    resumed_ += n;
}

void Progress::finish()
{
    if (sink_) sink_(line(), true);
}

} // namespace gf
