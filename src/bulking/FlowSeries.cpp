/*---------------------------------------------------------------------------*\
Description
    Measured flow series for the erosion laws (FlowSeries.hpp).
\*---------------------------------------------------------------------------*/
#include "bulking/FlowSeries.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

double FlowSeries::maxObservedErosion() const
{
    double deepest = 0.0;
    for (double e : observedErosion) if (std::isfinite(e)) deepest = std::max(deepest, e);
    return deepest;
}


void FlowSeries::differentiate(double smoothingTime)
{
    const std::size_t n = time.size();
    if (velocity.size() != n || thickness.size() != n)
    {
        throw Error("bulking: flow series columns differ in length");
    }
    if (n < 2) throw Error("bulking: the flow series needs at least 2 times");
    for (std::size_t i = 1; i < n; ++i)
    {
        if (!(time[i] > time[i - 1]))
        {
            std::ostringstream msg;
            msg << "bulking: times do not increase at t = " << time[i] << " s";
            throw Error(msg.str());
        }
    }
    std::vector<double> smooth(velocity);
    if (smoothingTime > 0.0)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            double sum = 0.0;
            int count = 0;
            for (std::size_t j = 0; j < n; ++j)
            {
                if (std::abs(time[j] - time[i]) <= 0.5*smoothingTime) { sum += velocity[j]; ++count; }
            }
            smooth[i] = sum/count;
        }
    }
    acceleration.assign(n, 0.0);
    acceleration[0] = (smooth[1] - smooth[0])/(time[1] - time[0]);
    acceleration[n - 1] = (smooth[n - 1] - smooth[n - 2])/(time[n - 1] - time[n - 2]);
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
        acceleration[i] = (smooth[i + 1] - smooth[i - 1])/(time[i + 1] - time[i - 1]);
    }
}


FlowSeries FlowSeries::fromZones(const DatTable& zones, double smoothingTime)
{
    FlowSeries s;
    s.time = zones.column("time");
    s.velocity = zones.column("flowVelocity");
    s.thickness = zones.column("flowThickness");
    s.observedErosion = zones.column("erosionDepth");
    const std::vector<double> hasFlow = zones.hasColumn("hasFlow") ? zones.column("hasFlow")
                                                                   : std::vector<double>(s.size(), 1.0);
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (!(hasFlow[i] > 0.5) || !std::isfinite(s.velocity[i]) || !std::isfinite(s.thickness[i]))
        {
            s.velocity[i] = 0.0;
            s.thickness[i] = 0.0;
        }
    }
    const std::string bed = zones.commentValue("initialBedLevel");
    if (bed.empty()) throw Error("bulking: zones.dat has no '# initialBedLevel' line");
    std::istringstream in(bed);
    in >> s.initialBedLevel;
    if (!in) throw Error("bulking: cannot read the initial bed level '" + bed + "' of zones.dat");
    s.differentiate(smoothingTime);
    return s;
}

} // namespace gf
