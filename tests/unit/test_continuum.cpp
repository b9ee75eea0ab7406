/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of src/continuum: the μ(I) law and its inverse, the
    analytic Bagnold solution of constant-φ μ(I) flow down an incline
    without walls (GDR MiDi 2004; Jop et al. 2006), no flow below
    tan θ = μ_s, no steady flow at tan θ >= μ_2, the sidewall-friction
    profile of Jop et al. 2005, the rolling-resistance and dilatancy
    proxies, the temperature closure, bins, and muIProperties reading.
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "continuum/MuIChuteSolver.hpp"
#include "continuum/MuIProperties.hpp"
#include "continuum/MuIRheology.hpp"
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

using namespace gf;

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double d = 8.754e-4;

MuIProperties beads(double slopeDeg = 25.0)
{
    MuIProperties p;
    p.slope = slopeDeg*pi/180.0;
    p.particleDiameter = d;
    p.flowHeight = 20*d;
    p.muS = 0.38;                // Jop et al. 2006, glass beads
    p.mu2 = 0.64;
    p.I0 = 0.279;
    return p;
}

//- Bagnold profile of constant-φ μ(I) flow without walls
double bagnoldVelocity(const MuIProperties& p, double z)
{
    const double mu = std::tan(p.slope);
    const double I = p.I0*(mu - p.muS)/(p.mu2 - mu);
    const double h = p.flowHeight;
    return 2.0/3.0*I/p.particleDiameter*std::sqrt(p.solidFraction*p.gravity*std::cos(p.slope))
         *(std::pow(h, 1.5) - std::pow(h - z, 1.5));
}
} // namespace


TEST(MuIRheology, FrictionAndInverse)
{
    const MuIRheology law(0.38, 0.64, 0.279);
    EXPECT_DOUBLE_EQ(law.friction(0.0), 0.38);
    EXPECT_NEAR(law.friction(0.279), 0.5*(0.38 + 0.64), 1e-12);
    for (double I : {1e-3, 0.05, 0.3, 2.0})
    {
        EXPECT_NEAR(law.inertialNumber(law.friction(I)), I, 1e-12*std::max(1.0, I));
    }
    EXPECT_EQ(law.inertialNumber(0.30), 0.0);
    EXPECT_THROW(law.inertialNumber(0.64), Error);
    EXPECT_THROW(MuIRheology(0.5, 0.4, 0.3), Error);
}


TEST(MuIChuteSolver, BagnoldSolutionWithoutWalls)
{
    const MuIProperties p = beads(25.0);
    const auto start = std::chrono::steady_clock::now();
    const MuIChuteSolution s = MuIChuteSolver().solve(p);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 0.05);

    EXPECT_NEAR(s.flowHeight, p.flowHeight, 1e-12);
    const double us = bagnoldVelocity(p, p.flowHeight);
    ASSERT_GT(us, 0.1);
    EXPECT_NEAR(s.surfaceVelocity, us, 0.01*us);
    for (std::size_t i = 0; i < s.z.size(); i += 37)
    {
        EXPECT_NEAR(s.u[i], bagnoldVelocity(p, s.z[i]), 0.01*std::max(bagnoldVelocity(p, s.z[i]), 0.05*us))
            << "z = " << s.z[i];
    }
    // bin averages against the analytic mean over each 1 d bin
    ASSERT_EQ(s.binZ.size(), 20u);
    for (std::size_t k = 0; k < s.binZ.size(); ++k)
    {
        EXPECT_NEAR(s.binZ[k], (k + 0.5)*d, 1e-15);
        double mean = 0.0;
        for (int j = 0; j < 1000; ++j) mean += bagnoldVelocity(p, (k + (j + 0.5)/1000.0)*d)/1000.0;
        EXPECT_NEAR(s.binU[k], mean, 0.01*mean) << "bin " << k;
    }
    // T = k_T (γ̇ d)^2/(1 - e^2) at the base, γ̇ = I sqrt(φ g cos θ h)/d
    const double mu = std::tan(p.slope);
    const double I = p.I0*(mu - p.muS)/(p.mu2 - mu);
    const double gd = I*std::sqrt(p.solidFraction*p.gravity*std::cos(p.slope)*p.flowHeight);
    EXPECT_NEAR(s.T.front(), 0.1*gd*gd/(1.0 - 0.36), 1e-9*gd*gd);
    EXPECT_NEAR(s.T.back(), 0.0, 1e-20);
}


