/*---------------------------------------------------------------------------*\
Description
    The zones of one velocity profile (paper §2.5, Fig 3), as found by
    gf::ZoneClassifier. From the flume base up:

        true substrate   linear fit from the base
        buffer zone      exponential rise (absent when the profile does not rise
                         exponentially: hasBuffer false, bufferTop = substrateTop)
        flow zone        holds the velocity maximum
        gaseous zone     above the flow, velocity decreasing: excluded

    A zone top is the midpoint between the last point of the zone and the
    first point of the zone above (the departure happened in between). Heights
    in metres from the flume base, velocities in the profile's units.
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/ProfileFits.hpp"

#include <limits>

namespace gf
{

struct ZoneProfile
{
    static constexpr double none = std::numeric_limits<double>::quiet_NaN();

    bool hasFlow = false;        //!< false: the whole profile is one linear substrate
    bool hasBuffer = false;
    double substrateTop = none;
    double bufferTop = none;
    double flowTop = none;
    double maxVelocityHeight = none;
    double maxVelocity = none;
    //- Mean velocity of the points between substrateTop and flowTop (v_f)
    double flowVelocity = none;
    double bufferRSquared = none;

    LineFit substrateFit;
    ExponentialFit bufferFit;

    double flowThickness() const { return hasFlow ? flowTop - substrateTop : 0.0; }
};

} // namespace gf
