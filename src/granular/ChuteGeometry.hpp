/*---------------------------------------------------------------------------*\
Description
    gf::ChuteGeometry: the chute of constant/chuteProperties: slope, the
    periodic length, the width between the side walls, the depth of flowing
    material, and the fixed rough substrate (one layer of frozen grains drawn
    from its own size distribution). Coordinates: x downslope, y cross-slope
    (walls at y = 0 and y = width), z base-normal, z = 0 the chute floor.

    Property           | Description                                    | Required | Default | Units
    slope              | chute inclination, in (0, 60) deg              | yes      |         | angle
    size               | small or paper: which sub-dictionary of sizes  | no       | small   |
    sizes/<size>/length | periodic length in x                          | yes      |         | length
    sizes/<size>/width | distance between the side walls                | yes      |         | length
    sizes/<size>/depth | depth of flowing material at packingFraction   | yes      |         | length
    packingFraction    | solid fraction used to turn depth into a mass  | no       | 0.58    |
    periodic           | periodic in x (only yes is implemented)        | no       | yes     |
    substrate/type     | fixed (frozen rough base)                      | yes      |         |
    substrate/psd      | base size distribution                         | yes      |         |

Usage
    gf::ChuteGeometry chute = gf::ChuteGeometry::fromDict(chuteDict, flowD43);
    std::string text = chute.dictionaryText(baseTop, flowD43, flowD32, density);
\*---------------------------------------------------------------------------*/
#pragma once

#include "granular/ParticleSizeDistribution.hpp"

#include <string>
#include <vector>

namespace gf
{

class Dictionary;

class ChuteGeometry
{
public:
    //- `dict` gets setD43(flowD43) so [d43] lengths resolve
    static ChuteGeometry fromDict(Dictionary& dict, double flowD43, double maxFlowDiameter);

    //- What every substrate reads alike from constant/chuteProperties (setD43(flowD43)
    //  applied): slope in (0, 60) deg, the size chosen and its width (at least two of the
    //  largest flow grains), packingFraction, periodic (default and required `periodic`:
    //  `whyNotPeriodic` is the error otherwise), substrate/type and substrate/psd (the base
    //  grains). Fills those members of `g`; returns the size's sub-dictionary.
    static const Dictionary& readShared(Dictionary& dict, ChuteGeometry& g, double flowD43,
                                        double maxFlowDiameter, bool periodic,
                                        const std::string& whyNotPeriodic);
    //- Throws naming `key` of `d` when that length is below two of the largest flow grains
    static void atLeastTwoGrains(const Dictionary& d, const std::string& key,
                                 double maxFlowDiameter);

    //- The keywords of constant/chuteProperties for the fixed base (psd not looked into)
    static std::vector<std::string> keywords();

    //- The `sizes` sub-dictionary chosen by `size` (small | paper, default small);
    //  `size` is set to the name chosen. Throws naming the missing sub-dictionary.
    static const Dictionary& sizeDict(const Dictionary& dict, std::string& size);

    //- Refuse a domain that would hold more than maxGrains grains of size d43 at
    //  packingFraction (a size meant in [d43] given in [m], say, or 1e9 [d43]): the error
    //  names the entry `key` of `sizes`, the estimate and the limit
    static void checkGrainCount(const Dictionary& sizes, const std::string& key, double volume,
                                double packingFraction, double d43);
    static constexpr double maxGrains = 1e9;

    //- dem/chuteGeometry (the interface read by the renderer and profiles)
    std::string dictionaryText
    (
        double baseTop, double flowD43, double flowD32, double density
    ) const;

    double slope = 0.0;            //!< rad
    std::string size = "small";
    double length = 0.0;
    double width = 0.0;
    double depth = 0.0;
    double packingFraction = 0.58;
    bool periodic = true;
    std::string substrateType = "fixed";
    ParticleSizeDistribution basePsd = ParticleSizeDistribution::paperBaseSand();
};

} // namespace gf
