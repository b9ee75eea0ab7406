/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of src/boundary zone classification (paper §2.5, Fig 3):
    synthetic profiles with known zone tops (linear substrate, exponential
    buffer, Bagnold-like flow, decaying gaseous zone) with PIV-like noise over
    many seeds; a profile without a buffer zone; the persistence rule against a
    single outlier; bad thresholds; the fits themselves.
\*---------------------------------------------------------------------------*/
#include "boundary/ProfileFits.hpp"
#include "boundary/ZoneClassifier.hpp"
#include "caseDict/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace gf;

namespace
{
constexpr double d43 = 8.754e-4;          // m, flow sand (paper §2.1)
constexpr double spacing = 0.25*d43;      // last PIV pass 0.5 d43 windows, 50 % overlap
// Random error of one vector (Thielicke & Stamhuis 2014) averaged over a
// 23 d43 column, plus a fluctuation proportional to the velocity
constexpr double noiseFloor = 0.02/4.8;   // px/frame, 0.02/sqrt(23)
constexpr double noiseRelative = 0.002;

struct SyntheticProfile
{
    double substrateTop, bufferTop, flowTop;   // m
    bool buffer = true;
};

// u in px/frame at height z [m]
double syntheticVelocity(const SyntheticProfile& s, double z)
{
    const double creep = 0.002 + 0.0005*z/d43;
    const double z1 = s.substrateTop, z2 = s.bufferTop, H = s.flowTop;
    if (z < z1) return creep;
    const double u1 = 0.002 + 0.0005*z1/d43;
    double u2 = u1, slope2 = 2.0/d43;        // px/frame/m at the base of the flow
    if (s.buffer)
    {
        const double amplitude = 0.2, length = 1.5*d43;
        if (z < z2) return u1 + amplitude*(std::exp((z - z1)/length) - 1.0);
        u2 = u1 + amplitude*(std::exp((z2 - z1)/length) - 1.0);
        slope2 = amplitude*std::exp((z2 - z1)/length)/length;
    }
    const double depth = H - z2;
    const double bagnold = [&](double zz)
    {
        const double t = std::min(1.0, (zz - z2)/depth);
        return u2 + slope2*(2.0/3.0)*depth*(1.0 - std::pow(1.0 - t, 1.5));
    }(z);
    if (z <= H) return bagnold;
    const double uMax = u2 + slope2*(2.0/3.0)*depth;
    return uMax*std::exp(-(z - H)/d43);      // saltating grains slowed by air drag
}

VelocityProfile makeProfile(const SyntheticProfile& s, std::mt19937& rng, bool noise, double top = 24*d43)
{
    std::normal_distribution<double> gauss(0.0, 1.0);
    VelocityProfile p;
    for (double z = 0.5*spacing; z < top; z += spacing)
    {
        const double u = syntheticVelocity(s, z);
        const double sigma = noiseFloor + noiseRelative*u;
        p.z.push_back(z);
        p.u.push_back(u + (noise ? sigma*gauss(rng) : 0.0));
    }
    return p;
}

} // namespace


TEST(ProfileFits, lineAndExponentialRecoverTheirParameters)
{
    std::vector<double> z, u, w;
    std::vector<std::size_t> all;
    for (int i = 0; i < 12; ++i)
    {
        z.push_back(1e-3 + i*2e-4);
        u.push_back(0.3 + 0.5*std::exp(1500.0*(z.back() - 1e-3)));
        w.push_back(1.0);
        all.push_back(i);
    }
    const ExponentialFit e = fitExponential(z, u, w, all);
    EXPECT_NEAR(e.rate, 1500.0, 1.0);
    EXPECT_NEAR(e.amplitude, 0.5, 1e-3);
    EXPECT_NEAR(e.offset, 0.3, 1e-3);
    EXPECT_GT(e.rSquared, 0.999999);
    EXPECT_GT(e.chordDeviation(z.front(), z.back()), 1.0);

    std::vector<double> line;
    for (double zz : z) line.push_back(0.01 - 3.0*zz);
    const LineFit l = fitLine(z, line, w, all);
    EXPECT_NEAR(l.slope, -3.0, 1e-9);
    EXPECT_NEAR(l.intercept, 0.01, 1e-12);
}

TEST(ProfileFits, fallingDataIsNoExponentialRise)
{
    std::vector<double> z{0, 1, 2, 3}, u{4, 3, 2, 1}, w(4, 1.0);
    const ExponentialFit e = fitExponential(z, u, w, {0, 1, 2, 3});
    EXPECT_EQ(e.amplitude, 0.0);
    EXPECT_NEAR(e.offset, 2.5, 1e-12);
}

