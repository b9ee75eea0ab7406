/*---------------------------------------------------------------------------*\
Description
    Per-height-bin statistics of velocity samples, pooled over all the frames
    of a window, and the granular temperatures of the paper:

        T_3D = 1/3 sum_i sum V (u_i - <u_i>)^2 / sum V N      eq 1 (i = x, y, z)
        T_2D = 1/2 sum_i sum V (u_i - <u_i>)^2 / sum V N      eq 2 (i = x, z)
        T_PIV = 1/2 <v_x'^2 + v_z'^2>                          eqs 3-4

    <u_i> is the (volume-weighted) mean of the bin over every observation in
    the window (the ensemble mean of eq 1, the time mean of eq 4), and each
    sum runs over every observation of the bin in the window. DEM samples are
    weighted by particle volume V; PIV vectors have weight 1, for which eq 2
    and eq 3 coincide. A bin without samples has NaN statistics.

    A sample belongs to the bin of its z (HeightBins: closed below, open above).
    Solid volume is accumulated separately (DemProfile cuts each sphere at the
    bin edges), divided by bin volume times frames for the solid fraction.

Usage
    gf::ProfileAccumulator acc(bins);
    acc.add({x, y, z, vx, vy, vz, volume});
    acc.addFrame();                              // counts frames (solid fraction)
    acc.merge(otherAccumulator);
    gf::Profile p = acc.profile(binVolume);
    p.T2D[i], p.T3D[i], p.meanX[i], p.varZ[i], p.solidFraction[i]
\*---------------------------------------------------------------------------*/
#pragma once

#include "profiles/HeightBins.hpp"
#include "profiles/WeightedMoments.hpp"

#include <array>
#include <vector>

namespace gf
{

//- One velocity observation: a particle of one frame, or one PIV vector
struct VelocitySample
{
    double x = 0, y = 0, z = 0;
    double vx = 0, vy = 0, vz = 0;
    double weight = 1;
};

//- Statistics per bin; NaN where a bin has no samples
struct Profile
{
    HeightBins bins;
    int frames = 0;
    std::vector<double> samples;          //!< observations in the bin (all frames)
    std::vector<double> weight;           //!< sum of weights (sum V N for DEM)
    std::vector<double> meanX, meanY, meanZ;
    std::vector<double> varX, varY, varZ;
    std::vector<double> T2D, T3D;         //!< eq 2 (= eq 3 for unit weights), eq 1
    std::vector<double> solidFraction;    //!< NaN when no volume was accumulated

    std::size_t size() const { return samples.size(); }
};

class ProfileAccumulator
{
public:
    explicit ProfileAccumulator(const HeightBins& bins);

    //- False (and ignored) when z is outside the bins
    bool add(const VelocitySample& sample);
    void addSolidVolume(int bin, double volume);
    void addFrame(int n = 1) { frames_ += n; }
    //- Pool another accumulator over the same bins (throws gf::Error otherwise)
    void merge(const ProfileAccumulator& other);

    const HeightBins& bins() const { return bins_; }
    int frames() const { return frames_; }
    const WeightedMoments& moments(int bin, int component) const
    {
        return moments_[bin][component];
    }

    //- Statistics; solid fraction = solid volume / (binVolume * frames) when binVolume > 0
    Profile profile(double binVolume = 0.0) const;

private:
    HeightBins bins_;
    std::vector<std::array<WeightedMoments, 3>> moments_;
    std::vector<double> solidVolume_;
    int frames_ = 0;
};

} // namespace gf
