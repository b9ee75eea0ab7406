/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of src/profiles fits and the steady-state detector:
    fit through the origin (slope, uncentred R^2, share within 10/20 %,
    bootstrap interval), Bagnold profile, a ramp then a plateau.
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "profiles/BagnoldFit.hpp"
#include "profiles/OriginFit.hpp"
#include "profiles/SteadyWindowDetector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace gf;

TEST(OriginFit, handComputedSlopeAndR2)
{
    // a = 31/14; residuals -3/14, -6/14, 5/14; SSres = 5/14; sum y^2 = 69
    const std::vector<double> x{1, 2, 3, NAN, 4}, y{2, 4, 7, 1, NAN};
    OriginFit f = OriginFit::fit(x, y);
    EXPECT_EQ(f.points, 3u);
    EXPECT_NEAR(f.slope, 31.0/14.0, 1e-14);
    EXPECT_NEAR(f.r2, 1.0 - 5.0/(14.0*69.0), 1e-14);
    // mean y = 13/3, sum (y - mean)^2 = 12.6667
    EXPECT_NEAR(f.r2Centred, 1.0 - (5.0/14.0)/(38.0/3.0), 1e-12);
    EXPECT_DOUBLE_EQ(f.within10, 1.0);     // relative errors 9.7 %, 9.7 %, 5.4 %
    EXPECT_NEAR(OriginFit::shareWithin(x, y, f.slope, 0.06), 1.0/3.0, 1e-14);
    EXPECT_THROW(OriginFit::fit({1, NAN}, {1, 2}), Error);
    EXPECT_THROW(OriginFit::fit({0, 0}, {1, 2}), Error);
}

TEST(OriginFit, shareWithinTenAndTwentyPercent)
{
    // y = x (1 + e) with e = 0.05, 0.15, 0.25, -0.05: the fit slope is near 1
    std::vector<double> x, y;
    for (double e : {0.05, 0.15, 0.25, -0.05, -0.15})
        for (int i = 1; i <= 4; ++i) { x.push_back(i); y.push_back(i*(1 + e)); }
    OriginFit f = OriginFit::fit(x, y);
    EXPECT_NEAR(f.slope, 1.05, 1e-12);
    // relative to 1.05 x: e' = (1+e)/1.05 - 1 = 0, 0.095, 0.190, -0.095, -0.190
    EXPECT_NEAR(f.within10, 3.0/5.0, 1e-12);
    EXPECT_NEAR(f.within20, 1.0, 1e-12);
}

TEST(OriginFit, bootstrapIntervalMatchesTheStandardError)
{
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.05);
    std::uniform_real_distribution<double> xs(0.1, 1.0);
    std::vector<double> x, y;
    double sxx = 0;
    for (int i = 0; i < 400; ++i)
    {
        x.push_back(xs(rng));
        y.push_back(1.344*x.back() + noise(rng));
        sxx += x.back()*x.back();
    }
    OriginFit f = OriginFit::fit(x, y);
    OriginFit::bootstrap(x, y, f, 2000, 5);
    const double se = 0.05/std::sqrt(sxx);
    EXPECT_NEAR(f.slope, 1.344, 4*se);
    EXPECT_LT(f.ciLow, f.slope);
    EXPECT_GT(f.ciHigh, f.slope);
    EXPECT_NEAR(f.ciHigh - f.ciLow, 2*1.96*se, 0.25*2*1.96*se);
    OriginFit again = OriginFit::fit(x, y);
    OriginFit::bootstrap(x, y, again, 2000, 5);
    EXPECT_DOUBLE_EQ(again.ciLow, f.ciLow);            // fixed seed: reproducible
}

TEST(BagnoldFit, recoversPrefactorAndDepth)
{
    const double d = 8.754e-4, h = 18*d, A = 1500.0;
    std::vector<double> z, v;
    for (int i = 0; i < 16; ++i)
    {
        z.push_back((i + 0.5)*d);
        v.push_back(A*(std::pow(h, 1.5) - std::pow(h - z.back(), 1.5)));
    }
    BagnoldFit f = BagnoldFit::fit(z, v);
    EXPECT_NEAR(f.depth/h, 1.0, 1e-4);
    EXPECT_NEAR(f.prefactor/A, 1.0, 1e-4);
    EXPECT_GT(f.r2, 0.999999);
    EXPECT_NEAR(f.velocity(5*d), A*(std::pow(h, 1.5) - std::pow(h - 5*d, 1.5)), 1e-6);
}

TEST(BagnoldFit, aPlugFlowFitsBadly)
{
    // a velocity that falls with height is no Bagnold profile: R^2 well below 0.95
    std::vector<double> z, v;
    for (int i = 0; i < 12; ++i) { z.push_back(i + 0.5); v.push_back(12.0 - i); }
    EXPECT_LT(BagnoldFit::fit(z, v).r2, 0.5);
    EXPECT_THROW(BagnoldFit::fit({1, 2}, {1, 2}), Error);
}

