/*---------------------------------------------------------------------------*\
Description
    Bernard et al. 2014 erosion law (Bernard2014.hpp).
\*---------------------------------------------------------------------------*/
#include "bulking/Bernard2014.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

Bernard2014::Bernard2014(const Dictionary& coeffs, double d43)
:
    d43_(d43),
    entrainmentDistance_(coeffs.lookupOrDefault<double>("entrainmentDistance", "m", 0.0))
{
    if (!(d43 > 0.0))
    {
        throw Error("bulking: bernard2014 needs the flow d43 (dem/chuteGeometry flowD43 or bulking/d43)");
    }
    // the documented range, at its line: a grain travels less than its own size (eq 8)
    coeffs.requireRange("entrainmentDistance", entrainmentDistance_, 0, d43, true, "m", true);
    setParameter("entrainmentDistance", entrainmentDistance_);
}


double Bernard2014::erosionRate(const FlowState& flow) const
{
    const double v = flow.velocity, a = flow.acceleration;
    if (!(v > 0.0) || !(flow.thickness > 0.0) || a == 0.0 || !std::isfinite(a)) return 0.0;
    double erosionTime = v/a + (d43_ - entrainmentDistance_)/v;          // eqs 8-9
    const double shortest = d43_/v;
    if (std::abs(erosionTime) < shortest) erosionTime = std::copysign(shortest, erosionTime);
    return d43_/erosionTime;                                              // eq 7
}


double Bernard2014::parameter(const std::string& name) const
{
    if (name != "entrainmentDistance") throw unknownParameter(name);
    return entrainmentDistance_;
}


void Bernard2014::setParameter(const std::string& name, double value)
{
    if (name != "entrainmentDistance") throw unknownParameter(name);
    if (!(value >= 0.0 && value < d43_))
    {
        std::ostringstream msg;
        msg << "bulking: bernard2014 entrainmentDistance " << value << " m must be in [0, d43 = "
            << d43_ << " m)";
        throw Error(msg.str()).forKeyword("entrainmentDistance");
    }
    entrainmentDistance_ = value;
}


std::pair<double, double> Bernard2014::parameterRange(const std::string& name) const
{
    if (name != "entrainmentDistance") throw unknownParameter(name);
    return {0.0, 0.999*d43_};
}

} // namespace gf
