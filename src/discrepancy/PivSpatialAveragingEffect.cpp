/*---------------------------------------------------------------------------*\
Description
    gf::PivSpatialAveragingEffect (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/PivSpatialAveragingEffect.hpp"

namespace gf
{

PivSpatialAveragingEffect::PivSpatialAveragingEffect()
{
    name_ = "pivSpatialAveraging";
    description_ = "share of T hidden by PIV spatial averaging";
    minimumSize_ = 0.0;
    maximumSize_ = 0.8;
    probeStep_ = 0.05;
    separationHint_ = "it depends on the PIV window size: rerun pivFoam with other"
                      " windowSizes, or compare DEM-truth T with PIV T of the same flow";
}


std::string PivSpatialAveragingEffect::key(const std::string& modelKind) const
{
    if (modelKind == "muIChuteFoam") return "constant/muIProperties/pivTemperatureLoss";
    // a DEM chain model measured by DEM truth (cases/hiddenEffect/model, source dem):
    // its Allrun reports (1 - s) T
    if (modelKind == "demChuteFoam") return "constant/measurementProperties/pivTemperatureLoss";
    return "";
}


std::string PivSpatialAveragingEffect::changesAlone(const std::string& modelKind) const
{
    return expressibleBy(modelKind) ? "temperature" : "";   // a measurement of T
}

} // namespace gf
