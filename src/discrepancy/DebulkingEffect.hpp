/*---------------------------------------------------------------------------*\
Description
    gf::DebulkingEffect: effect 'debulking' of the findMissingEffect catalogue.
    The debulking (deposition) term of the erodible-bed laws (the paper's
    §4.4). Belongs to bulkingModels, which is not a chute-profile model:
    not expressible by muIChuteFoam or demChuteFoam.
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class DebulkingEffect : public Effect
{
public:
    DebulkingEffect();
    std::string key(const std::string& modelKind) const override;
};

} // namespace gf
