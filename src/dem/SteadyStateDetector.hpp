/*---------------------------------------------------------------------------*\
Description
    gf::SteadyStateDetector: the paper's online steady-state criterion (§2.3):
    consecutive averaging intervals (0.25 s) whose mean flow velocity and
    velocity standard deviation change by less than 5 % and whose flow height
    changes by less than 10 %. A flow that accelerates slowly can pass that
    test pairwise, so the detector also fits a line to the mean velocity of the
    last `intervals` intervals and requires the fitted change over the window
    to stay below trendTolerance. A flow whose mean velocity falls below
    stoppedVelocity for two intervals is reported as stopped. With earliestTime
    set, no window whose last interval ends before it is steady (a model that
    must be sampled at a fixed time after the tilt, whatever its seed).

Usage
    gf::SteadyStateDetector detector(controls.steady);
    detector.add({t1, meanVelocity, velocityStd, flowHeight});
    if (detector.steady()) ...;  detector.report() says what was measured
\*---------------------------------------------------------------------------*/
#pragma once

#include "dem/DemControls.hpp"

#include <string>
#include <vector>

namespace gf
{

struct FlowInterval
{
    double endTime = 0;         //!< s since the tilt
    double meanVelocity = 0;    //!< m/s, downslope, flowing grains
    double velocityStd = 0;     //!< m/s, over grains and samples of the interval
    double flowHeight = 0;      //!< m above baseTop
    double kineticEnergy = 0;   //!< J, translational, flowing grains
};

class SteadyStateDetector
{
public:
    explicit SteadyStateDetector(SteadyStateCriteria criteria);

    void add(const FlowInterval& interval);
    const std::vector<FlowInterval>& intervals() const { return intervals_; }

    bool steady() const;
    bool stopped() const;
    //- Relative change of the fitted mean velocity over the last window (nan when too short)
    double trend() const;
    //- Largest pairwise relative changes over the last window: velocity, std, height
    std::vector<double> lastChanges() const;
    //- One line: the last interval's numbers and the changes against the criteria
    std::string report() const;

private:
    SteadyStateCriteria criteria_;
    std::vector<FlowInterval> intervals_;
};

} // namespace gf
