/*---------------------------------------------------------------------------*\
Description
    Unit tests of the LAMMPS input generation and run control of src/dem:
    the generated input holds exactly the styles asked for, the time step
    criterion, bad run-control input, the packed insertion.
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "dem/ChutePacking.hpp"
#include "dem/DemControls.hpp"
#include "dem/LammpsInput.hpp"
#include "granular/ChuteGeometry.hpp"
#include "granular/Material.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <set>
#include <sstream>

using gf::test::expectErrorMatching;

namespace
{

const char* materialText = R"(
psd { type logNormal; d43 875.4 [um]; d32 814.7 [um]; }
density 2650 [kg/m^3];
youngsModulus 1.5e7 [Pa];
restitution 0.6;
friction 0.5;
)";

const char* chuteText = R"(
slope 38 [deg];
sizes { small { length 10 [d43]; width 10 [d43]; depth 15 [d43]; } }
substrate { type fixed; psd { type logNormal; d43 1063.5 [um]; d32 983.0 [um]; } }
)";

const char* controlText = "endTime 3 [s]; sampleDuration 0.5 [s]; frameRate 1800 [Hz];";

struct ChuteSetup
{
    gf::Material material;
    gf::ChuteGeometry chute;
    gf::DemControls controls;
};

ChuteSetup setup(const std::string& materialExtra, const std::string& demText = "",
            const std::string& controlExtra = "")
{
    auto m = gf::Dictionary::parse(std::string(materialText) + materialExtra, "granularProperties");
    ChuteSetup s{gf::Material::fromDict(m), {}, {}};
    auto c = gf::Dictionary::parse(chuteText, "chuteProperties");
    s.chute = gf::ChuteGeometry::fromDict(c, s.material.psd.d43(), s.material.psd.maxDiameter());
    auto control = gf::Dictionary::parse(std::string(controlText) + controlExtra, "system/controlDict");
    auto dem = gf::Dictionary::parse(demText, "system/demDict");
    dem.setD43(s.material.psd.d43());
    s.controls = gf::DemControls::fromDicts(control, dem, s.material);
    return s;
}

std::string script(const ChuteSetup& s)
{
    return gf::LammpsInput(s.chute, s.material, s.controls, 1e-3).script("dem/initial.data", 1000);
}

// Words of the commands of a script (comments and print lines left out)
std::multiset<std::string> words(const std::string& text)
{
    std::multiset<std::string> w;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#' || line.rfind("print", 0) == 0) continue;
        std::istringstream l(line);
        for (std::string word; l >> word;) w.insert(word);
    }
    return w;
}

} // namespace

TEST(LammpsInput, defaultsAreHertzMindlinTsujiWithoutOptionalEffects)
{
    const std::string text = script(setup(""));
    const auto w = words(text);
    EXPECT_EQ(w.count("hertz/material"), 5u);      // pair, floor, side walls; walls again at the tilt
    EXPECT_EQ(w.count("mindlin"), 5u);
    EXPECT_EQ(w.count("tsuji"), 5u);
    EXPECT_EQ(w.count("rolling"), 0u);
    EXPECT_EQ(w.count("jkr") + w.count("dmt") + w.count("hooke"), 0u);
    EXPECT_EQ(w.count("nve/sphere"), 1u);
    EXPECT_EQ(w.count("chute"), 1u);
    EXPECT_NE(text.find("fix sideWalls flow wall/gran granular hertz/material 15000000 0.6 0.3 "
                        "tangential mindlin NULL 1.0 0 damping tsuji yplane 0 "), std::string::npos)
        << text;
    EXPECT_NE(text.find("neigh_modify delay 0 every 1 check yes exclude type 2 2"), std::string::npos);
    EXPECT_NE(text.find("fix gravity flow gravity 9.81 chute 38"), std::string::npos);
    EXPECT_NE(text.find("read_data dem/initial.data"), std::string::npos);
    EXPECT_NE(text.find("run 1000"), std::string::npos);
    // the walls are defined afresh after the settle (FixWallGran re-converts its damping on
    // every init): the flow run is the first init of the fixes it uses
    const std::size_t tilt = text.find("fix gravity flow gravity 9.81 chute 38");
    EXPECT_NE(text.find("fix floor flow wall/gran", tilt), std::string::npos) << text;
    EXPECT_NE(text.find("fix sideWalls flow wall/gran", tilt), std::string::npos) << text;
    EXPECT_LT(text.find("fix sideWalls flow wall/gran", tilt), text.find("run 1000")) << text;
}

TEST(LammpsInput, optionalEffectsAppearOnlyWhenAsked)
{
    const std::string text = script(setup("rollingFriction 0.3; wallFriction 0.4; "
                                          "cohesion { model jkr; surfaceEnergy 0.05 [J/m^2]; }"));
    const auto w = words(text);
    EXPECT_EQ(w.count("rolling"), 5u);
    EXPECT_EQ(w.count("sds"), 5u);
    EXPECT_EQ(w.count("jkr"), 5u);
    EXPECT_EQ(w.count("hertz/material"), 0u);
    EXPECT_NE(text.find("pair_coeff * * jkr 15000000 0.6 0.3 0.05 tangential mindlin NULL 1.0 0.5 "
                        "damping tsuji rolling sds 200 0.0001 0.3"), std::string::npos) << text;
    EXPECT_NE(text.find("tangential mindlin NULL 1.0 0.4 damping tsuji rolling sds 200 0.0001 0.3 "
                        "yplane"), std::string::npos) << text;
}

TEST(LammpsInput, slabDecompositionCutsAlongTheChuteOnlyBeforeTheBoxExists)
{
    // auto: LAMMPS's own grid (for 93.57 x 10 x 37 d43 on 16 ranks it cuts z as well, and the
    // upper half of the box holds almost no grains)
    EXPECT_EQ(script(setup("")).find("processors"), std::string::npos);
    const ChuteSetup s = setup("", "decomposition slabs;");
    const gf::LammpsInput in(s.chute, s.material, s.controls, 1e-3);
    const std::string text = in.script("dem/initial.data", 1000);
    EXPECT_NE(text.find("processors * 1 1"), std::string::npos) << text;
    EXPECT_LT(text.find("processors * 1 1"), text.find("read_data dem/initial.data")) << text;
    const std::vector<std::string> restart = in.restartSystemCommands("dem/restart/restart_450.lammps");
    ASSERT_GE(restart.size(), 2u);
    EXPECT_EQ(restart[0], "processors * 1 1");
    EXPECT_EQ(restart[1], "read_restart dem/restart/restart_450.lammps");
    expectErrorMatching([] { setup("", "decomposition columns;"); }, "decomposition.*auto.*slabs");
}

TEST(LammpsInput, hookeUsesLinearHistoryAndMassVelocityDamping)
{
    const auto w = words(script(setup("contactModel hooke; normalStiffness 2000 [N/m];")));
    EXPECT_EQ(w.count("hooke"), 5u);
    EXPECT_EQ(w.count("linear_history"), 5u);
    EXPECT_EQ(w.count("mass_velocity"), 5u);
    EXPECT_EQ(w.count("tsuji") + w.count("hertz/material"), 0u);
}

TEST(DemControls, timeStepFromRayleighFractionDividesTheFramePeriod)
{
    const ChuteSetup s = setup("", "rayleighFraction 0.2;");
    const double tr = s.material.rayleighTime(s.material.psd.minDiameter());
    EXPECT_LE(s.controls.timeStep, 0.2*tr);
    EXPECT_GT(s.controls.timeStep, 0.19*tr);
    EXPECT_NEAR(s.controls.stepsPerFrame*s.controls.timeStep, 1.0/1800, 1e-15);
    EXPECT_NE(s.controls.timeStepCriterion.find("Rayleigh"), std::string::npos);
    // 18000 Hz must work too
    const ChuteSetup fast = setup("", "rayleighFraction 0.2;", "frameRate 18000 [Hz];");
    EXPECT_NEAR(fast.controls.stepsPerFrame*fast.controls.timeStep, 1.0/18000, 1e-16);
}

TEST(DemControls, frameRateNotAMultipleOfTheTimeStepIsAnError)
{
    expectErrorMatching([] { setup("", "timeStep 2.1e-6 [s];"); },
                "system/demDict.*timeStep.*not a multiple");
    // 1/1800 s = 250 x 2.2222 µs is accepted
    EXPECT_EQ(setup("", "timeStep 2.222222222222e-6 [s];").controls.stepsPerFrame, 250);
}

TEST(DemControls, aTimeStepAboveTheRayleighTimeIsAnError)
{
    // 1/frameRate (one step per frame, 52 x T_R here) was accepted; LAMMPS then lost atoms
    expectErrorMatching([] { setup("", "timeStep 5.5555555555556e-4 [s];"); },
                        "system/demDict.*timeStep.* x the Rayleigh time .*contacts are not resolved");
    const ChuteSetup s = setup("", "");
    const double tr = s.material.rayleighTime(s.material.psd.minDiameter());
    // a step just below T_R that divides the frame period passes
    const long steps = long(std::ceil((1.0/1800)/tr));
    std::ostringstream ok;
    ok.precision(17);
    ok << "timeStep " << (1.0/1800)/steps << " [s];";
    EXPECT_EQ(setup("", ok.str()).controls.stepsPerFrame, steps);
}

TEST(DemControls, badRunControlNamesFileAndKeyword)
{
    expectErrorMatching([] { setup("", "", "sampleDuration 5 [s];"); }, "controlDict.*sampleDuration");
    expectErrorMatching([] { setup("", "steadyState { tolerance -1; }"); }, "demDict.*tolerance");
    expectErrorMatching([] { setup("", "fillFraction 0.6;"); }, "demDict.*fillFraction");
    expectErrorMatching([] { setup("", "steadyState { earliestTime 3 [s]; }"); },
                        "demDict.*earliestTime.*endTime");
    EXPECT_DOUBLE_EQ(setup("", "steadyState { earliestTime 2 [s]; }").controls.steady.earliestTime, 2.0);
}

TEST(ChutePacking, baseLayerAndFlowGrainsWithoutOverlap)
{
    const ChuteSetup s = setup("");
    const auto p = gf::ChutePacking::generate(s.chute, s.material, 0.3, 12345);
    const std::size_t nFlow = p.count(1), nBase = p.count(2);
    // 10 x 10 x 15 d43 at 0.58 solid fraction of the paper's sand: about 2,500 grains
    EXPECT_GT(nFlow, 2200u);
    EXPECT_LT(nFlow, 2900u);
    EXPECT_GT(nBase, 60u);
    const auto d = p.diameters(1);
    EXPECT_NEAR(gf::ParticleSizeDistribution::sampleD43(d)/s.material.psd.d43(), 1.0, 0.02);
    EXPECT_NEAR(gf::ParticleSizeDistribution::sampleD32(d)/s.material.psd.d32(), 1.0, 0.02);
    // the base layer is an unbiased sample of its distribution (about 150 grains: 8 %)
    const auto db = p.diameters(2);
    EXPECT_NEAR(gf::ParticleSizeDistribution::sampleD43(db)/s.chute.basePsd.d43(), 1.0, 0.08);
    double topSum = 0;
    for (const auto& q : p.particles)
    {
        ASSERT_GE(q.y - 0.5*q.d, -1e-12);
        ASSERT_LE(q.y + 0.5*q.d, s.chute.width + 1e-12);
        if (q.type == 2)
        {
            EXPECT_DOUBLE_EQ(q.z, 0.5*q.d);
            topSum += q.d;
        }
    }
    EXPECT_NEAR(p.baseTop, topSum/nBase, 1e-12);
    // no two grains overlap (x periodic)
    const auto& a = p.particles;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        for (std::size_t j = i + 1; j < a.size(); ++j)
        {
            double dx = a[i].x - a[j].x;
            dx -= s.chute.length*std::round(dx/s.chute.length);
            const double dy = a[i].y - a[j].y, dz = a[i].z - a[j].z;
            const double r = 0.5*(a[i].d + a[j].d);
            ASSERT_GE(dx*dx + dy*dy + dz*dz, r*r*(1 - 1e-12)) << i << " " << j;
        }
    }
    // the same seed gives the same packing
    const auto again = gf::ChutePacking::generate(s.chute, s.material, 0.3, 12345);
    EXPECT_EQ(again.lammpsData(), p.lammpsData());
}
