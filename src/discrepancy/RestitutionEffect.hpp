/*---------------------------------------------------------------------------*\
Description
    gf::RestitutionEffect: effect 'restitution' of the findMissingEffect catalogue.
    A change of the normal coefficient of restitution e (two-sided).
    muIChuteFoam: restitution, through T = k_T (γ̇ d)²/(1 - e²), which makes
    it a pure T scale there, indistinguishable from pivSpatialAveraging
    (naming reports the pair as ambiguous); demChuteFoam: restitution.
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class RestitutionEffect : public Effect
{
public:
    RestitutionEffect();
    std::string key(const std::string& modelKind) const override;
    std::string changesAlone(const std::string& modelKind) const override;
};

} // namespace gf
