/*---------------------------------------------------------------------------*\
Description
    The steady-state criterion of the paper (§2.1, §2.3), after Arran et al.
    (2024): the record is cut into consecutive intervals (0.25 s); the flow is
    steady over consecutive intervals whose mean velocity and velocity
    standard deviation each change by less than `tolerance` (5 % for DEM, 10 %
    for footage) and whose flow height changes by less than `heightTolerance`
    (10 %) relative to the previous interval.

    A flow that still accelerates slowly can pass the interval test (0.3 m/s^2
    at 3 m/s is 2.5 % per 0.25 s), so a trend check is added: over a candidate
    window, the least-squares slope of the interval means, extrapolated over
    `trendDuration` (default 1 s, the duration Arran et al. analysed), must
    change the mean velocity and the flow height by less than their
    tolerances.

    The window is the earliest run of agreeing consecutive intervals that
    holds at least `minimumIntervals` intervals and passes the trend check;
    it starts at the start of the run's first interval and ends at the end of
    its last (or after `maximumDuration`, rounded down to whole intervals,
    when that is set). A run that fails
    the trend check is retried without its first interval.

    A frame's sample (sampleOf): the weighted mean and standard deviation of
    vx over its particles or valid vectors, and its flow height, the height
    above baseTop below which 99 % of the sample weight lies.

    Per-sample values are averaged per interval: mean velocity and velocity
    standard deviation are those of one frame (or PIV field); the interval
    value is their mean over the interval's samples. Only whole intervals are
    used.

Usage
    gf::SteadyWindowDetector::Options opt; opt.tolerance = 0.05;
    gf::SteadyWindowDetector detector(opt);
    gf::SteadyWindowDetector::Window w = detector.detect(samples);
    if (w.found) { w.start, w.end; }   else w.reason
\*---------------------------------------------------------------------------*/
#pragma once

#include "profiles/ProfileAccumulator.hpp"

#include <string>
#include <vector>

namespace gf
{

class SteadyWindowDetector
{
public:
    struct Options
    {
        double interval = 0.25;          //!< [s], Arran et al. 2024
        double tolerance = 0.05;         //!< DEM 5 %, footage 10 % (paper §2.1, §2.3)
        double heightTolerance = 0.10;   //!< paper §2.1
        double trendDuration = 1.0;      //!< [s]; <= 0 disables the trend check
        int minimumIntervals = 2;
        double maximumDuration = 0.0;    //!< [s]; 0 = as long as the run lasts
    };

    struct Sample
    {
        double time = 0;
        double meanVelocity = 0;
        double velocityStd = 0;
        double flowHeight = 0;
    };

    struct Interval
    {
        double start = 0, end = 0;
        int samples = 0;
        double meanVelocity = 0, velocityStd = 0, flowHeight = 0;
        bool agreesWithPrevious = false;
    };

    struct Window
    {
        bool found = false;
        double start = 0, end = 0;
        int firstInterval = -1, lastInterval = -1;
        std::string reason;                  //!< why none was found
        std::vector<Interval> intervals;
    };

    //- Share of the sample weight below the flow height (99th percentile of z)
    static constexpr double flowHeightQuantile = 0.99;

    explicit SteadyWindowDetector(const Options& options);

    //- One frame's sample: weighted mean and standard deviation of vx, and the
    //  flow height = weighted 99th percentile of z minus baseTop; NaN when empty
    static Sample sampleOf(double time, const std::vector<VelocitySample>& samples,
                           double baseTop);

    //- Samples in time order; throws gf::Error on bad options or unsorted times
    Window detect(const std::vector<Sample>& samples) const;

    //- Interval of a time t of a record that starts at t0 (as detect() counts)
    int intervalOf(double t, double t0) const;

    //- Interval statistics alone
    std::vector<Interval> intervals(const std::vector<Sample>& samples) const;

    const Options& options() const { return options_; }

private:
    bool agree(const Interval& previous, const Interval& next) const;
    bool trendOk(const std::vector<Interval>& intervals, int first, int last) const;

    Options options_;
};

} // namespace gf