TEST(ZoneClassifier, noiseFreeProfileZoneTops)
{
    const SyntheticProfile s{6*d43, 10*d43, 18*d43};
    std::mt19937 rng(1);
    const ZoneProfile zones = ZoneClassifier(pivErrorFloor)(makeProfile(s, rng, false));
    ASSERT_TRUE(zones.hasFlow);
    ASSERT_TRUE(zones.hasBuffer);
    EXPECT_NEAR(zones.substrateTop, s.substrateTop, 0.5*d43);
    EXPECT_NEAR(zones.bufferTop, s.bufferTop, 0.5*d43);
    EXPECT_NEAR(zones.flowTop, s.flowTop, 0.5*d43);
    EXPECT_NEAR(zones.maxVelocityHeight, s.flowTop, 0.5*d43);
    EXPECT_GT(zones.bufferRSquared, 0.999);
    // the line describes the substrate's creep to well within the threshold
    EXPECT_NEAR(zones.substrateFit(3*d43), 0.0035, 0.2*pivErrorFloor);
}

TEST(ZoneClassifier, zoneTopsWithinHalfD43UnderPivNoiseOverManySeeds)
{
    const ZoneClassifier classify(pivErrorFloor);
    int seeds = 0;
    for (unsigned seed = 1; seed <= 40; ++seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> jitter(-0.5, 0.5);
        const SyntheticProfile s{(5.5 + jitter(rng))*d43, (10.0 + jitter(rng))*d43, (18.0 + jitter(rng))*d43};
        VelocityProfile p = makeProfile(s, rng, true);
        // one PIV outlier in the substrate of every other profile
        if (seed % 2 == 0) p.u[8 + seed % 7] += 0.1;
        const ZoneProfile zones = classify(p);
        SCOPED_TRACE("seed " + std::to_string(seed));
        ASSERT_TRUE(zones.hasFlow);
        EXPECT_TRUE(zones.hasBuffer);
        EXPECT_NEAR(zones.substrateTop/d43, s.substrateTop/d43, 0.5);
        EXPECT_NEAR(zones.bufferTop/d43, s.bufferTop/d43, 0.5);
        EXPECT_NEAR(zones.flowTop/d43, s.flowTop/d43, 0.5);
        EXPECT_NEAR(zones.maxVelocityHeight/d43, s.flowTop/d43, 0.5);
        EXPECT_GT(zones.bufferRSquared, 0.99);
        ++seeds;
    }
    EXPECT_EQ(seeds, 40);
}

TEST(ZoneClassifier, accuracyStatisticsOver500Seeds)
{
    // The threshold definition lags the construction's kinks by the height the
    // profile needs to depart by 0.025 px/frame: ~0.2 d43 here. Noise ends a
    // buffer early now and then; the rate must stay rare.
    const ZoneClassifier classify(pivErrorFloor);
    constexpr int seeds = 500;
    int within[3] = {0, 0, 0};
    double lag[3] = {0, 0, 0};
    for (unsigned seed = 1000; seed < 1000 + seeds; ++seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> jitter(-0.5, 0.5);
        const SyntheticProfile s{(5.5 + jitter(rng))*d43, (10.0 + jitter(rng))*d43, (18.0 + jitter(rng))*d43};
        const ZoneProfile zones = classify(makeProfile(s, rng, true));
        const double error[3] = {(zones.substrateTop - s.substrateTop)/d43, (zones.bufferTop - s.bufferTop)/d43,
                                 (zones.flowTop - s.flowTop)/d43};
        for (int k = 0; k < 3; ++k)
        {
            within[k] += std::abs(error[k]) <= 0.5;
            lag[k] += error[k]/seeds;
        }
    }
    EXPECT_EQ(within[0], seeds);                 // substrate top: every profile
    EXPECT_GE(within[1], int(0.98*seeds));       // buffer top: measured 499/500
    EXPECT_EQ(within[2], seeds);                 // flow top: every profile
    EXPECT_GT(lag[0], 0.1);  EXPECT_LT(lag[0], 0.3);
    EXPECT_GT(lag[1], 0.1);  EXPECT_LT(lag[1], 0.3);
    EXPECT_LT(std::abs(lag[2]), 0.2);
    RecordProperty("bufferWithinHalfD43", within[1]);
}

TEST(ZoneClassifier, sigmaWeightsDoNotMoveTheTops)
{
    const SyntheticProfile s{6*d43, 10*d43, 18*d43};
    const ZoneClassifier classify(pivErrorFloor);
    for (unsigned seed = 100; seed < 120; ++seed)
    {
        std::mt19937 rng(seed);
        VelocityProfile p = makeProfile(s, rng, true);
        for (double u : p.u) p.sigma.push_back(noiseFloor + noiseRelative*std::abs(u));
        const ZoneProfile zones = classify(p);
        ASSERT_TRUE(zones.hasBuffer);
        EXPECT_NEAR(zones.substrateTop/d43, 6.0, 0.5);
        EXPECT_NEAR(zones.bufferTop/d43, 10.0, 0.5);
        EXPECT_NEAR(zones.flowTop/d43, 18.0, 0.5);
    }
}

