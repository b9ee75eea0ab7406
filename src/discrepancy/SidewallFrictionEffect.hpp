/*---------------------------------------------------------------------------*\
Description
    gf::SidewallFrictionEffect: effect 'sidewallFriction' of the findMissingEffect catalogue.
    Coulomb friction of the side walls (Jop, Forterre & Pouliquen 2005).
    Size μ_w, dimensionless. muIChuteFoam: wallFriction; demChuteFoam:
    granularProperties wallFriction.
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class SidewallFrictionEffect : public Effect
{
public:
    SidewallFrictionEffect();
    std::string key(const std::string& modelKind) const override;
};

} // namespace gf
