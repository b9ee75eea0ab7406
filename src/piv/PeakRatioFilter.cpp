/*---------------------------------------------------------------------------*\
Description
    gf::PeakRatioFilter (see PeakRatioFilter.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PeakRatioFilter.hpp"

namespace gf
{

std::size_t PeakRatioFilter::apply(VectorField& f) const
{
    if (!(threshold_ > 1.0)) return 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        if (f.flag[k] == VectorFlag::valid && f.peakRatio[k] < threshold_)
        {
            f.flag[k] = VectorFlag::rejected;
            ++n;
        }
    }
    return n;
}

} // namespace gf
