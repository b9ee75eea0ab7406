#include "dem/DemControls.hpp"

#include "caseDict/Dictionary.hpp"
#include "granular/Material.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

double positive(const Dictionary& d, const std::string& key, double v, bool allowZero = false)
{
    if (!(allowZero ? v >= 0 : v > 0) || !std::isfinite(v))
    {
        throw d.error("'" + key + "' must be " + (allowZero ? ">= 0" : "> 0"), key);
    }
    return v;
}

} // namespace

std::vector<std::string> DemControls::controlKeywords()
{
    return {"application", "endTime", "sampleDuration", "frameRate", "restartInterval",
            "writeInterval", "randomSeed"};
}


std::vector<std::string> DemControls::demKeywords(bool erodible)
{
    std::vector<std::string> k{"rayleighFraction", "timeStep", "neighbourSkin", "fillFraction",
        "settleTime", "startVelocity", "statsRate"};
    if (erodible) k.push_back("relaxTime");
    for (const char* s : {"interval", "tolerance", "intervals", "stdTolerance", "heightTolerance",
                          "trendTolerance", "stoppedVelocity", "earliestTime"})
    {
        k.push_back(std::string("steadyState/") + s);
    }
    return k;
}


DemControls DemControls::fromDicts
(
    const Dictionary& control, const Dictionary& dem, const Material& material
)
{
    DemControls c;
    c.endTime = positive(control, "endTime", control.lookup<double>("endTime", "s"));
    c.sampleDuration = positive(control, "sampleDuration",
                                control.lookup<double>("sampleDuration", "s"));
    c.frameRate = positive(control, "frameRate",
                           control.lookupOrDefault<double>("frameRate", "Hz", 1800.0));
    c.writeInterval = positive(control, "writeInterval",
                               control.lookupOrDefault<double>("writeInterval", "s", 0.05), true);
    c.restartInterval = positive(control, "restartInterval",
                                 control.lookupOrDefault<double>("restartInterval", "s", 0.5), true);
    const long seed = control.lookupOrDefault<long>("randomSeed", 12345L);
    if (seed <= 0)
    {
        throw control.error("'randomSeed' must be a positive integer", "randomSeed");
    }
    c.randomSeed = static_cast<std::uint64_t>(seed);
    if (c.sampleDuration > c.endTime)
    {
        throw control.error("sampleDuration is longer than endTime", "sampleDuration");
    }

    const double framePeriod = 1.0/c.frameRate;
    std::ostringstream why;
    why.precision(6);
    if (dem.found("timeStep"))
    {
        c.timeStep = positive(dem, "timeStep", dem.lookup<double>("timeStep", "s"));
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
        const double fraction = dem.lookupOrDefault<double>("rayleighFraction", 0.2);
        if (!(fraction > 0) || !(fraction <= 1))
        {
            throw dem.error("'rayleighFraction' must lie in (0, 1]", "rayleighFraction");
        }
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

    c.neighbourSkin = positive(dem, "neighbourSkin",
        dem.lookupOrDefault<double>("neighbourSkin", "m", 0.25*material.psd.d43()));
    c.fillFraction = dem.lookupOrDefault<double>("fillFraction", 0.3);
    if (!(c.fillFraction > 0.01) || !(c.fillFraction <= 0.35))
    {
        throw dem.error("'fillFraction' must lie in (0.01, 0.35] (random sequential insertion)",
                        "fillFraction");
    }
    c.settleTime = positive(dem, "settleTime", dem.lookupOrDefault<double>("settleTime", "s", 0.15));
    c.startVelocity = positive(dem, "startVelocity",
                               dem.lookupOrDefault<double>("startVelocity", "m/s", 1.0), true);
    const double statsRate = positive(dem, "statsRate",
                                      dem.lookupOrDefault<double>("statsRate", "Hz", 1800.0));
    c.framesPerStatsSample = std::max(1L, std::lround(c.frameRate/statsRate));

    const Dictionary s = dem.subOrEmptyDict("steadyState");
    c.steady.interval = positive(s, "interval", s.lookupOrDefault<double>("interval", "s", 0.25));
    c.steady.tolerance = positive(s, "tolerance", s.lookupOrDefault<double>("tolerance", 0.05));
    c.steady.stdTolerance = positive(s, "stdTolerance",
                                     s.lookupOrDefault<double>("stdTolerance", 0.05));
    c.steady.heightTolerance = positive(s, "heightTolerance",
                                        s.lookupOrDefault<double>("heightTolerance", 0.1));
    c.steady.trendTolerance = positive(s, "trendTolerance",
                                       s.lookupOrDefault<double>("trendTolerance", 0.05));
    c.steady.intervals = s.lookupOrDefault<int>("intervals", 3);
    if (c.steady.intervals < 2)
    {
        throw s.error("'intervals' must be at least 2", "intervals");
    }
    c.steady.stoppedVelocity = positive(s, "stoppedVelocity",
                                        s.lookupOrDefault<double>("stoppedVelocity", "m/s", 0.01));
    c.steady.earliestTime = positive(s, "earliestTime",
                                     s.lookupOrDefault<double>("earliestTime", "s", 0.0), true);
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
    return c;
}

} // namespace gf