TEST(MuIChuteSolver, NoFlowBelowStaticFriction)
{
    MuIProperties p = beads(std::atan(0.38)*180.0/pi - 0.1);
    const MuIChuteSolution s = MuIChuteSolver().solve(p);
    EXPECT_EQ(s.surfaceVelocity, 0.0);
    for (double T : s.binT) EXPECT_EQ(T, 0.0);
    EXPECT_NEAR(s.flowHeight, p.flowHeight, 1e-12);
    // just above yield the flow starts
    p.slope = std::atan(0.385);
    EXPECT_GT(MuIChuteSolver().solve(p).surfaceVelocity, 0.0);
}


TEST(MuIChuteSolver, NoSteadyFlowAboveMu2)
{
    MuIProperties p = beads(std::atan(0.64)*180.0/pi + 0.5);
    try
    {
        MuIChuteSolver().solve(p);
        FAIL() << "expected no steady flow";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("no steady mu(I) flow"), std::string::npos) << e.what();
    }
}


TEST(MuIChuteSolver, SidewallFrictionSlowsAndLocalisesTheFlow)
{
    MuIProperties p = beads(25.0);
    p.channelWidth = 10*d;
    double previous = MuIChuteSolver().solve(p).surfaceVelocity;
    for (double muW : {0.01, 0.02, 0.04})
    {
        p.wallFriction = muW;
        const MuIChuteSolution s = MuIChuteSolver().solve(p);
        EXPECT_LT(s.surfaceVelocity, 0.97*previous) << "muW " << muW;
        previous = s.surfaceVelocity;
        // Jop et al. 2005: μ(I(z)) = tan θ - μ_w (h - z)/W at constant φ
        const MuIRheology law(p.muS, p.mu2, p.I0);
        for (std::size_t i = 0; i < s.z.size(); i += 50)
        {
            const double muEff = std::tan(p.slope) - muW*(s.flowHeight - s.z[i])/p.channelWidth;
            EXPECT_NEAR(s.inertialNumber[i], law.inertialNumber(muEff), 1e-6);
        }
    }
    // 0.04·20 d/10 d = 0.08 ≈ tan θ - μ_s: the base has (almost) stopped
    EXPECT_LT(MuIChuteSolver().solve(p).binU[0], 0.02*previous);
}


TEST(MuIChuteSolver, RollingResistanceAndDilatancy)
{
    MuIProperties p = beads(25.0);
    const MuIChuteSolution base = MuIChuteSolver().solve(p);

    p.rollingResistance = 0.02;
    const MuIChuteSolution rolling = MuIChuteSolver().solve(p);
    EXPECT_LT(rolling.surfaceVelocity, 0.9*base.surfaceVelocity);
    // looser packing, same holdup: h grows by φ/(φ - κ μ_r)
    EXPECT_NEAR(rolling.flowHeight, p.flowHeight*0.6/(0.6 - 1.0*0.02), 1e-9);

    p.rollingResistance = 0.0;
    p.dilatancy = 0.3;
    const MuIChuteSolution dilated = MuIChuteSolver().solve(p);
    EXPECT_GT(dilated.flowHeight, p.flowHeight);
    // the holdup the solution reports (what muIChuteFoam writes) is the fixed one
    EXPECT_NEAR(dilated.holdup, 0.6*p.flowHeight, 1e-9*p.flowHeight);
    EXPECT_NEAR(base.holdup, 0.6*p.flowHeight, 1e-9*p.flowHeight);
    // the solid fraction per bin: φ = 0.6 - a I with I constant along depth without walls,
    // so every bin holds the same φ, below 0.6 by a·I_θ (Bagnold)
    ASSERT_EQ(dilated.binPhi.size(), dilated.binZ.size());
    const double tanTheta = std::tan(p.slope);
    const double iTheta = p.I0*(tanTheta - p.muS)/(p.mu2 - tanTheta);
    for (double phi : dilated.binPhi) EXPECT_NEAR(phi, 0.6 - 0.3*iTheta, 1e-3);

    // restitution and PIV loss scale T only
    p.dilatancy = 0.0;
    p.restitution = 0.8;
    p.pivTemperatureLoss = 0.25;
    const MuIChuteSolution scaled = MuIChuteSolver().solve(p);
    EXPECT_NEAR(scaled.surfaceVelocity, base.surfaceVelocity, 1e-12);
    EXPECT_NEAR(scaled.binT[3], base.binT[3]*(1 - 0.36)/(1 - 0.64)*0.75, 1e-9*base.binT[3]);

    // PIV's noise floor adds f g d to every bin's T and changes nothing else
    p.restitution = 0.6;
    p.pivTemperatureLoss = 0.0;
    p.pivNoiseFloor = 0.004;
    const MuIChuteSolution floored = MuIChuteSolver().solve(p);
    EXPECT_NEAR(floored.surfaceVelocity, base.surfaceVelocity, 1e-12);
    ASSERT_EQ(floored.binT.size(), base.binT.size());
    for (std::size_t k = 0; k < base.binT.size(); ++k)
    {
        EXPECT_NEAR(floored.binT[k], base.binT[k] + 0.004*p.gravity*p.particleDiameter, 1e-9*base.binT[k]) << k;
        EXPECT_NEAR(floored.binPhi[k], base.binPhi[k], 1e-12) << k;
    }
    p.pivNoiseFloor = -0.001;
    EXPECT_THROW(p.check(), Error);
}