namespace
{
std::vector<SteadyWindowDetector::Sample> rampThenPlateau(double plateauStart, double rate,
                                                         double frameRate, double endTime)
{
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::vector<SteadyWindowDetector::Sample> s;
    for (int k = 0; k/frameRate < endTime; ++k)
    {
        const double t = k/frameRate;
        const double u = t < plateauStart ? 2.0*t/plateauStart : 2.0 + rate*(t - plateauStart);
        s.push_back({t, u*(1 + noise(rng)), 0.3*u*(1 + noise(rng)),
                     0.01*(t < plateauStart ? 0.5 + 0.5*t/plateauStart : 1.0)});
    }
    return s;
}
} // namespace

TEST(SteadyWindowDetector, findsThePlateauStartWithinOneInterval)
{
    SteadyWindowDetector detector({});
    for (double plateauStart : {1.0, 1.13, 1.6})
    {
        auto w = detector.detect(rampThenPlateau(plateauStart, 0.0, 600, 4.0));
        ASSERT_TRUE(w.found) << w.reason;
        EXPECT_GE(w.start, plateauStart - 0.25) << "plateau at " << plateauStart;
        EXPECT_LE(w.start, plateauStart + 0.25) << "plateau at " << plateauStart;
        EXPECT_NEAR(w.end, 4.0, 1e-9);
        EXPECT_EQ(w.intervals.size(), 16u);
    }
}

TEST(SteadyWindowDetector, slowAccelerationIsNotSteady)
{
    // 0.3 m/s^2 at 2 m/s: 3.75 % per 0.25 s passes the interval test, the trend does not
    SteadyWindowDetector detector({});
    auto w = detector.detect(rampThenPlateau(0.5, 0.3, 600, 4.0));
    EXPECT_FALSE(w.found);
    EXPECT_NE(w.reason.find("drift"), std::string::npos) << w.reason;

    SteadyWindowDetector::Options noTrend;
    noTrend.trendDuration = 0;
    EXPECT_TRUE(SteadyWindowDetector(noTrend).detect(rampThenPlateau(0.5, 0.3, 600, 4.0)).found);
}

TEST(SteadyWindowDetector, toleranceAndHeightTolerance)
{
    // a 6 % step every interval up to 0.75 s, then flat: steady from 0 at 10 % (footage),
    // from 0.75 s at 5 %
    std::vector<SteadyWindowDetector::Sample> s;
    for (int k = 0; k < 800; ++k)
    {
        const double t = k/400.0;
        s.push_back({t, 1.0 + 0.06*std::min(std::floor(t/0.25), 3.0), 0.2, 0.01});
    }
    SteadyWindowDetector::Options footage;
    footage.tolerance = 0.10;
    footage.trendDuration = 0;
    EXPECT_NEAR(SteadyWindowDetector(footage).detect(s).start, 0.0, 1e-12);
    EXPECT_NEAR(SteadyWindowDetector({}).detect(s).start, 0.75, 1e-12);

    for (auto& x : s) x.flowHeight = 0.01*std::pow(1.15, std::floor(x.time/0.25));   // growing
    EXPECT_FALSE(SteadyWindowDetector(footage).detect(s).found);
    SteadyWindowDetector::Options bad;
    bad.minimumIntervals = 1;
    EXPECT_THROW(SteadyWindowDetector{bad}, Error);
}

TEST(SteadyWindowDetector, maximumDurationCutsTheWindow)
{
    SteadyWindowDetector::Options o;
    o.maximumDuration = 1.0;
    auto w = SteadyWindowDetector(o).detect(rampThenPlateau(1.0, 0.0, 600, 4.0));
    ASSERT_TRUE(w.found);
    EXPECT_NEAR(w.end - w.start, 1.0, 1e-12);
}

TEST(SteadyWindowDetector, sampleOfAFrame)
{
    std::vector<VelocitySample> s;
    for (int i = 0; i < 100; ++i) s.push_back({0, 0, 1.0 + 0.01*i, (i % 2) ? 3.0 : 1.0, 0, 0, 1});
    auto x = SteadyWindowDetector::sampleOf(0.5, s, 1.0);
    EXPECT_DOUBLE_EQ(x.time, 0.5);
    EXPECT_NEAR(x.meanVelocity, 2.0, 1e-12);
    EXPECT_NEAR(x.velocityStd, 1.0, 1e-12);
    EXPECT_NEAR(x.flowHeight, 0.98, 1e-9);     // 99th of 100 heights 0 .. 0.99
}
