/*---------------------------------------------------------------------------*\
Description
    The measured flow that drives the erosion laws: time t, depth-averaged
    velocity v_f(t), thickness h(t), dv_f/dt, and the observed erosion depth
    (initial bed level - substrate top), read from trackBoundary's zones.dat
    (columns time, flowVelocity, flowThickness, erosionDepth, hasFlow; header
    `# initialBedLevel X [m]`). Frames without flow have v_f = h = 0.

    dv_f/dt: central differences of v_f after a centred moving average over
    `smoothingTime` (0: none); one-sided at the ends.

Usage
    gf::FlowSeries s = gf::FlowSeries::fromZones(gf::DatTable::read(path), 0.05);
    gf::FlowSeries t; t.time = ...; t.velocity = ...; t.thickness = ...; t.differentiate(0);
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/ErosionLaw.hpp"
#include "caseTree/DatWriter.hpp"

#include <vector>

namespace gf
{

struct FlowSeries
{
    std::vector<double> time;            //!< [s], increasing
    std::vector<double> velocity;        //!< v_f [m/s]
    std::vector<double> thickness;       //!< h [m]
    std::vector<double> acceleration;    //!< dv_f/dt [m/s^2] (differentiate())
    std::vector<double> observedErosion; //!< [m], may be empty for synthetic drives
    double initialBedLevel = 0.0;        //!< [m]

    std::size_t size() const { return time.size(); }
    FlowState state(std::size_t i) const { return {velocity[i], acceleration[i], thickness[i]}; }
    double maxObservedErosion() const;

    //- Fill `acceleration`; throws when times do not increase or lengths differ
    void differentiate(double smoothingTime);

    static FlowSeries fromZones(const DatTable& zones, double smoothingTime);
};

} // namespace gf
