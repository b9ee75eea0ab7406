#include "dem/LammpsInput.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

constexpr double pi = 3.14159265358979323846;
constexpr double gravity = 9.81;   // m/s^2

std::string num(double v)
{
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
}

} // namespace

LammpsInput::LammpsInput
(
    ChuteGeometry chute, Material material, DemControls controls, double baseTop
)
:
    chute_(std::move(chute)),
    material_(std::move(material)),
    controls_(std::move(controls)),
    baseTop_(baseTop)
{}

std::vector<std::string> LammpsInput::systemCommands(const std::string& dataFile) const
{
    std::vector<std::string> commands
    {
        "units si",
        "atom_style sphere",
        "atom_modify map array",
        "dimension 3",
        // periodic in x, or finite (erodible bed: grains leave through the outlet, fix
        // evaporate, before the boundary)
        chute_.periodic ? "boundary p f fm" : "boundary f f fm",
        "newton off",
        "comm_modify vel yes"
    };
    for (const std::string& p : processorCommands()) commands.push_back(p);
    commands.push_back("read_data " + dataFile);
    return commands;
}

std::vector<std::string> LammpsInput::restartSystemCommands(const std::string& restartFile) const
{
    std::vector<std::string> commands = processorCommands();
    commands.push_back("read_restart " + restartFile);
    commands.push_back("comm_modify vel yes");
    return commands;
}

std::vector<std::string> LammpsInput::processorCommands() const
{
    // before the box exists (read_data, read_restart)
    if (controls_.decomposition == "slabs") return {"processors * 1 1"};
    return {};
}

std::string LammpsInput::contactArguments(double friction, bool rolling) const
{
    const Material& m = material_;
    std::ostringstream os;
    if (m.contactModel == "hooke")
    {
        // η for mass_velocity damping from e for a pair of d43 grains: ζ = -ln e/sqrt(π² + ln² e)
        const double d = m.psd.d43();
        const double mass = m.density*pi/6*d*d*d;
        const double massEff = 0.5*mass;
        const double le = std::log(m.restitution);
        const double zeta = -le/std::sqrt(pi*pi + le*le);
        const double eta = 2*zeta*std::sqrt(m.normalStiffness/massEff);
        os << "hooke " << num(m.normalStiffness) << ' ' << num(eta)
           << " tangential linear_history " << num(2.0/7.0*m.normalStiffness) << " 1.0 "
           << num(friction) << " damping mass_velocity";
    }
    else
    {
        if (m.cohesionModel == "none")
        {
            os << "hertz/material " << num(m.youngsModulus) << ' ' << num(m.restitution) << ' '
               << num(m.poissonRatio);
        }
        else
        {
            os << m.cohesionModel << ' ' << num(m.youngsModulus) << ' ' << num(m.restitution)
               << ' ' << num(m.poissonRatio) << ' ' << num(m.surfaceEnergy);
        }
        os << " tangential mindlin NULL 1.0 " << num(friction) << " damping tsuji";
    }
    if (rolling && m.rollingFriction > 0)
    {
        os << " rolling sds " << num(m.rollingStiffness) << ' ' << num(m.rollingDamping) << ' '
           << num(m.rollingFriction);
    }
    return os.str();
}

std::vector<std::string> LammpsInput::modelCommands() const
{
    const Material& m = material_;
    std::vector<std::string> c =
    {
        "print \"\"\"demChuteFoam: " + controls_.timeStepCriterion + "\"\"\"",
        "group flow type 1",
        "group base type 2",
        "neighbor " + num(controls_.neighbourSkin) + " bin",
        "neigh_modify delay 0 every 1 check yes exclude type 2 2",
        "timestep " + num(controls_.timeStep),
        "pair_style granular",
        "pair_coeff * * " + contactArguments(m.friction, true),
    };
    const std::vector<std::string> walls = wallCommands();
    c.insert(c.end(), walls.begin(), walls.end());
    const std::vector<std::string> rest =
    {
        "fix integrate flow nve/sphere",
        "velocity base set 0 0 0",
        "compute flowKE flow ke",
        "thermo_style custom step time atoms c_flowKE",
        "thermo_modify lost error norm no",
        "thermo " + std::to_string(std::max(1L, std::lround(0.05/controls_.timeStep)))
    };
    c.insert(c.end(), rest.begin(), rest.end());
    return c;
}

std::vector<std::string> LammpsInput::wallCommands() const
{
    const Material& m = material_;
    return
    {
        // the flat floor under the base catches flow grains that reach it through gaps
        "fix floor flow wall/gran granular " + contactArguments(m.floorFriction, true)
            + " zplane 0 NULL",
        // a frictionless wall has no use for rolling resistance
        "fix sideWalls flow wall/gran granular "
            + contactArguments(m.wallFriction, m.wallFriction > 0)
            + " yplane 0 " + num(chute_.width)
    };
}

long LammpsInput::settleSteps() const
{
    return std::lround(controls_.settleTime/controls_.timeStep);
}

std::vector<std::string> LammpsInput::settleCommands() const
{
    return {"fix gravity flow gravity " + num(gravity) + " vector 0 0 -1"};
}

std::vector<std::string> LammpsInput::tiltCommands(bool startShear) const
{
    std::vector<std::string> c =
    {
        "unfix gravity",
        "fix gravity flow gravity " + num(gravity) + " chute " + num(chute_.slope*180.0/pi)
    };
    if (startShear && controls_.startVelocity > 0)
    {
        // a packed bed at rest needs a steeper slope to start than to keep flowing
        // (hysteresis): start it sheared, 0 at baseTop to startVelocity at the top
        c.push_back("variable flowTop equal bound(flow,zmax)");
        c.push_back("velocity flow ramp vx 0.0 " + num(controls_.startVelocity) + " z "
                    + num(baseTop_) + " ${flowTop} sum yes units box");
    }
    return c;
}

std::string LammpsInput::script(const std::string& dataFile, long flowSteps,
                                const std::string& note) const
{
    std::ostringstream os;
    os << "# LAMMPS input written by demChuteFoam; replay with: lmp -in dem/in.lammps\n"
       << "# (from the case folder). The solver issues the same commands through the\n"
       << "# C library API and runs the flow in chunks to sample frames.\n";
    if (!note.empty())
    {
        os << "# " << note << '\n';
    }
    os << "# " << controls_.timeStepCriterion << "\n\n";
    for (const auto& c : systemCommands(dataFile)) os << c << '\n';
    os << '\n';
    for (const auto& c : modelCommands()) os << c << '\n';
    os << "\n# settle under vertical gravity\n";
    for (const auto& c : settleCommands()) os << c << '\n';
    os << "run " << settleSteps() << "\n\n# tilt to the slope and flow\n";
    for (const auto& c : tiltCommands(true)) os << c << '\n';
    os << "# the walls afresh: FixWallGran::init() re-converts its Tsuji damping on every init\n";
    for (const auto& c : wallCommands()) os << c << '\n';
    os << "reset_timestep 0\n";
    os << "run " << flowSteps << '\n';
    return os.str();
}

} // namespace gf
