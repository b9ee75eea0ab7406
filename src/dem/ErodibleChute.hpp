/*---------------------------------------------------------------------------*\
Description
    gf::ErodibleChute: the finite chute of `substrate { type erodible; }` in
    constant/chuteProperties (paper §2.2): not periodic in x, an upstream wall
    at x = 0, a release box of flow material behind a gate, an erodible bed of
    the flow material on the fixed rough base, held by a lip at the downstream
    end, and an outlet beyond the lip where grains are removed.

        x = 0          gateX          windowCentre            lipX   outlet   xLength
        |  release box  |                                      |lip|  ...  |//|
        |  (on the bed) |gate                                  |   |       |//|
        |=========================== erodible bed =============|   |       |//|
        |---------------------------- frozen rough base -------|

    Property (substrate/) | Description                                          | Required | Default | Units
    type          | erodible                                                     | yes      |         |
    depth         | settled thickness of the erodible bed above baseTop          | yes      |         | length
    gateOpening   | height of the gap under the gate once opened, above the bed  | yes      |         | length
    lipHeight     | height of the lip above baseTop                              | yes      |         | length
    releaseLength | length of the release box (x of the gate)                    | yes      |         | length
    releaseHeight | height of the release material above the bed                 | yes      |         | length
    outletLength  | chute beyond the lip; grains in its downstream half are removed | no    | 10 [d43] | length
    psd           | size distribution of the fixed rough base                    | yes      |         |
    (chuteProperties) sizes/<size>/length | upstream wall to the lip             | yes      |         | length
    (chuteProperties) sizes/<size>/width  | distance between the side walls      | yes      |         | length
    (chuteProperties) periodic            | must be no                           | no       | no      |

    The bed lies on the base from the upstream wall to the lip (also under the
    release box). The gate is a plate (gateThickness 1 d43); closed, its lower
    edge is one d43 below the nominal bed top; at t = 0 it is replaced by the
    same plate with its lower edge gateOpening above the measured bed top.
    The gate and the lip are fix wall/gran/region blocks, the outlet is
    fix evaporate every frame.

    Bad input (gf::Error naming the file and keyword): depth <= 0, gateOpening
    <= 0 or above releaseHeight (the box), lipHeight above the domain height
    (depth + releaseHeight, the top of the material at rest), a release box
    longer than the chute, periodic yes.

Usage
    gf::ErodibleChute chute = gf::ErodibleChute::fromDict(chuteDict, material);
    gf::ChutePacking p = chute.pack(material, fillFraction, seed);
    LammpsInput input(chute.chute, material, controls, p.baseTop);
    lmp.commands(chute.fixCommands(input, material, false, stepsPerFrame, seed));
\*---------------------------------------------------------------------------*/
#pragma once

#include "dem/ChutePacking.hpp"
#include "granular/ChuteGeometry.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace gf
{

class Dictionary;
class LammpsInput;
class Material;
struct ParticleArrays;

class ErodibleChute
{
public:
    //- `dict` is constant/chuteProperties (setD43 is applied)
    static ErodibleChute fromDict(Dictionary& dict, const Material& material);

    //- The keywords of constant/chuteProperties for an erodible bed (psd not looked into)
    static std::vector<std::string> keywords();

    //- Base layer under the chute, the bed, the release material above the bed
    //  in the box (the last `releaseGrains` particles); every grain clear of the
    //  walls and the lip
    ChutePacking pack(const Material& material, double fillFraction, std::uint64_t seed,
                      std::size_t* releaseGrains = nullptr) const;

    //- Regions of the gate, the lip, the outlet (also after read_restart)
    std::vector<std::string> regionCommands(double baseTop) const;
    //- Remove inserted grains that overlap the closed gate
    std::vector<std::string> clearGateCommands() const;
    //- Upstream wall, lip, gate (closed or open); with the gate open (a resumed run)
    //  also the outlet
    std::vector<std::string> fixCommands(const LammpsInput& input, const Material& material,
                                         bool gateOpen, long everySteps,
                                         std::uint64_t seed) const;
    //- The chute's own walls afresh: upstream wall, lip, gate (its region defined), plus
    //  LammpsInput::wallCommands (floor, side walls). In this LAMMPS every init of a
    //  wall/gran fix re-applies the Tsuji conversion of its damping, so the walls are
    //  redefined before each run that follows an init (LammpsInput::wallCommands)
    std::vector<std::string> wallCommands(const LammpsInput& input, const Material& material,
                                          bool gateOpen) const;
    //- Remove the grains in the outlet every `everySteps` (fix evaporate); issue after
    //  reset_timestep 0 (fix evaporate keeps the step it was defined at)
    std::vector<std::string> outletCommands(long everySteps, std::uint64_t seed) const;
    //- Replace the closed gate by the open one (lower edge at bedTop + gateOpening)
    std::vector<std::string> openGateCommands(const LammpsInput& input,
                                              const Material& material) const;

    //- Bed top measured on the settled grains: mean, over 1.5 d43 cells of the
    //  middle half of the bed (gate to lip), of the highest grain top of the cell
    double measureBedTop(const ParticleArrays& a) const;

    //- dem/chuteGeometry with the erodible keys (periodic no)
    std::string dictionaryText(double baseTop, double bedTop, double flowD43, double flowD32,
                               double density) const;

    double gateX() const { return releaseLength; }
    double lipX() const { return chuteLength; }
    double xLength() const { return chuteLength + lipThickness + outletLength; }
    double outletStart() const { return chuteLength + lipThickness + 0.5*outletLength; }
    //- Middle of the bed between the gate and the lip: the camera window
    double windowCentre() const { return 0.5*(gateX() + gateThickness + lipX()); }

    //- slope, width, base PSD, packingFraction (length = xLength, periodic no)
    ChuteGeometry chute;
    double chuteLength = 0;     //!< upstream wall (x = 0) to the lip [m]
    double depth = 0;           //!< erodible bed thickness [m]
    double gateOpening = 0;
    double lipHeight = 0;       //!< above baseTop [m]
    double releaseLength = 0;
    double releaseHeight = 0;
    double outletLength = 0;
    double gateThickness = 0;
    double lipThickness = 0;
    double d43 = 0;
    double largest = 0;         //!< largest flow or base grain [m]

    //- Set by the driver once the bed has settled (the open gate's datum)
    double bedTop = 0;
    double baseTop = 0;
};

} // namespace gf
