/*---------------------------------------------------------------------------*\
Description
    gf::RollingResistanceEffect: effect 'rollingResistance' of the findMissingEffect catalogue.
    Rolling resistance of angular grains (the paper's §2.3: its spheres
    flowed faster than the sand, so a rolling friction was added). Size μ_r,
    dimensionless. muIChuteFoam: rollingResistance (friction-law shift plus
    looser packing); demChuteFoam: granularProperties rollingFriction.
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class RollingResistanceEffect : public Effect
{
public:
    RollingResistanceEffect();
    std::string key(const std::string& modelKind) const override;
};

} // namespace gf
