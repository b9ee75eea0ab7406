/*---------------------------------------------------------------------------*\
Description
    Frame-by-frame tracking of the flow-substrate boundary (paper §3.3.2,
    Fig 9): the zones of each frame's profile, the erosion depth relative to
    the initial bed level (initialBedLevel - substrateTop: positive when the
    bed is eroded, negative when it has grown by deposition) and the flow
    thickness (flowTop - substrateTop: everything moving above the true
    substrate, buffer included). The table is postProcessing/trackBoundary/
    zones.dat (docs/trackBoundary.md).

Usage
    gf::BoundaryTracker tracker(initialBedLevel);
    for (...) tracker.add(time, classify(profile));
    gf::DatTable zones = tracker.table();
    double deepest = tracker.maxErosionDepth();
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/ZoneProfile.hpp"
#include "caseTree/DatWriter.hpp"

#include <vector>

namespace gf
{

class BoundaryTracker
{
public:
    explicit BoundaryTracker(double initialBedLevel);

    //- Frames must come in increasing time
    void add(double time, const ZoneProfile& zones);

    double initialBedLevel() const { return initialBedLevel_; }
    std::size_t frames() const { return times_.size(); }
    const std::vector<double>& times() const { return times_; }
    const std::vector<ZoneProfile>& zones() const { return zones_; }
    double erosionDepth(std::size_t frame) const;
    //- Largest erosion depth over the frames (0 when the bed never went down)
    double maxErosionDepth() const;
    //- Fraction of the frames with flow whose buffer zone exists with R^2 >= r2
    double bufferFraction(double r2) const;

    //- Columns: time substrateTop bufferTop flowTop maxVelocityHeight
    //  erosionDepth flowThickness flowVelocity maxVelocity bufferR2 hasBuffer hasFlow
    DatTable table() const;

private:
    double initialBedLevel_;
    std::vector<double> times_;
    std::vector<ZoneProfile> zones_;
};

} // namespace gf
