/*---------------------------------------------------------------------------*\
Description
    gf::DebulkingEffect: effect 'debulking' of the findMissingEffect catalogue.
    The debulking (re-compaction) term of the erodible-bed laws (the paper's
    §4.4: the laws miss the bulking-debulking oscillation of the bed):
    gf::DebulkingTerm, size = debulkingRate k [1/s], range 0-50, probe 0.5.
    Key for kind bulkingModels: system/postProcessDict/bulking/debulkingRate;
    not expressible by muIChuteFoam or demChuteFoam (fixed beds). It shows
    in the observable boundaryTrace.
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
