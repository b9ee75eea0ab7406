/*---------------------------------------------------------------------------*\
Description
    gf::PivNoiseFloorEffect: effect 'pivNoiseFloor' of the findMissingEffect
    catalogue. PIV's random displacement error (the paper's §3.2: < 0.02 px
    per frame for PIVlab) adds its variance to the measured velocity
    fluctuations, so the reported granular temperature is T + f g d, the same
    in every bin (one-sided: a noise only adds). It raises T alone, as a
    higher restitution does, but uniformly where restitution scales T: near
    the free surface, where T is smallest, the two differ most. muIChuteFoam:
    pivNoiseFloor; the DEM chain: not expressible (its measured T is DEM
    truth or pivFoam's, whose noise is the measurement's own).
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class PivNoiseFloorEffect : public Effect
{
public:
    PivNoiseFloorEffect();
    std::string key(const std::string& modelKind) const override;
    std::string changesAlone(const std::string& modelKind) const override;
};

} // namespace gf
