#include "dem/FlowStatistics.hpp"

#include <cmath>

namespace gf
{

namespace
{
constexpr double pi = 3.14159265358979323846;
}

FlowStatistics::FlowStatistics(double baseTop, double density)
:
    baseTop_(baseTop), density_(density)
{}

double FlowStatistics::flowHeight(const ParticleArrays& a, double baseTop)
{
    double vol = 0, volZ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        if (a.type[i] != 1)
        {
            continue;
        }
        const double r = a.radius[i];
        const double w = r*r*r;
        vol += w;
        volZ += w*(a.x[3*i + 2] - baseTop);
    }
    return vol > 0 ? 2.0*volZ/vol : 0.0;
}

void FlowStatistics::addSample(const ParticleArrays& a)
{
    double n = 0, sv = 0, svv = 0, energy = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        if (a.type[i] != 1)
        {
            continue;
        }
        const double vx = a.v[3*i], vy = a.v[3*i + 1], vz = a.v[3*i + 2];
        const double r = a.radius[i];
        const double m = density_*4.0/3.0*pi*r*r*r;
        n += 1;
        sv += vx;
        svv += vx*vx;
        energy += 0.5*m*(vx*vx + vy*vy + vz*vz);
    }
    if (n == 0)
    {
        return;
    }
    const double mean = sv/n;
    sumVelocity_ += mean;
    sumVariance_ += std::max(0.0, svv/n - mean*mean);
    sumHeight_ += flowHeight(a, baseTop_);
    sumEnergy_ += energy;
    ++samples_;
}

FlowInterval FlowStatistics::finish(double endTime)
{
    FlowInterval f;
    f.endTime = endTime;
    if (samples_ > 0)
    {
        f.meanVelocity = sumVelocity_/samples_;
        f.velocityStd = std::sqrt(sumVariance_/samples_);
        f.flowHeight = sumHeight_/samples_;
        f.kineticEnergy = sumEnergy_/samples_;
    }
    samples_ = 0;
    sumVelocity_ = sumVariance_ = sumHeight_ = sumEnergy_ = 0;
    return f;
}

} // namespace gf
