/*---------------------------------------------------------------------------*\
Description
    gf::DilatancyEffect: effect 'dilatancy' of the findMissingEffect catalogue.
    A change of the dilatancy law's slope a in φ = φ_max − a I (two-sided).
    muIChuteFoam: dilatancy. In a uniform chute flow I is the same at every
    depth, so a larger a loosens the packing uniformly, as rolling resistance
    does (dφ = −μ_r): in a slow flow the two look alike, and only a second
    slope (another I) tells them apart. demChuteFoam: not expressible (the
    packing is the grains').
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class DilatancyEffect : public Effect
{
public:
    DilatancyEffect();
    std::string key(const std::string& modelKind) const override;
};

} // namespace gf
