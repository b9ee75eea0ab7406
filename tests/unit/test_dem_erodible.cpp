/*---------------------------------------------------------------------------*\
Description
    Unit tests of the erodible-bed chute of demChuteFoam (src/dem/ErodibleChute):
    bad input (gate opening <= 0 or above the box, lip above the domain, bed
    depth <= 0, periodic yes), the packing (no overlaps, every grain clear of
    the upstream wall, the closed gate's slab and the lip; bed and release
    masses), the LAMMPS commands (finite x, gate, lip, outlet), the bed-top
    measurement, dem/chuteGeometry and frames built from gathered atoms.
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/Format.hpp"
#include "dem/DemControls.hpp"
#include "dem/DemDriver.hpp"
#include "dem/ErodibleChute.hpp"
#include "frames/FrameFile.hpp"
#include "dem/LammpsInput.hpp"
#include "dem/LammpsSession.hpp"
#include "granular/Material.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using gf::test::expectErrorMatching;
namespace fs = std::filesystem;

namespace
{

constexpr double pi = 3.14159265358979323846;

const char* materialText = R"(
psd { type logNormal; d43 875.4 [um]; d32 814.7 [um]; }
density 2650 [kg/m^3];
youngsModulus 1.5e7 [Pa];
restitution 0.6;
friction 0.5;
wallFriction 0.2;
)";

// The tutorial's chute (cases/chuteErodible31), shorter
std::string chuteText(const std::string& substrateExtra = "", const std::string& top = "")
{
    return "slope 31 [deg];\nperiodic no;\n" + top
         + "sizes { small { length 24 [mm]; width 5 [mm]; } }\n"
           "substrate { type erodible; depth 6 [mm]; lipHeight 6 [mm]; gateOpening 2.4 [mm];\n"
           "releaseLength 8 [mm]; releaseHeight 8 [mm];\n" + substrateExtra
         + "psd { type logNormal; d43 1063.5 [um]; d32 983.0 [um]; } }\n";
}

gf::Material material()
{
    auto m = gf::Dictionary::parse(materialText, "granularProperties");
    return gf::Material::fromDict(m);
}

gf::ErodibleChute chute(const std::string& text)
{
    auto d = gf::Dictionary::parse(text, "constant/chuteProperties");
    return gf::ErodibleChute::fromDict(d, material());
}

} // namespace


// The substrate's driver is chosen by name (gf::DemDriver::New); a misspelt name is an error
// naming the file, line and keyword, with the names there are
TEST(DemDriver, theSubstrateIsSelectedByItsName)
{
    const auto dir = gf::test::testDir("dem");
    const fs::path file = dir / "constant" / "chuteProperties";
    auto selected = [&](const std::string& text)
    {
        gf::test::writeFile(file, text);
        return gf::DemDriver::New(gf::CaseTree(dir), gf::RunMessages())->type();
    };
    EXPECT_EQ(selected(chuteText()), "erodible");
    EXPECT_EQ(selected("substrate { type fixed; }"), "fixed");
    // no substrate { }: the fixed base's reader says what is missing
    EXPECT_EQ(selected("slope 31 [deg];"), "fixed");
    EXPECT_EQ(gf::DemDriver::substrates(), (std::vector<std::string>{"erodible", "fixed"}));
    expectErrorMatching([&] { selected("slope 31 [deg];\nsubstrate\n{\n    type erodable;\n}\n"); },
                        "constant/chuteProperties at line 4: keyword 'type' is 'erodable' but "
                        "must be one of: erodible, fixed \\(did you mean .erodible.\\?\\)");
}


TEST(ErodibleChute, geometryFromTheDictionary)
{
    const gf::ErodibleChute e = chute(chuteText());
    const double d43 = 875.4e-6;
    EXPECT_NEAR(e.chute.slope*180/pi, 31.0, 1e-12);
    EXPECT_FALSE(e.chute.periodic);
    EXPECT_NEAR(e.gateX(), 8e-3, 1e-12);
    EXPECT_NEAR(e.lipX(), 24e-3, 1e-12);
    EXPECT_NEAR(e.xLength(), 24e-3 + 2*d43 + 10*d43, 1e-9);   // lip 2 d43, outlet 10 d43
    EXPECT_NEAR(e.outletStart(), 24e-3 + 2*d43 + 5*d43, 1e-9);
    EXPECT_NEAR(e.windowCentre(), 0.5*(8e-3 + d43 + 24e-3), 1e-9);
    EXPECT_NEAR(e.chute.length, e.xLength(), 1e-15);
}


TEST(ErodibleChute, badInputNamesFileAndKeyword)
{
    const std::string file = "constant/chuteProperties";
    expectErrorMatching([&] { chute(chuteText("gateOpening 0 [mm];")); },
                        file + ".*gateOpening.*must be > 0");
    expectErrorMatching([&] { chute(chuteText("gateOpening -1 [mm];")); },
                        file + ".*gateOpening.*must be > 0");
    expectErrorMatching([&] { chute(chuteText("gateOpening 9 [mm];")); },
                        file + ".*gateOpening 0.009 m is larger than the release box");
    expectErrorMatching([&] { chute(chuteText("lipHeight 15 [mm];")); },
                        file + ".*lipHeight 0.015 m is higher than the domain.*0.014 m");
    expectErrorMatching([&] { chute(chuteText("depth 0 [mm];")); },
                        file + ".*depth.*must be > 0");
    expectErrorMatching([&] { chute(chuteText("depth -2 [mm];")); },
                        file + ".*depth.*must be > 0");
    for (const char* slope : {"0 [deg]", "60 [deg]", "-5 [deg]"})
    {
        expectErrorMatching([&] { chute(chuteText("", std::string("slope ") + slope + ";\n")); },
                            file + " at line 3: slope .* deg is outside \\(0, 60\\) deg");
    }
    expectErrorMatching([&] { chute(chuteText("", "periodic yes;\n")); },
                        file + " at line 3: .*finite chute: set .periodic no.");
    expectErrorMatching([&] { chute(chuteText("releaseLength 24 [mm];")); },
                        file + ".*length.*leaves no bed");
}


TEST(ErodibleChute, packingIsClearOfWallsGateAndLip)
{
    const gf::Material m = material();
    const gf::ErodibleChute e = chute(chuteText());
    std::size_t release = 0;
    const gf::ChutePacking p = e.pack(m, 0.3, 7, &release);
    ASSERT_GT(release, 100u);
    ASSERT_GT(p.count(1), 1000u);
    ASSERT_GT(p.count(2), 20u);
    const double d43 = m.psd.d43();
    double bedVolume = 0, boxVolume = 0;
    double bedFillTop = 0, boxBottom = 1;
    for (std::size_t i = 0; i < p.particles.size(); ++i)
    {
        const auto& q = p.particles[i];
        const bool inBox = i >= p.particles.size() - release;
        const double r = 0.5*q.d;
        EXPECT_GE(q.x - r, -1e-12);                       // upstream wall x = 0
        EXPECT_LE(q.x + r, e.lipX() + 1e-12);             // lip
        EXPECT_GE(q.y - r, -1e-12);
        EXPECT_LE(q.y + r, e.chute.width + 1e-12);
        EXPECT_GE(q.z - r, -1e-12);                       // floor
        if (inBox)
        {
            EXPECT_EQ(q.type, 1);
            EXPECT_LE(q.x + r, e.gateX() + 1e-12);         // inside the release box
            boxVolume += pi/6*q.d*q.d*q.d;
            boxBottom = std::min(boxBottom, q.z - r);
        }
        else if (q.type == 1)
        {
            bedVolume += pi/6*q.d*q.d*q.d;
            bedFillTop = std::max(bedFillTop, q.z + r);
        }
    }
    EXPECT_GT(boxBottom, bedFillTop);                       // the release lies above the bed
    // masses: (length - largest grain) x width x depth x packingFraction, and the same for the box
    const double bedTarget = (e.lipX() - e.largest)*e.chute.width*e.depth*0.58;
    const double boxTarget = (e.gateX() - e.largest)*e.chute.width*e.releaseHeight*0.58;
    EXPECT_NEAR(bedVolume/bedTarget, 1.0, 0.03);
    EXPECT_NEAR(boxVolume/boxTarget, 1.0, 0.03);
    // no two grains overlap
    std::size_t overlaps = 0;
    for (std::size_t i = 0; i < p.particles.size(); ++i)
    {
        for (std::size_t j = i + 1; j < p.particles.size(); ++j)
        {
            const auto& a = p.particles[i];
            const auto& b = p.particles[j];
            const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z, rr = 0.5*(a.d + b.d);
            if (dx*dx + dy*dy + dz*dz < rr*rr*(1 - 1e-9)) ++overlaps;
        }
    }
    EXPECT_EQ(overlaps, 0u);
    EXPECT_GT(d43, 0);
}


TEST(ErodibleChute, lammpsCommandsOfTheFiniteChute)
{
    const gf::Material m = material();
    gf::ErodibleChute e = chute(chuteText());
    auto control = gf::Dictionary::parse("endTime 0.4 [s]; sampleDuration 0.4 [s];", "controlDict");
    auto dem = gf::Dictionary::parse("", "demDict");
    const gf::DemControls c = gf::DemControls::fromDicts(control, dem, m);
    const double baseTop = 1e-3;
    const gf::LammpsInput input(e.chute, m, c, baseTop);
    auto joined = [](const std::vector<std::string>& v)
    {
        std::string s;
        for (const auto& l : v) s += l + "\n";
        return s;
    };
    const std::string system = joined(input.systemCommands("dem/initial.data"));
    EXPECT_NE(system.find("boundary f f fm\n"), std::string::npos) << system;
    const std::string regions = joined(e.regionCommands(baseTop));
    // closed gate: lower edge one d43 below the nominal bed top (baseTop + depth)
    const double d43 = m.psd.d43();
    EXPECT_TRUE(std::regex_search(regions, std::regex("region gateClosed block 0.008 "
        + gf::formatNumber(0.008 + d43) + " INF INF " + gf::formatNumber(baseTop + 6e-3 - d43)
        + " INF side out units box"))) << regions;
    EXPECT_NE(regions.find("region lip block 0.024 " + gf::formatNumber(0.024 + 2*d43)
                           + " INF INF INF 0.007 side out units box"), std::string::npos) << regions;
    EXPECT_NE(regions.find("region outlet block " + gf::formatNumber(e.outletStart())
                           + " INF INF INF INF INF units box"), std::string::npos) << regions;
    const std::string closed = joined(e.fixCommands(input, m, false, 262, 12345));
    EXPECT_NE(closed.find("fix upstreamWall flow wall/gran granular hertz/material"),
              std::string::npos) << closed;
    EXPECT_NE(closed.find("tangential mindlin NULL 1.0 0.2 damping tsuji xplane 0 NULL"),
              std::string::npos) << closed;
    EXPECT_NE(closed.find("region lip\n"), std::string::npos);
    EXPECT_NE(closed.find("region gateClosed\n"), std::string::npos);
    EXPECT_EQ(closed.find("evaporate"), std::string::npos) << closed;   // defined after reset_timestep
    EXPECT_EQ(gf::ErodibleChute().outletCommands(262, 12345).at(0),
              "fix outlet flow evaporate 262 1000000 outlet 12346");
    e.bedTop = 7.2e-3;
    const std::string open = joined(e.openGateCommands(input, m));
    EXPECT_NE(open.find("unfix gate\n"), std::string::npos);
    EXPECT_NE(open.find("region gateOpen block 0.008 " + gf::formatNumber(0.008 + d43) + " INF INF "
                        + gf::formatNumber(7.2e-3 + 2.4e-3) + " INF side out units box"),
              std::string::npos) << open;
    EXPECT_NE(open.find("region gateOpen\n"), std::string::npos);
    // the resumed run defines the open gate directly
    const std::string resumed = joined(e.fixCommands(input, m, true, 262, 1));
    EXPECT_NE(resumed.find("region gateOpen\n"), std::string::npos);
    EXPECT_NE(resumed.find("fix outlet flow evaporate 262 1000000 outlet 2\n"), std::string::npos);
}


TEST(ErodibleChute, bedTopIsTheMeanTopOfTheHighestGrains)
{
    const gf::ErodibleChute e = chute(chuteText());
    const double d43 = e.d43;
    // a square lattice of 1 d43 grains, two layers, the upper at z = 5 mm; one tall grain per
    // cell would move the mean by its excess over the number of cells
    gf::ParticleArrays a;
    int id = 1;
    auto add = [&](double x, double y, double z, int type)
    {
        a.id.push_back(id++); a.type.push_back(type); a.radius.push_back(0.5*d43);
        a.x.insert(a.x.end(), {x, y, z}); a.v.insert(a.v.end(), {0, 0, 0});
    };
    for (double x = 0.25*d43; x < e.xLength(); x += 0.5*d43)
    {
        for (double y = 0.25*d43; y < e.chute.width; y += 0.5*d43)
        {
            add(x, y, 5e-3 - d43, 1);
            add(x, y, 5e-3, 1);
            add(x, y, 0.5*d43, 2);      // the frozen base does not count
        }
    }
    EXPECT_NEAR(e.measureBedTop(a), 5e-3 + 0.5*d43, 1e-12);
    // grains outside the middle half of the bed (here: in the release box) do not count
    add(0.5*e.gateX(), 0.5*e.chute.width, 20e-3, 1);
    EXPECT_NEAR(e.measureBedTop(a), 5e-3 + 0.5*d43, 1e-12);
    EXPECT_THROW(e.measureBedTop(gf::ParticleArrays{}), gf::Error);
}


TEST(ErodibleChute, chuteGeometrySaysFiniteAndGivesTheBed)
{
    const gf::ErodibleChute e = chute(chuteText());
    const std::string text = e.dictionaryText(1e-3, 7.1e-3, 875.4e-6, 814.7e-6, 2650);
    const gf::Dictionary d = gf::Dictionary::parse(text, "dem/chuteGeometry");
    EXPECT_FALSE(d.lookup<bool>("periodic"));
    EXPECT_NEAR(d.lookup<double>("xLength", "m"), e.xLength(), 1e-9);
    EXPECT_NEAR(d.lookup<double>("baseTop", "m"), 1e-3, 1e-12);
    EXPECT_NEAR(d.lookup<double>("bedTop", "m"), 7.1e-3, 1e-12);
    EXPECT_NEAR(d.lookup<double>("bedDepth", "m"), 6.1e-3, 1e-12);
    EXPECT_NEAR(d.lookup<double>("gateBottom", "m"), 7.1e-3 + 2.4e-3, 1e-12);
    EXPECT_NEAR(d.lookup<double>("lipTop", "m"), 7e-3, 1e-12);
    EXPECT_NEAR(d.lookup<double>("windowCentre", "m"), e.windowCentre(), 1e-9);
    EXPECT_EQ(d.lookup<std::string>("substrate"), "erodible");
}


TEST(ErodibleChute, frameFromGatheredAtoms)
{
    gf::ParticleArrays a;
    a.id = {3, 7};
    a.type = {1, 2};
    a.radius = {4e-4, 5e-4};
    a.x = {1e-3, 2e-3, 3e-3, 4e-3, 1e-3, 6e-3};
    a.v = {0.5, 0, -0.1, 0, 0, 0};
    const gf::Frame f = gf::frameFromParticles(a, 12, 0.25, 0.04, 0.005);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f.index, 12u);
    EXPECT_DOUBLE_EQ(f.time, 0.25);
    EXPECT_DOUBLE_EQ(f.box[1], 0.04);
    EXPECT_DOUBLE_EQ(f.box[3], 0.005);
    EXPECT_NEAR(f.box[5], 6e-3 + 5e-4, 1e-12);
    EXPECT_FLOAT_EQ(f.id[1], 7.0f);
    EXPECT_FLOAT_EQ(f.d[0], 8e-4f);
    EXPECT_FLOAT_EQ(f.vx[0], 0.5f);
    EXPECT_FLOAT_EQ(f.vz[0], -0.1f);
}
