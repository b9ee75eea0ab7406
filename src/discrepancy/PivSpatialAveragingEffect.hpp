/*---------------------------------------------------------------------------*\
Description
    gf::PivSpatialAveragingEffect: effect 'pivSpatialAveraging' of the findMissingEffect catalogue.
    The share s of the granular temperature that PIV's spatial averaging
    hides (the paper's §3.2: T_DEM2D = 1.344 T_PIV, s = 0.256). A model that
    reports DEM truth lacks it when the data are PIV. muIChuteFoam:
    pivTemperatureLoss; the DEM chain expresses it by measuring the model
    with PIV instead of DEM truth (not a dictionary entry: not expressible).
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

namespace gf
{

class PivSpatialAveragingEffect : public Effect
{
public:
    PivSpatialAveragingEffect();
    std::string key(const std::string& modelKind) const override;
    std::string changesAlone(const std::string& modelKind) const override;
};

} // namespace gf
