/*---------------------------------------------------------------------------*\
Description
    gf::RestitutionEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/RestitutionEffect.hpp"

namespace gf
{

RestitutionEffect::RestitutionEffect()
{
    name_ = "restitution";
    description_ = "change of the coefficient of restitution e";
    minimumSize_ = -0.6;   // e down to 0 from the default 0.6
    maximumSize_ = 0.35;
    probeStep_ = -0.05;
    separationHint_ = "it does not depend on the PIV window size (PIV averaging does):"
                      " vary windowSizes in system/pivDict";
}


std::string RestitutionEffect::key(const std::string& modelKind) const
{
    if (modelKind == "muIChuteFoam") return "constant/muIProperties/restitution";
    if (modelKind == "demChuteFoam") return "constant/granularProperties/restitution";
    return "";
}


std::string RestitutionEffect::changesAlone(const std::string& modelKind) const
{
    // T = k_T (γ̇ d)²/(1 - e²): the continuum model's flow does not feel e; the DEM's does
    return modelKind == "muIChuteFoam" ? "temperature" : "";
}

} // namespace gf
