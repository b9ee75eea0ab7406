/*---------------------------------------------------------------------------*\
Description
    gf::MuIRheology (see the header).
\*---------------------------------------------------------------------------*/
#include "continuum/MuIRheology.hpp"

#include "caseDict/Error.hpp"

#include <sstream>

namespace gf
{

MuIRheology::MuIRheology(double muS, double mu2, double I0)
:
    muS_(muS), mu2_(mu2), I0_(I0)
{
    if (!(muS >= 0.0) || !(mu2 > muS) || !(I0 > 0.0))
    {
        std::ostringstream msg;
        msg << "mu(I) law needs 0 <= muS < mu2 and I0 > 0 (muS " << muS
            << ", mu2 " << mu2 << ", I0 " << I0 << ")";
        throw Error(msg.str());
    }
}


double MuIRheology::friction(double inertialNumber) const
{
    if (inertialNumber <= 0.0)
    {
        return muS_;
    }
    return muS_ + (mu2_ - muS_)/(I0_/inertialNumber + 1.0);
}


double MuIRheology::inertialNumber(double mu) const
{
    if (mu <= muS_)
    {
        return 0.0;
    }
    if (mu >= mu2_)
    {
        std::ostringstream msg;
        msg << "friction " << mu << " is at or above mu2 = " << mu2_
            << ": the mu(I) law has no steady flow there";
        throw Error(msg.str());
    }
    return I0_*(mu - muS_)/(mu2_ - mu);
}

} // namespace gf
