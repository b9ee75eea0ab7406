/*---------------------------------------------------------------------------*\
Description
    gf::SidewallFrictionEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/SidewallFrictionEffect.hpp"

namespace gf
{

SidewallFrictionEffect::SidewallFrictionEffect()
{
    name_ = "sidewallFriction";
    description_ = "Coulomb friction of the side walls (mu_w)";
    minimumSize_ = 0.0;
    maximumSize_ = 0.5;
    probeStep_ = 0.005;
    separationHint_ = "it grows with flow height over channel width: run a wider channel"
                      " or a deeper flow, or compare the side-wall view with the channel centre";
}


std::string SidewallFrictionEffect::key(const std::string& modelKind) const
{
    if (modelKind == "muIChuteFoam") return "constant/muIProperties/wallFriction";
    if (modelKind == "demChuteFoam") return "constant/granularProperties/wallFriction";
    return "";
}

} // namespace gf
