/*---------------------------------------------------------------------------*\
Description
    DEM truth for one lateral slice of the chute (a near-wall slice seen by a
    side view, or the whole width): turns a gf::Frame into per-bin samples.

    - Velocity samples: flowing particles (type 1) whose centre y lies in
      [yMin, yMax], binned by centre height, weighted by volume pi d^3/6
      (eqs 1-2; equal density, so volume stands for mass).
    - Solid volume: every particle (flowing and frozen base) whose centre is
      in the slice, each sphere cut exactly at the bin edges; divided by
      xLength*(yMax - yMin)*binHeight per frame. For a near-wall slice the
      centre rule makes this an estimate (a sphere whose centre is inside the
      slice may stick out of it by up to d/2).

Usage
    gf::DemProfile sv1(bins, yLow, yLow + depthOfField, xLength);
    gf::ProfileAccumulator frameStats = sv1.accumulate(frame);
    gf::Profile p = pooled.profile(sv1.binVolume());
\*---------------------------------------------------------------------------*/
#pragma once

#include "frames/FrameFile.hpp"
#include "profiles/ProfileAccumulator.hpp"

#include <vector>

namespace gf
{

class DemProfile
{
public:
    static constexpr int flowingType = 1;   //!< dem/frames type of flowing particles

    DemProfile(const HeightBins& bins, double yMin, double yMax, double xLength);

    const HeightBins& bins() const { return bins_; }
    double yMin() const { return yMin_; }
    double yMax() const { return yMax_; }
    double binVolume() const { return xLength_*(yMax_ - yMin_)*bins_.binHeight(); }

    //- One frame's statistics (frames() == 1)
    ProfileAccumulator accumulate(const Frame& frame) const;

    //- Flowing particles of the slice as volume-weighted samples
    std::vector<VelocitySample> samples(const Frame& frame) const;

    //- Volume of a sphere (centre zc, radius r) between heights z0 < z1
    static double sphereSlabVolume(double zc, double radius, double z0, double z1);

private:
    bool inSlice(double y) const { return y >= yMin_ && y <= yMax_; }

    HeightBins bins_;
    double yMin_, yMax_, xLength_;
};

} // namespace gf
