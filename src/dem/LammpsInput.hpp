/*---------------------------------------------------------------------------*\
Description
    gf::LammpsInput: the LAMMPS commands of a chute run, generated from the
    material, the chute and the run control, in the shape of LAMMPS's
    bench/in.chute: units si, atom_style sphere, x periodic, side walls and the
    floor as fix wall/gran, frozen base (type 2, not integrated, no 2-2 pairs),
    pair_style granular, fix gravity ... chute θ, fix nve/sphere.

    Contact (pair_coeff * * ...), by contactModel and the optional effects:
        hertz: hertz/material E e ν  tangential mindlin NULL 1.0 μ  damping tsuji
        hooke: hooke k_n η  tangential linear_history (2/7)k_n 1.0 μ  damping mass_velocity
        cohesion jkr|dmt: jkr|dmt E e ν γ in place of hertz/material
        rollingFriction > 0: rolling sds k_r γ_r μ_r
    With damping tsuji the number e is the restitution the model is asked for;
    the restitution obtained differs (docs/demChuteFoam.md).

    The same blocks feed the in-process driver and dem/in.lammps, which replays
    the run with `cd <case> && lmp -in dem/in.lammps`.

Usage
    gf::LammpsInput in(chute, material, controls, baseTop);
    for (const auto& c : in.systemCommands("dem/initial.data")) session.command(c);
    std::string text = in.script("dem/initial.data", flowSteps);
\*---------------------------------------------------------------------------*/
#pragma once

#include "dem/DemControls.hpp"
#include "granular/ChuteGeometry.hpp"
#include "granular/Material.hpp"

#include <string>
#include <vector>

namespace gf
{

class LammpsInput
{
public:
    LammpsInput(ChuteGeometry chute, Material material, DemControls controls, double baseTop);

    std::vector<std::string> systemCommands(const std::string& dataFile) const;
    std::vector<std::string> restartSystemCommands(const std::string& restartFile) const;
    //- demDict decomposition slabs: `processors * 1 1` (none for auto)
    std::vector<std::string> processorCommands() const;
    std::vector<std::string> modelCommands() const;
    std::vector<std::string> settleCommands() const;
    //- Tilt gravity to the slope; with startShear the start-up velocity ramp
    std::vector<std::string> tiltCommands(bool startShear) const;
    //- The floor and side walls (fix wall/gran floor, sideWalls). Issued again, the same IDs
    //  replace the fixes in place: this LAMMPS's FixWallGran::init() applies the Tsuji
    //  restitution-to-damping conversion to its stored coefficient on every init (every run
    //  with setup, every write_restart), so a wall is only right for the first run after
    //  its definition. The driver redefines them before every run that has a setup.
    std::vector<std::string> wallCommands() const;

    //- The normal/tangential/damping/rolling arguments of pair_coeff or wall/gran
    std::string contactArguments(double friction, bool rolling) const;

    long settleSteps() const;
    //- The whole replayable input: system, model, settle, tilt, `run flowSteps`
    std::string script(const std::string& dataFile, long flowSteps,
                       const std::string& note = "") const;

    const DemControls& controls() const { return controls_; }

private:
    ChuteGeometry chute_;
    Material material_;
    DemControls controls_;
    double baseTop_;
};

} // namespace gf
