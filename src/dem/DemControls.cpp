#include "dem/DemControls.hpp"

#include "caseDict/Dictionary.hpp"
#include "granular/Material.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

// the longest time any entry may give: frame and step counts (time x frameRate x steps per
// frame) stay far inside a long, and 1e4 s is years of this machine's DEM
constexpr double longestTime = 1e4;   // s

} // namespace

std::vector<std::string> DemControls::controlKeywords()
{
    return {"application", "endTime", "sampleDuration", "frameRate", "restartInterval",
            "writeInterval", "randomSeed"};
}


std::vector<std::string> DemControls::demKeywords(bool erodible)
{
    std::vector<std::string> k{"rayleighFraction", "timeStep", "neighbourSkin", "fillFraction",
        "settleTime", "startVelocity", "statsRate", "decomposition"};
    if (erodible) k.push_back("relaxTime");
    for (const char* s : {"interval", "tolerance", "intervals", "stdTolerance", "heightTolerance",
                          "trendTolerance", "stoppedVelocity", "earliestTime"})
    {
        k.push_back(std::string("steadyState/") + s);
    }
    return k;
}


namespace
{

//- system/controlDict: times, frame rate, intervals, seed
void readControl(const Dictionary& control, DemControls& c)
{
    c.endTime = control.requireRange("endTime", control.lookup<double>("endTime", "s"), 0,
                                     longestTime, false, "s");
    c.sampleDuration = control.requireRange("sampleDuration",
        control.lookup<double>("sampleDuration", "s"), 0, longestTime, false, "s");
    c.frameRate = control.requireRange("frameRate",
        control.lookupOrDefault<double>("frameRate", "Hz", 1800.0), 0, 1e6, false, "Hz");
    c.writeInterval = control.requireRange("writeInterval",
        control.lookupOrDefault<double>("writeInterval", "s", 0.05), 0, longestTime, true, "s");
    c.restartInterval = control.requireRange("restartInterval",
        control.lookupOrDefault<double>("restartInterval", "s", 0.5), 0, longestTime, true, "s");
    const long seed = control.lookupOrDefault<long>("randomSeed", 12345L);
    if (seed <= 0)
    {
        throw control.error("'randomSeed' = " + std::to_string(seed) + " must be a positive integer",
                            "randomSeed");
    }
    c.randomSeed = static_cast<std::uint64_t>(seed);
    if (c.sampleDuration > c.endTime)
    {
        std::ostringstream msg;
        msg << "'sampleDuration' = " << c.sampleDuration << " s is longer than endTime " << c.endTime
            << " s";
        throw control.error(msg.str(), "sampleDuration");
    }

}

//- The time step: demDict's (a divisor of the frame period, below the Rayleigh time), else the
//  largest divisor of the frame period not above rayleighFraction x T_R
void readTimeStep(const Dictionary& dem, const Material& material, DemControls& c)
{
    const double framePeriod = 1.0/c.frameRate;
    std::ostringstream why;
    why.precision(6);
    if (dem.found("timeStep"))
    {
        c.timeStep = dem.requireRange("timeStep", dem.lookup<double>("timeStep", "s"), 0,
                                      longestTime, false, "s");
        const double ratio = framePeriod/c.timeStep;
        c.stepsPerFrame = std::lround(ratio);
        if (c.stepsPerFrame < 1 || std::abs(ratio - c.stepsPerFrame) > 1e-6*ratio)
        {
            std::ostringstream msg;
            msg << "timeStep: the frame period 1/frameRate = " << framePeriod << " s is not a multiple of"
                << " timeStep " << c.timeStep << " s (ratio " << ratio << ")";
            throw dem.error(msg.str(), "timeStep");
        }
        c.timeStep = framePeriod/c.stepsPerFrame;
        const double tr = material.rayleighTime(material.psd.minDiameter());
        if (c.timeStep > tr)
        {
            // above T_R a contact lasts less than a step: grains pass through each other and
            // LAMMPS loses atoms (1/frameRate, 52 x T_R, was accepted)
            std::ostringstream msg;
            msg.precision(4);
            msg << "timeStep " << c.timeStep << " s is " << c.timeStep/tr << " x the Rayleigh time "
                << tr << " s of the smallest grain (d = " << material.psd.minDiameter()
                << " m): contacts are not resolved above 1 x (0.1-0.3 is usual); leave timeStep out"
                   " and rayleighFraction (0.2) sets it";
            throw dem.error(msg.str(), "timeStep");
        }
        why << "time step " << c.timeStep << " s given in demDict (" << c.timeStep/tr
            << " x Rayleigh time " << tr << " s of the smallest grain, d = "
            << material.psd.minDiameter() << " m)";
    }
    else
    {
        const double fraction = dem.requireRange("rayleighFraction",
            dem.lookupOrDefault<double>("rayleighFraction", 0.2), 0, 1);
        const double dMin = material.psd.minDiameter();
        const double tr = material.rayleighTime(dMin);
        c.stepsPerFrame = static_cast<long>(std::ceil(framePeriod/(fraction*tr) - 1e-9));
        c.timeStep = framePeriod/c.stepsPerFrame;
        why << "time step " << c.timeStep << " s = " << c.timeStep/tr << " x Rayleigh time "
            << tr << " s of the smallest grain (d = " << dMin << " m, E = "
            << material.youngsModulus << " Pa): the largest divisor of 1/frameRate = "
            << framePeriod << " s not above " << fraction << " x T_R (" << c.stepsPerFrame
            << " steps per frame)";
    }
    c.timeStepCriterion = why.str();

}

//- demDict: neighbour skin, decomposition, filling, settling, start-up, statistics rate
void readRun(const Dictionary& dem, const Material& material, DemControls& c)
{
    // a skin beyond a few grains only lengthens the neighbour lists (10 d43: every grain of
    // the tutorial's depth a neighbour of every other)
    c.neighbourSkin = dem.requireRange("neighbourSkin",
        dem.lookupOrDefault<double>("neighbourSkin", "m", 0.25*material.psd.d43()), 0,
        10*material.psd.d43(), false, "m");
    c.decomposition = dem.lookupChoiceOrDefault("decomposition", {"auto", "slabs"}, "auto");
    // random sequential addition jams near 0.38
    c.fillFraction = dem.requireRange("fillFraction",
        dem.lookupOrDefault<double>("fillFraction", 0.3), 0.01, 0.35);
    c.settleTime = dem.requireRange("settleTime",
        dem.lookupOrDefault<double>("settleTime", "s", 0.15), 0, longestTime, false, "s");
    c.startVelocity = dem.requireRange("startVelocity",
        dem.lookupOrDefault<double>("startVelocity", "m/s", 1.0), 0, 1e3, true, "m/s");
    // above frameRate it is one sample a frame
    const double statsRate = dem.requireRange("statsRate",
        dem.lookupOrDefault<double>("statsRate", "Hz", 1800.0), 0, 1e6, false, "Hz");
    c.framesPerStatsSample = std::max(1L, std::lround(c.frameRate/statsRate));

}

//- demDict steadyState { }: the criterion of Arran et al. and its checks against the run
void readSteadyState(const Dictionary& dem, DemControls& c)
{
    const double framePeriod = 1.0/c.frameRate;
    const Dictionary s = dem.subOrEmptyDict("steadyState");
    c.steady.interval = s.requireRange("interval",
        s.lookupOrDefault<double>("interval", "s", 0.25), 0, longestTime, false, "s");
    // relative changes: 100 = 10,000 % (1 already passes any flow that does not reverse)
    c.steady.tolerance = s.requireRange("tolerance", s.lookupOrDefault<double>("tolerance", 0.05),
                                        0, 100);
    c.steady.stdTolerance = s.requireRange("stdTolerance",
        s.lookupOrDefault<double>("stdTolerance", 0.05), 0, 100);
    c.steady.heightTolerance = s.requireRange("heightTolerance",
        s.lookupOrDefault<double>("heightTolerance", 0.1), 0, 100);
    c.steady.trendTolerance = s.requireRange("trendTolerance",
        s.lookupOrDefault<double>("trendTolerance", 0.05), 0, 100);
    c.steady.intervals = static_cast<int>(s.requireRange("intervals",
        s.lookupOrDefault<int>("intervals", 3), 2, 1000, true));
    c.steady.stoppedVelocity = s.requireRange("stoppedVelocity",
        s.lookupOrDefault<double>("stoppedVelocity", "m/s", 0.01), 0, 1e3, false, "m/s");
    c.steady.earliestTime = s.requireRange("earliestTime",
        s.lookupOrDefault<double>("earliestTime", "s", 0.0), 0, longestTime, true, "s");
    if (c.steady.earliestTime >= c.endTime)
    {
        std::ostringstream msg;
        msg << "'earliestTime' " << c.steady.earliestTime << " s is not before endTime "
            << c.endTime << " s of system/controlDict: the flow could never be steady";
        throw s.error(msg.str(), "earliestTime");
    }
    const double statsPeriod = c.framesPerStatsSample*framePeriod;
    if (c.steady.interval < 4*statsPeriod)
    {
        throw s.error("'interval' holds fewer than 4 statistics samples", "interval");
    }
}

} // namespace


DemControls DemControls::fromDicts
(
    const Dictionary& control, const Dictionary& dem, const Material& material
)
{
    DemControls c;
    readControl(control, c);
    readTimeStep(dem, material, c);
    readRun(dem, material, c);
    readSteadyState(dem, c);
    return c;
}

} // namespace gf
