/*---------------------------------------------------------------------------*\
Description
    gf::RollingResistanceEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/RollingResistanceEffect.hpp"

namespace gf
{

RollingResistanceEffect::RollingResistanceEffect()
{
    name_ = "rollingResistance";
    description_ = "rolling resistance of angular grains (mu_r)";
    minimumSize_ = 0.0;
    maximumSize_ = 0.2;
    probeStep_ = 0.01;
    separationHint_ = "it makes the flow taller at the same holdup (looser packing):"
                      " measure the solid fraction or the flow height";
}


std::string RollingResistanceEffect::key(const std::string& modelKind) const
{
    if (modelKind == "muIChuteFoam") return "constant/muIProperties/rollingResistance";
    if (modelKind == "demChuteFoam") return "constant/granularProperties/rollingFriction";
    return "";
}

} // namespace gf
