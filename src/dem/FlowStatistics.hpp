/*---------------------------------------------------------------------------*\
Description
    gf::FlowStatistics: per-interval flow measures of the flowing grains
    (type 1) from particle samples:
      mean velocity   mean downslope velocity vx of the grains, averaged over samples
      velocity std    standard deviation of vx over grains, rms over samples
      flow height     2 × volume-weighted mean height above baseTop (the height of a
                      uniform layer holding the same grains)
      kinetic energy  Σ ½ m |v|², averaged over samples

Usage
    gf::FlowStatistics stats(baseTop, density);
    stats.addSample(arrays);
    gf::FlowInterval f = stats.finish(t);   // averages and starts a new interval
\*---------------------------------------------------------------------------*/
#pragma once

#include "dem/LammpsSession.hpp"
#include "dem/SteadyStateDetector.hpp"

namespace gf
{

class FlowStatistics
{
public:
    FlowStatistics(double baseTop, double density);

    void addSample(const ParticleArrays& a);
    std::size_t samples() const { return samples_; }
    FlowInterval finish(double endTime);

    //- One sample's flow height [m]
    static double flowHeight(const ParticleArrays& a, double baseTop);

private:
    double baseTop_, density_;
    std::size_t samples_ = 0;
    double sumVelocity_ = 0, sumVariance_ = 0, sumHeight_ = 0, sumEnergy_ = 0;
};

} // namespace gf