TEST(MuIProperties, ReadWithUnitsAndKeywords)
{
    const Dictionary dict = Dictionary::parse(
        "slope 25 [deg]; particleDiameter 0.8754 [mm]; flowHeight 12 [d43];\n"
        "muS 0.38; mu2 0.64; I0 0.279; wallFriction 0.1; channelWidth 10 [d43];\n",
        "constant/muIProperties");
    const MuIProperties p = MuIProperties::read(dict);
    EXPECT_NEAR(p.slope, 25*pi/180, 1e-12);
    EXPECT_NEAR(p.flowHeight, 12*d, 1e-12);
    EXPECT_NEAR(p.channelWidth, 10*d, 1e-12);
    // an unknown keyword is an error at its line, with the nearest valid one
    try
    {
        MuIProperties::read(Dictionary::parse("slope 25 [deg]; particleDiameter 1 [mm];\nflowHieght 12 [d43];",
                                              "constant/muIProperties"));
        FAIL() << "flowHieght was accepted";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("line 2: unknown keyword 'flowHieght' in dictionary "
                                             "'muIProperties' (did you mean 'flowHeight'?)"), std::string::npos)
            << e.what();
    }

    MuIProperties q = p;
    q.set("muS", 0.4);
    EXPECT_EQ(q.get("muS"), 0.4);
    try
    {
        q.get("muSS");
        FAIL();
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("valid keywords: I0 channelWidth density"),
                  std::string::npos) << e.what();
    }
    const Dictionary walls = Dictionary::parse(
        "slope 25 [deg]; particleDiameter 1 [mm]; flowHeight 12 [d43]; muS 0.38; mu2 0.64;"
        " I0 0.279; wallFriction 0.1;", "constant/muIProperties");
    EXPECT_THROW(MuIProperties::read(walls), Error);
}


TEST(MuIProperties, AValueOutOfRangeIsReportedAtItsLine)
{
    // the range errors named the file only ("at line 0"); now each at its own line, with its range
    // (Dictionary::requireRange), the first in the order of docs/dictionaries.md
    const Dictionary dict = Dictionary::parse(
        "slope 25 [deg]; particleDiameter 0.8754 [mm]; flowHeight 12 [d43];\n"
        "muS 0.38; mu2 0.64; I0 0.279;\nrestitution 1.5;\ndilatancy -1;\n", "constant/muIProperties");
    try
    {
        MuIProperties::read(dict);
        FAIL() << "restitution 1.5 was accepted";
    }
    catch (const Error& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("muIProperties at line 4"), std::string::npos) << what;
        EXPECT_NE(what.find("'dilatancy' = -1 is outside [0, 10]"), std::string::npos) << what;
    }
    const Dictionary restitution = Dictionary::parse(
        "slope 25 [deg]; particleDiameter 0.8754 [mm]; flowHeight 12 [d43];\n"
        "muS 0.38; mu2 0.64; I0 0.279;\nrestitution 1.5;\n", "constant/muIProperties");
    test::expectErrorMatching([&] { MuIProperties::read(restitution); },
                              "muIProperties at line 3: .*'restitution' = 1.5 is outside \\[0, 1\\)");
    const Dictionary slope = Dictionary::parse(
        "slope 90 [deg]; particleDiameter 0.8754 [mm]; flowHeight 12 [d43]; muS 0.38; mu2 0.64; I0 0.279;",
        "constant/muIProperties");
    test::expectErrorMatching([&] { MuIProperties::read(slope); }, "'slope' = 90 deg is outside \\(0, 90\\) deg");
}
