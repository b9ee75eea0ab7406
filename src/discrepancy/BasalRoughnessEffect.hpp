/*---------------------------------------------------------------------------*\
Description
    gf::BasalRoughnessEffect: effect 'basalRoughness' of the findMissingEffect catalogue.
    A change of the roughness of the fixed base (base grain size relative to
    the flow's, in d43). No dictionary entry of the current models carries it
    as a scalar: registered so that naming lists and skips it.
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class BasalRoughnessEffect : public Effect
{
public:
    BasalRoughnessEffect();
    std::string key(const std::string& modelKind) const override;
};

} // namespace gf
