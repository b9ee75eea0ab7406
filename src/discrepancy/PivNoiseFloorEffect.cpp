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
    // a uniform offset of T is what a noise estimated from two views misjudges most: with
    // the floor a candidate, null studies named it in 1 of 60 per seed set (2 of 120, 6.7
    // times alpha/K = 0.01/4; docs/validation.md). A measured floor belongs in the model
    // case instead.
    lookAlikeOnlyReason_ = "a look-alike only (its null is not calibrated: with it a candidate,"
                           " null studies named it about 7 times as often as alpha/K allows); measure"
                           " PIV's noise floor on a still bed and give it in the model case"
                           " (constant/muIProperties/pivNoiseFloor)";
}


std::string PivNoiseFloorEffect::key(const std::string& modelKind) const
{
    if (modelKind == "muIChuteFoam") return "constant/muIProperties/pivNoiseFloor";
    return "";
}


std::string PivNoiseFloorEffect::changesAlone(const std::string& modelKind) const
{
    return expressibleBy(modelKind) ? "temperature" : "";   // a measurement of T
}

} // namespace gf
