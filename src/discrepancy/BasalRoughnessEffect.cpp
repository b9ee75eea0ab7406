/*---------------------------------------------------------------------------*\
Description
    gf::BasalRoughnessEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/BasalRoughnessEffect.hpp"

namespace gf
{

BasalRoughnessEffect::BasalRoughnessEffect()
{
    name_ = "basalRoughness";
    description_ = "roughness of the fixed base (base grain size, d43)";
    units_ = "d43";
    minimumSize_ = -0.5;
    maximumSize_ = 1.0;
    probeStep_ = 0.1;
    separationHint_ = "it acts at the base (slip velocity, basal shear rate):"
                      " compare the lowest bins";
}


std::string BasalRoughnessEffect::key(const std::string&) const
{
    return "";
}

} // namespace gf
