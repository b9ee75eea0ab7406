/*---------------------------------------------------------------------------*\
Description
    gf::CohesionEffect: effect 'cohesion' of the findMissingEffect catalogue.
    Cohesion through a surface energy [J/m^2] (DMT/JKR contacts).
    demChuteFoam: granularProperties cohesion/surfaceEnergy (the cohesion
    sub-dictionary must select a model); not expressible by muIChuteFoam.
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class CohesionEffect : public Effect
{
public:
    CohesionEffect();
    std::string key(const std::string& modelKind) const override;
};

} // namespace gf
