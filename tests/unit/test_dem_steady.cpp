/*---------------------------------------------------------------------------*\
Description
    Unit tests of the online steady-state detector (paper §2.3 plus a trend
    check) and of the per-interval flow statistics.
\*---------------------------------------------------------------------------*/
#include "dem/FlowStatistics.hpp"
#include "dem/SteadyStateDetector.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

gf::FlowInterval interval(double t, double v, double s = 0.3, double h = 0.015)
{
    return {t, v, s, h, 1e-4};
}

} // namespace

TEST(SteadyStateDetector, steadyAfterConsecutiveQuietIntervals)
{
    gf::SteadyStateDetector d(gf::SteadyStateCriteria{});
    d.add(interval(0.25, 0.80));
    d.add(interval(0.50, 1.00));
    EXPECT_FALSE(d.steady());                 // too few intervals, and a 20 % jump
    d.add(interval(0.75, 1.01));
    EXPECT_FALSE(d.steady());                 // the window still holds the jump
    d.add(interval(1.00, 1.00));
    EXPECT_TRUE(d.steady()) << d.report();
}

TEST(SteadyStateDetector, noWindowEndingBeforeEarliestTimeIsSteady)
{
    gf::SteadyStateCriteria c;
    c.earliestTime = 1.5;
    gf::SteadyStateDetector d(c);
    for (int i = 1; i <= 5; ++i)
    {
        d.add(interval(0.25*i, 1.0));              // steady from 0.75 s on by the other tests
        EXPECT_FALSE(d.steady()) << "t = " << 0.25*i;
    }
    d.add(interval(1.5, 1.0));
    EXPECT_TRUE(d.steady()) << d.report();
}

TEST(SteadyStateDetector, slowRampPassesPairwiseButFailsTheTrend)
{
    gf::SteadyStateDetector d(gf::SteadyStateCriteria{});
    for (int i = 1; i <= 6; ++i)
    {
        d.add(interval(0.25*i, 1.0 + 0.04*i));   // 4 % per interval: each pair passes
    }
    EXPECT_LT(d.lastChanges()[0], 0.05);
    EXPECT_GT(d.trend(), 0.05);
    EXPECT_FALSE(d.steady()) << d.report();
}

TEST(SteadyStateDetector, heightAndStdChangesBlockSteadiness)
{
    gf::SteadyStateDetector a(gf::SteadyStateCriteria{});
    a.add(interval(0.25, 1.0, 0.3, 0.015));
    a.add(interval(0.50, 1.0, 0.3, 0.017));   // +12 % height
    a.add(interval(0.75, 1.0, 0.3, 0.017));
    EXPECT_FALSE(a.steady());
    gf::SteadyStateDetector b(gf::SteadyStateCriteria{});
    b.add(interval(0.25, 1.0, 0.30));
    b.add(interval(0.50, 1.0, 0.33));          // +9 % std
    b.add(interval(0.75, 1.0, 0.33));
    EXPECT_FALSE(b.steady());
}

TEST(SteadyStateDetector, aJammedFlowIsStoppedNotSteady)
{
    gf::SteadyStateDetector d(gf::SteadyStateCriteria{});
    for (int i = 1; i <= 4; ++i)
    {
        d.add(interval(0.25*i, 0.001, 0.0001));
    }
    EXPECT_TRUE(d.stopped());
    EXPECT_FALSE(d.steady());
}

TEST(FlowStatistics, meanStdHeightAndEnergyOfFlowingGrains)
{
    gf::ParticleArrays a;
    const double r = 0.5e-3, baseTop = 1e-3;
    // two flowing grains at heights 1 and 3 mm above baseTop, one frozen grain ignored
    a.id = {1, 2, 3};
    a.type = {1, 1, 2};
    a.radius = {r, r, r};
    a.x = {0, 0, baseTop + 1e-3, 0, 0, baseTop + 3e-3, 0, 0, 0.5e-3};
    a.v = {1.0, 0, 0, 3.0, 0, 0, 100, 0, 0};
    gf::FlowStatistics s(baseTop, 2650);
    s.addSample(a);
    s.addSample(a);
    const gf::FlowInterval f = s.finish(0.25);
    EXPECT_DOUBLE_EQ(f.endTime, 0.25);
    EXPECT_DOUBLE_EQ(f.meanVelocity, 2.0);
    EXPECT_DOUBLE_EQ(f.velocityStd, 1.0);
    EXPECT_NEAR(f.flowHeight, 2*2e-3, 1e-15);          // 2 × mean height
    const double m = 2650*4.0/3.0*M_PI*r*r*r;
    EXPECT_NEAR(f.kineticEnergy, 0.5*m*(1 + 9), 1e-15);
    EXPECT_EQ(s.samples(), 0u);
}
