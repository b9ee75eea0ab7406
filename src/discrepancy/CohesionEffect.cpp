/*---------------------------------------------------------------------------*\
Description
    gf::CohesionEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/CohesionEffect.hpp"

namespace gf
{

CohesionEffect::CohesionEffect()
{
    name_ = "cohesion";
    description_ = "cohesion through a surface energy";
    units_ = "J/m^2";
    minimumSize_ = 0.0;
    maximumSize_ = 0.1;
    probeStep_ = 0.005;
    separationHint_ = "it raises the yield stress most where the pressure is low:"
                      " compare thin and thick flows";
}


std::string CohesionEffect::key(const std::string& modelKind) const
{
    if (modelKind == "demChuteFoam") return "constant/granularProperties/cohesion/surfaceEnergy";
    return "";
}

} // namespace gf
