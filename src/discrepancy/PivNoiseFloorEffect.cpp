/*---------------------------------------------------------------------------*\
Description
    gf::PivNoiseFloorEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/PivNoiseFloorEffect.hpp"

namespace gf
{

PivNoiseFloorEffect::PivNoiseFloorEffect()
{
    name_ = "pivNoiseFloor";
    description_ = "T added by PIV's random displacement error, in units of g d";
    minimumSize_ = 0.0;
    maximumSize_ = 0.1;   // sigma_v = 0.3 sqrt(g d): a PIV that bad measures nothing
    probeStep_ = 0.002;
    separationHint_ = "it does not depend on the flow: measure PIV's noise on a still bed"
                      " (or a rigidly moved image pair) with the same windows and frame interval";
}


std::string PivNoiseFloorEffect::key(const std::string& modelKind) const
{
    if (modelKind == "muIChuteFoam") return "constant/muIProperties/pivNoiseFloor";
    return "";
}

} // namespace gf
