/*---------------------------------------------------------------------------*\
Description
    Running weighted mean and variance of one quantity (West 1979), mergeable
    (Chan et al. 1979), so that per-frame statistics can be pooled over any
    window afterwards and give exactly the pooled result:

        mean     = sum(w x) / sum(w)
        variance = sum(w (x - mean)^2) / sum(w)        (population form)

    This is the inner sum of the paper's eq 1 and eq 2 with w = particle
    volume V (sum over all observations of the bin, so sum(w) is "sum V N"),
    and of eqs 3-4 with w = 1. With no weight the mean and variance are NaN,
    never zero.

Usage
    gf::WeightedMoments m;
    m.add(vx, volume);
    m.merge(otherFrame);
    double T = m.variance();
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>

namespace gf
{

class WeightedMoments
{
public:
    //- Ignores non-positive or non-finite weights and non-finite values
    void add(double value, double weight = 1.0);
    void merge(const WeightedMoments& other);

    std::size_t count() const { return count_; }
    double weight() const { return weight_; }
    double mean() const;
    double variance() const;
    //- sum of w (x - mean)^2
    double sumSquaredDeviations() const { return m2_; }

private:
    std::size_t count_ = 0;
    double weight_ = 0.0;
    double mean_ = 0.0;
    double m2_ = 0.0;
};

} // namespace gf
