/*---------------------------------------------------------------------------*\
Description
    gf::DilatancyEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/DilatancyEffect.hpp"

namespace gf
{

DilatancyEffect::DilatancyEffect()
{
    name_ = "dilatancy";
    description_ = "change of the dilatancy slope a in phi = phi_max - a I";
    minimumSize_ = -0.2;   // a down to 0 from the default 0.2
    maximumSize_ = 0.6;
    probeStep_ = 0.05;
    separationHint_ = "its loosening grows with the inertial number I (rolling resistance's"
                      " does not): measure the same chute at a second slope (experiments)";
}


std::string DilatancyEffect::key(const std::string& modelKind) const
{
    if (modelKind == "muIChuteFoam") return "constant/muIProperties/dilatancy";
    return "";
}

} // namespace gf
