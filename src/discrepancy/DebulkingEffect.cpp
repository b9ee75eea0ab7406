/*---------------------------------------------------------------------------*\
Description
    gf::DebulkingEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/DebulkingEffect.hpp"

#include "discrepancy/BulkingModel.hpp"

namespace gf
{

DebulkingEffect::DebulkingEffect()
{
    name_ = "debulking";
    description_ = "debulking (re-compaction) term of the erosion laws: bulked material"
                   " returns to the bed while the flow slows or stops";
    units_ = "1/s";
    minimumSize_ = 0.0;
    maximumSize_ = 50.0;
    probeStep_ = 0.5;
    separationHint_ = "it shows in the bed-level trace of an erodible bed (trackBoundary),"
                      " not in fixed-bed profiles";
}


std::string DebulkingEffect::key(const std::string& modelKind) const
{
    return modelKind == "bulkingModels" ? BulkingModel::debulkingKey() : "";
}

} // namespace gf
