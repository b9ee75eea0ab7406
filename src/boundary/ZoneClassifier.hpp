/*---------------------------------------------------------------------------*\
Description
    Divides a velocity profile into true substrate, buffer, flow and gaseous
    zones (paper §2.5 and Fig 3; DESIGN.md §5):

    1. maximum: the largest velocity of the 3-point running median of the
       profile (one spurious vector cannot move it);
    2. true substrate: a line fitted from the base upward, grown point by point
       until the next velocity leaves the line by more than `threshold`;
    3. buffer zone: from the last substrate point, an exponential rise
       u = c + A exp(k (z - z0)) grown the same way, never past the maximum.
       It is reported only when the grown zone is a rise the threshold can
       resolve: A > 0, at least `minBufferPoints` points above the substrate,
       the fit within threshold on its first points, and a curve that departs
       from its own chord by more than `threshold` (otherwise a line would do,
       and the profile is reported as having no buffer zone);
    4. flow zone: from the buffer top up to the last point before the
       velocity falls below (maximum - threshold): above it, the gaseous zone.

    Noise: a zone ends only when the departure persists for `persistence`
    consecutive points (default 2), each tested against the same fit. A single
    departing point inside a zone (a PIV outlier) is kept in the zone but left
    out of its fit. The end of the data counts as a confirmed departure.

    Property        | Description                                   | Default
    threshold       | departure that ends a zone (profile's units)  | required, > 0
    persistence     | consecutive departing points that end a zone  | 2
    minBufferPoints | points above the substrate a buffer needs     | 3

Usage
    gf::ZoneClassifier classify(0.025*pixelSize*frameRate);   // m/s
    gf::ZoneProfile zones = classify(profile);
    if (!zones.hasBuffer) ... "no buffer zone"
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/VelocityProfile.hpp"
#include "boundary/ZoneProfile.hpp"

namespace gf
{

//- The PIV error floor that separates moving from stationary grains:
//  PIVlab bias < 0.005 px + random error < 0.02 px (Thielicke & Stamhuis 2014),
//  adopted by the paper (§2.5) as the flow-substrate threshold.
constexpr double pivErrorFloor = 0.025;  // px/frame

class ZoneClassifier
{
public:
    explicit ZoneClassifier(double threshold, int persistence = 2, int minBufferPoints = 3);

    double threshold() const { return threshold_; }
    int persistence() const { return persistence_; }

    //- Throws gf::Error when the profile has fewer than 4 valid points or
    //  its arrays differ in length
    ZoneProfile operator()(const VelocityProfile& profile) const;

private:
    double threshold_;
    int persistence_;
    int minBufferPoints_;
};

} // namespace gf
