/*---------------------------------------------------------------------------*\
Description
    gf::GlobalStdFilter (see GlobalStdFilter.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/GlobalStdFilter.hpp"

#include <cmath>

namespace gf
{

std::size_t GlobalStdFilter::apply(VectorField& f) const
{
    if (!(threshold_ > 0.0)) return 0;
    double su = 0, sv = 0, suu = 0, svv = 0;
    long n = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        if (f.flag[k] != VectorFlag::valid) continue;
        su += f.u[k]; sv += f.v[k];
        suu += f.u[k] * f.u[k]; svv += f.v[k] * f.v[k];
        ++n;
    }
    if (n < 2) return 0;
    const double mu = su / n, mv = sv / n;
    const double stdU = std::sqrt(std::max(0.0, suu / n - mu * mu));
    const double stdV = std::sqrt(std::max(0.0, svv / n - mv * mv));
    std::size_t rejected = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        if (f.flag[k] != VectorFlag::valid) continue;
        if
        (
            std::abs(f.u[k] - mu) > threshold_ * stdU
         || std::abs(f.v[k] - mv) > threshold_ * stdV
        )
        {
            f.flag[k] = VectorFlag::rejected;
            ++rejected;
        }
    }
    return rejected;
}

} // namespace gf
