/*---------------------------------------------------------------------------*\
Description
    gf::DebulkingEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/DebulkingEffect.hpp"

namespace gf
{

DebulkingEffect::DebulkingEffect()
{
    name_ = "debulking";
    description_ = "deposition (debulking) term of the erosion laws";
    minimumSize_ = 0.0;
    maximumSize_ = 1.0;
    probeStep_ = 0.05;
    separationHint_ = "it shows in the bed-level trace of an erodible bed (trackBoundary),"
                      " not in fixed-bed profiles";
}


std::string DebulkingEffect::key(const std::string&) const
{
    return "";
}

} // namespace gf
