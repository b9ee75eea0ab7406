/*---------------------------------------------------------------------------*\
Description
    Progress of a long loop, with rate and ETA. The library does not print:
    Progress formats lines and hands them to a sink that the executable
    provides (Application gives one that draws a bar on a terminal and writes
    a line every `logInterval` seconds otherwise).

Usage
    gf::Progress progress("pivFoam SV1", nPairs, app.progressSink());
    for (...) { ...; progress.advance(); }   // thread-safe
    progress.finish();
    const double seconds = gf::secondsSince(start);   // start: a steady_clock time point
\*---------------------------------------------------------------------------*/
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace gf
{

//- Seconds of the steady clock since `start`
inline double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class Progress
{
public:
    //- sink(line, final): `final` is true for the closing line
    using Sink = std::function<void(const std::string& line, bool final)>;

    Progress(std::string label, long total, Sink sink, double intervalSeconds = 2.0);

    void advance(long n = 1);
    //- n done before this run (a resumed run): counted as done, not in the rate
    void resumedFrom(long n);
    void finish();

    long done() const { return done_.load(); }
    //- "label: 120/400 (30%) 14.2/s, ETA 0:19"
    std::string line() const;

    static std::string formatDuration(double seconds);

private:
    std::string label_;
    long total_;
    Sink sink_;
    double interval_;
    std::atomic<long> done_{0};
    std::atomic<long> resumed_{0};
    std::chrono::steady_clock::time_point start_, lastReport_;
    std::mutex mutex_;
};

} // namespace gf