TEST(ZoneClassifier, bagnoldDirectlyOnTheSubstrateHasNoBufferZone)
{
    SyntheticProfile s{5*d43, 5*d43, 17*d43};
    s.buffer = false;
    const ZoneClassifier classify(pivErrorFloor);
    for (unsigned seed = 1; seed <= 20; ++seed)
    {
        std::mt19937 rng(seed);
        const ZoneProfile zones = classify(makeProfile(s, rng, seed > 1));
        SCOPED_TRACE("seed " + std::to_string(seed));
        ASSERT_TRUE(zones.hasFlow);
        EXPECT_FALSE(zones.hasBuffer);
        EXPECT_TRUE(std::isnan(zones.bufferRSquared));
        EXPECT_EQ(zones.bufferTop, zones.substrateTop);
        EXPECT_NEAR(zones.substrateTop/d43, 5.0, 0.5);
        EXPECT_NEAR(zones.flowTop/d43, 17.0, 0.5);
    }
}

TEST(ZoneClassifier, singleOutlierDoesNotEndTheSubstrateButOneSuffixOfTwoDoes)
{
    const SyntheticProfile s{8*d43, 12*d43, 20*d43};
    std::mt19937 rng(7);
    VelocityProfile p = makeProfile(s, rng, false);
    const std::size_t spike = 12;   // z = 3.1 d43, inside the substrate
    p.u[spike] += 0.08;
    const ZoneProfile robust = ZoneClassifier(pivErrorFloor, 2)(p);
    EXPECT_NEAR(robust.substrateTop/d43, 8.0, 0.5);
    const ZoneProfile fragile = ZoneClassifier(pivErrorFloor, 1)(p);
    EXPECT_NEAR(fragile.substrateTop, 0.5*(p.z[spike - 1] + p.z[spike]), 1e-12);

    // two consecutive departing points are a real departure
    p.u[spike + 1] += 0.08;
    const ZoneProfile ended = ZoneClassifier(pivErrorFloor, 2)(p);
    EXPECT_NEAR(ended.substrateTop, 0.5*(p.z[spike - 1] + p.z[spike]), 1e-12);
}

TEST(ZoneClassifier, quiescentBedIsAllSubstrate)
{
    VelocityProfile p;
    std::mt19937 rng(3);
    std::normal_distribution<double> gauss(0.0, noiseFloor);
    for (int i = 0; i < 40; ++i) { p.z.push_back(i*spacing); p.u.push_back(gauss(rng)); }
    p.u.push_back(std::nan(""));  // masked air above the bed
    p.z.push_back(40*spacing);
    const ZoneProfile zones = ZoneClassifier(pivErrorFloor)(p);
    EXPECT_FALSE(zones.hasFlow);
    EXPECT_DOUBLE_EQ(zones.substrateTop, 39*spacing);
    EXPECT_EQ(zones.flowThickness(), 0.0);
}

TEST(ZoneClassifier, unsortedInputGivesTheSameZones)
{
    const SyntheticProfile s{6*d43, 10*d43, 18*d43};
    std::mt19937 rng(5);
    VelocityProfile p = makeProfile(s, rng, true);
    const ZoneProfile sorted = ZoneClassifier(pivErrorFloor)(p);
    std::reverse(p.z.begin(), p.z.end());
    std::reverse(p.u.begin(), p.u.end());
    const ZoneProfile reversed = ZoneClassifier(pivErrorFloor)(p);
    EXPECT_DOUBLE_EQ(sorted.substrateTop, reversed.substrateTop);
    EXPECT_DOUBLE_EQ(sorted.bufferTop, reversed.bufferTop);
    EXPECT_DOUBLE_EQ(sorted.flowTop, reversed.flowTop);
}

TEST(ZoneClassifier, badInputIsAnError)
{
    EXPECT_THROW(ZoneClassifier(0.0), Error);
    EXPECT_THROW(ZoneClassifier(-0.025), Error);
    try
    {
        ZoneClassifier(-0.01);
        FAIL() << "no error for a negative threshold";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("threshold -0.01 must be > 0"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ZoneClassifier(0.025, 0), Error);
    VelocityProfile tiny;
    tiny.z = {0, 1, 2};
    tiny.u = {0, 1, 2};
    EXPECT_THROW(ZoneClassifier(0.025)(tiny), Error);
    VelocityProfile mismatched;
    mismatched.z = {0, 1, 2, 3, 4};
    mismatched.u = {0, 1, 2, 3};
    EXPECT_THROW(ZoneClassifier(0.025)(mismatched), Error);
}
