#include "profiles/WeightedMoments.hpp"

#include <cmath>
#include <limits>

namespace gf
{

void WeightedMoments::add(double value, double weight)
{
    if (!(weight > 0.0) || !std::isfinite(weight) || !std::isfinite(value))
    {
        return;
    }
    const double total = weight_ + weight;
    const double delta = value - mean_;
    const double shift = delta*weight/total;
    mean_ += shift;
    m2_ += weight_*delta*shift;
    weight_ = total;
    ++count_;
}


void WeightedMoments::merge(const WeightedMoments& other)
{
    if (other.weight_ <= 0.0)
    {
        return;
    }
    if (weight_ <= 0.0)
    {
        *this = other;
        return;
    }
    const double total = weight_ + other.weight_;
    const double delta = other.mean_ - mean_;
    mean_ += delta*other.weight_/total;
    m2_ += other.m2_ + delta*delta*weight_*other.weight_/total;
    weight_ = total;
    count_ += other.count_;
}


double WeightedMoments::mean() const
{
    return weight_ > 0.0 ? mean_ : std::numeric_limits<double>::quiet_NaN();
}


double WeightedMoments::variance() const
{
    return weight_ > 0.0 ? m2_/weight_ : std::numeric_limits<double>::quiet_NaN();
}

} // namespace gf
