/*---------------------------------------------------------------------------*\
Description
    gf::CrossSlopeProfile: DEM truth of the free surface's downslope velocity
    across the chute, what a camera above the flow (top-view PIV) measures
    (issue 15, item 5: side-wall friction slows the grains near the walls
    more than those at the centre; rolling resistance slows all of them).

    Per frame, the flowing grains of the whole width (gf::DemProfile::samples:
    volume-weighted) whose centre lies within surfaceLayer below that frame's
    flow height (the 99 % weight height, SteadyWindowDetector::sampleOf) are
    binned by their centre y into round(width/binWidth) equal bins from yLow
    to yHigh.
    Frames are kept per frame (a few numbers each), so the steady window may
    be chosen after the last frame; pooled() sums those inside it.

    half() folds the profile onto one wall: the bins from that wall to the
    centre line (an odd central bin belongs to neither), ordered by their
    distance from the wall. The two halves of one run are replicates of one
    another, as the two side views are.

Usage
    gf::CrossSlopeProfile c(yLow, yHigh, 1*d43, 2*d43, baseTop);
    for (frame ...) c.addFrame(f.time, wholeWidth.samples(f), flowHeightAboveBase);
    gf::CrossSlopeProfile::Table all = c.pooled(t0, t1);
    gf::CrossSlopeProfile::Table sv1 = gf::CrossSlopeProfile::half(all, true);
\*---------------------------------------------------------------------------*/
#pragma once

#include "profiles/ProfileAccumulator.hpp"

#include <vector>

namespace gf
{

class CrossSlopeProfile
{
public:
    struct Table
    {
        std::vector<double> y;        //!< bin centre [m]: from yLow, or from the wall (half)
        std::vector<double> volume;   //!< grain volume per frame in the bin [m^3]
        std::vector<double> u;        //!< volume-weighted mean downslope velocity [m/s] (NaN: empty)
        int frames = 0;
    };

    //- Throws gf::Error unless yHigh > yLow, binWidth > 0 and surfaceLayer > 0
    CrossSlopeProfile(double yLow, double yHigh, double binWidth, double surfaceLayer, double baseTop);

    int bins() const { return bins_; }
    double binWidth() const { return (yHigh_ - yLow_)/bins_; }

    //- One frame's flowing grains (gf::DemProfile::samples of the whole width); flowHeight
    //  above baseTop [m] (a non-finite one skips the frame)
    void addFrame(double time, const std::vector<VelocitySample>& flowing, double flowHeight);

    //- The frames with t0 <= time <= t1, pooled
    Table pooled(double t0, double t1) const;

    //- The half of `full` next to the wall at yLow (lowWall) or yHigh
    static Table half(const Table& full, bool lowWall);

private:
    double yLow_, yHigh_, surfaceLayer_, baseTop_;
    int bins_;
    std::vector<double> times_;
    std::vector<std::vector<double>> volume_, momentum_;   //!< [frame][bin]
};

} // namespace gf
