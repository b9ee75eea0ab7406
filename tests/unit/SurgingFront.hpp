/*---------------------------------------------------------------------------*\
Description
    The synthetic drive of the erodible-bed discrepancy tests: a surging
    front, v_f = 0.6 m/s and h = 6 mm rising over 0.2 s and oscillating with a
    0.6 s period (v_f by 35 %, h by 25 %, a phase apart), 40 Hz over 3 s
    (121 frames). Shared by tests/unit/test_discrepancy_bulking.cpp and
    tests/validation/findMissingEffectBulking/makeBulkingCase.cpp.

Usage
    gf::FlowSeries s = gf::test::surgingFront(0.03, 0.0);   // initial bed level [m], smoothing [s]
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/FlowSeries.hpp"

#include <cmath>

namespace gf::test
{

inline FlowSeries surgingFront(double initialBedLevel, double smoothingTime)
{
    constexpr double pi = 3.14159265358979323846;
    FlowSeries s;
    for (int i = 0; i <= 120; ++i)
    {
        const double t = i/40.0;
        const double front = 1.0 - std::exp(-t/0.2);
        s.time.push_back(t);
        s.velocity.push_back(0.6*front*(1.0 + 0.35*std::sin(2*pi*t/0.6)));
        s.thickness.push_back(0.006*front*(1.0 + 0.25*std::sin(2*pi*t/0.6 - 0.5)));
    }
    s.initialBedLevel = initialBedLevel;
    s.differentiate(smoothingTime);
    return s;
}

} // namespace gf::test
