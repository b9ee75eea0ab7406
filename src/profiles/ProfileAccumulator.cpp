#include "profiles/ProfileAccumulator.hpp"

#include "caseDict/Error.hpp"

#include <cmath>
#include <limits>

namespace gf
{

ProfileAccumulator::ProfileAccumulator(const HeightBins& bins)
:
    bins_(bins),
    moments_(bins.size()),
    solidVolume_(bins.size(), 0.0)
{}


bool ProfileAccumulator::add(const VelocitySample& sample)
{
    const int i = bins_.index(sample.z);
    if (i < 0)
    {
        return false;
    }
    moments_[i][0].add(sample.vx, sample.weight);
    moments_[i][1].add(sample.vy, sample.weight);
    moments_[i][2].add(sample.vz, sample.weight);
    return true;
}


void ProfileAccumulator::addSolidVolume(int bin, double volume)
{
    if (bin >= 0 && bin < bins_.size())
    {
        solidVolume_[bin] += volume;
    }
}


void ProfileAccumulator::merge(const ProfileAccumulator& other)
{
    if (other.bins_.size() != bins_.size() || !bins_.compatible(other.bins_, 1e-9))
    {
        throw Error("cannot pool profiles over different height bins");
    }
    for (int i = 0; i < bins_.size(); ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            moments_[i][c].merge(other.moments_[i][c]);
        }
        solidVolume_[i] += other.solidVolume_[i];
    }
    frames_ += other.frames_;
}


Profile ProfileAccumulator::profile(double binVolume) const
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::size_t n = bins_.size();
    Profile p;
    p.bins = bins_;
    p.frames = frames_;
    for (auto* column :
        {&p.samples, &p.weight, &p.meanX, &p.meanY, &p.meanZ, &p.varX, &p.varY, &p.varZ,
         &p.T2D, &p.T3D, &p.solidFraction})
    {
        column->assign(n, nan);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto& m = moments_[i];
        p.samples[i] = static_cast<double>(m[0].count());
        p.weight[i] = m[0].weight();
        p.meanX[i] = m[0].mean();
        p.meanY[i] = m[1].mean();
        p.meanZ[i] = m[2].mean();
        p.varX[i] = m[0].variance();
        p.varY[i] = m[1].variance();
        p.varZ[i] = m[2].variance();
        p.T2D[i] = 0.5*(p.varX[i] + p.varZ[i]);
        p.T3D[i] = (p.varX[i] + p.varY[i] + p.varZ[i])/3.0;
        if (binVolume > 0.0 && frames_ > 0)
        {
            p.solidFraction[i] = solidVolume_[i]/(binVolume*frames_);
        }
    }
    return p;
}

} // namespace gf
