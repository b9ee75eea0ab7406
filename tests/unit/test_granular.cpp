/*---------------------------------------------------------------------------*\
Description
    Unit tests of src/granular: size histograms (moments, sampling, log-normal
    defaults of DESIGN.md §6, bad input), material, chute geometry.
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "granular/ChuteGeometry.hpp"
#include "granular/Material.hpp"
#include "granular/ParticleSizeDistribution.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>

using gf::ParticleSizeDistribution;

using gf::test::expectErrorMatching;

namespace
{

const char* chuteText = R"(
slope 38 [deg];
size small;
sizes { small { length 10 [d43]; width 10 [d43]; depth 15 [d43]; }
        paper { length 40 [d43]; width 10 [d43]; depth 15 [d43]; } }
substrate { type fixed; psd { type logNormal; d43 1063.5 [um]; d32 983.0 [um]; } }
)";

const char* materialText = R"(
psd { type logNormal; d43 875.4 [um]; d32 814.7 [um]; }
density 2650 [kg/m^3];
youngsModulus 1.5e7 [Pa];
restitution 0.6;
friction 0.5;
)";

} // namespace

TEST(ParticleSizeDistribution, logNormalDefaultsKeepThePapersDiameters)
{
    const auto flow = ParticleSizeDistribution::paperFlowSand();
    EXPECT_NEAR(flow.d43(), 875.4e-6, 1e-9);
    EXPECT_NEAR(flow.d32(), 814.7e-6, 1e-9);
    const auto base = ParticleSizeDistribution::paperBaseSand();
    EXPECT_NEAR(base.d43(), 1063.5e-6, 1e-9);
    EXPECT_NEAR(base.d32(), 983.0e-6, 1e-9);
    // ±3σ with σ ≈ 0.268 spans a factor exp(6σ) ≈ 5
    EXPECT_NEAR(flow.maxDiameter()/flow.minDiameter(), std::exp(6*0.268), 0.4);
}

TEST(ParticleSizeDistribution, samplingReproducesD43AndD32)
{
    for (const auto& psd : {ParticleSizeDistribution::paperFlowSand(),
                            ParticleSizeDistribution({0.5e-3, 0.6e-3, 0.8e-3, 1.0e-3, 1.2e-3},
                                                     {0.1, 0.3, 0.4, 0.2})})
    {
        std::mt19937_64 rng(7);
        const std::vector<double> d = psd.sample(3000, rng);
        EXPECT_NEAR(ParticleSizeDistribution::sampleD43(d)/psd.d43(), 1.0, 0.02);
        EXPECT_NEAR(ParticleSizeDistribution::sampleD32(d)/psd.d32(), 1.0, 0.02);
        for (double v : d)
        {
            ASSERT_GE(v, psd.minDiameter());
            ASSERT_LE(v, psd.maxDiameter());
        }
    }
}

TEST(ParticleSizeDistribution, histogramMomentsOfASingleNarrowBin)
{
    ParticleSizeDistribution p({1.0e-3, 1.0001e-3}, {1.0});
    EXPECT_NEAR(p.d43(), 1.00005e-3, 1e-8);
    EXPECT_NEAR(p.d32(), 1.00005e-3, 1e-8);
}

TEST(ParticleSizeDistribution, samplingIsReproducibleFromTheSeed)
{
    const auto psd = ParticleSizeDistribution::paperFlowSand();
    std::mt19937_64 a(42), b(42);
    EXPECT_EQ(psd.sample(100, a), psd.sample(100, b));
}

TEST(ParticleSizeDistribution, fractionsNotSummingToOneNameFileAndKeyword)
{
    const auto dict = gf::Dictionary::parse(
        "psd { type histogram; diameters (0.5 0.8 1.2) [mm]; volumeFractions (0.3 0.5); }",
        "constant/granularProperties");
    expectErrorMatching([&] { ParticleSizeDistribution::fromDict(dict.subDict("psd")); },
                "sum to 0.8");
    expectErrorMatching([&] { ParticleSizeDistribution::fromDict(dict.subDict("psd")); },
                "constant/granularProperties");
}

TEST(ParticleSizeDistribution, histogramFromDictionaryInMillimetres)
{
    const auto dict = gf::Dictionary::parse(
        "psd { type histogram; diameters (0.5 0.8 1.2) [mm]; volumeFractions (0.4 0.6); }",
        "granularProperties");
    const auto p = ParticleSizeDistribution::fromDict(dict.subDict("psd"));
    EXPECT_DOUBLE_EQ(p.minDiameter(), 0.5e-3);
    EXPECT_DOUBLE_EQ(p.maxDiameter(), 1.2e-3);
    EXPECT_GT(p.d43(), p.d32());
    EXPECT_GT(p.d43(), 0.8e-3);
    EXPECT_LT(p.d43(), 1.2e-3);
}

TEST(Material, readsTheContactLawAndRayleighTime)
{
    auto dict = gf::Dictionary::parse(materialText, "granularProperties");
    const gf::Material m = gf::Material::fromDict(dict);
    EXPECT_EQ(m.contactModel, "hertz");
    EXPECT_DOUBLE_EQ(m.rollingFriction, 0.0);
    EXPECT_DOUBLE_EQ(m.wallFriction, 0.0);
    EXPECT_NEAR(dict.d43(), 875.4e-6, 1e-9);
    // T_R = π R sqrt(ρ/G)/(0.1631ν + 0.8766), G = E/(2(1+ν)): d = 0.6 mm, E = 5e7 -> 11.9 µs
    gf::Material s = m;
    s.youngsModulus = 5e7;
    EXPECT_NEAR(s.rayleighTime(0.6e-3), 1.1953e-5, 2e-8);
}

TEST(Material, badValuesNameTheKeyword)
{
    auto dict = gf::Dictionary::parse(std::string(materialText) + "restitution 1.5;",
                                      "granularProperties");
    expectErrorMatching([&] { gf::Material::fromDict(dict); }, "restitution");
    auto dict2 = gf::Dictionary::parse(std::string(materialText) + "contactModel hooky;",
                                       "granularProperties");
    expectErrorMatching([&] { gf::Material::fromDict(dict2); }, "hertz.*hooke|hooke.*hertz");
}

TEST(ChuteGeometry, lengthsInD43AndTheSizeSwitch)
{
    auto dict = gf::Dictionary::parse(chuteText, "constant/chuteProperties");
    const auto g = gf::ChuteGeometry::fromDict(dict, 875.4e-6, 1.5e-3);
    EXPECT_NEAR(g.slope, 38.0*M_PI/180.0, 1e-12);
    EXPECT_NEAR(g.length, 10*875.4e-6, 1e-12);
    EXPECT_NEAR(g.depth, 15*875.4e-6, 1e-12);
    auto paper = gf::Dictionary::parse(std::string(chuteText) + "size paper;", "chuteProperties");
    EXPECT_NEAR(gf::ChuteGeometry::fromDict(paper, 875.4e-6, 1.5e-3).length, 40*875.4e-6, 1e-12);
    const std::string text = g.dictionaryText(1.2e-3, 875.4e-6, 814.7e-6, 2650);
    const auto back = gf::Dictionary::parse(text, "chuteGeometry");
    EXPECT_NEAR(back.lookup<double>("baseTop", "m"), 1.2e-3, 1e-12);
    EXPECT_NEAR(back.lookup<double>("yHigh", "m"), 10*875.4e-6, 1e-12);
    EXPECT_NEAR(back.lookup<double>("baseD43", "m"), 1063.5e-6, 1e-9);
}

TEST(ChuteGeometry, slopeOutsideZeroToSixtyIsAnError)
{
    for (const char* slope : {"0 [deg]", "60 [deg]", "-5 [deg]", "75 [deg]"})
    {
        auto dict = gf::Dictionary::parse(std::string(chuteText) + "slope " + slope + ";",
                                          "constant/chuteProperties");
        expectErrorMatching([&] { gf::ChuteGeometry::fromDict(dict, 875.4e-6, 1.5e-3); },
                    "chuteProperties.*slope.*outside \\(0, 60\\) deg");
    }
}

TEST(ChuteGeometry, basePsdLargerThanTheDomainIsAnError)
{
    auto dict = gf::Dictionary::parse(std::string(chuteText)
        + "substrate { type fixed; psd { type logNormal; d43 5 [mm]; d32 4 [mm]; } }",
        "constant/chuteProperties");
    expectErrorMatching([&] { gf::ChuteGeometry::fromDict(dict, 875.4e-6, 1.5e-3); },
                "chuteProperties.*base size distribution.*larger than the domain");
}

TEST(ChuteGeometry, aDomainBeyondOneMachineIsAnErrorNamingItsLargestSize)
{
    // depth 1e9 [d43] was accepted and grew memory by ~100 MB/s; sizes in [m] meant as [d43]
    // hold ~1e12 grains
    for (const char* sizes : {"sizes { small { length 10 [d43]; width 10 [d43]; depth 1e9 [d43]; } }",
                              "sizes { small { length 10 [m]; width 10 [m]; depth 15 [m]; } }"})
    {
        auto dict = gf::Dictionary::parse(std::string(chuteText) + sizes, "constant/chuteProperties");
        expectErrorMatching([&] { gf::ChuteGeometry::fromDict(dict, 875.4e-6, 1.5e-3); },
                            "chuteProperties.*about .* grains \\((depth|length) the largest size\\).*more than 1e\\+09");
    }
    // the paper's domain (93.57 x 10 x 15 d43, ~1.2e4 grains) and far larger ones pass
    auto big = gf::Dictionary::parse(std::string(chuteText)
        + "sizes { small { length 400 [d43]; width 100 [d43]; depth 50 [d43]; } }", "constant/chuteProperties");
    EXPECT_NO_THROW(gf::ChuteGeometry::fromDict(big, 875.4e-6, 1.5e-3));
}

