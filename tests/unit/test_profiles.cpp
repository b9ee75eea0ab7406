/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of src/profiles statistics: height binning at bin
    edges, weighted moments, eqs 1-2 (volume weighting, polydisperse), eqs 3-4
    (fluctuations about the bin's time mean, valid vectors only, NaN bins),
    solid fraction, transient maps.
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "profiles/CrossSlopeProfile.hpp"
#include "profiles/DemProfile.hpp"
#include "profiles/HeightBins.hpp"
#include "profiles/PivField.hpp"
#include "profiles/ProfileAccumulator.hpp"
#include "profiles/TransientProfiles.hpp"
#include "profiles/WeightedMoments.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace gf;

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double d43 = 8.754e-4;
constexpr double baseTop = 1.2e-3;

double sphereVolume(double d) { return pi*d*d*d/6.0; }

void addParticle(Frame& f, float type, double d, double x, double y, double z,
                 double vx, double vy, double vz)
{
    const std::size_t n = f.size();
    f.resize(n + 1);
    f.id[n] = float(n + 1);
    f.type[n] = type;
    f.d[n] = float(d);
    f.x[n] = float(x); f.y[n] = float(y); f.z[n] = float(z);
    f.vx[n] = float(vx); f.vy[n] = float(vy); f.vz[n] = float(vz);
}
} // namespace


TEST(HeightBins, edgesBelongToTheBinAbove)
{
    HeightBins bins(baseTop, d43, 10);
    EXPECT_EQ(bins.index(baseTop), 0);
    EXPECT_EQ(bins.index(baseTop - 1e-4*d43), -1);
    EXPECT_EQ(bins.index(baseTop + 3*d43), 3);
    EXPECT_EQ(bins.index(baseTop + 3*d43 - 1e-6*d43), 2);
    EXPECT_EQ(bins.index(baseTop + 3.5*d43), 3);
    EXPECT_EQ(bins.index(bins.top()), -1);
    EXPECT_EQ(bins.index(bins.top() - 1e-6*d43), 9);
    EXPECT_EQ(bins.index(NAN), -1);
    EXPECT_NEAR(bins.centre(2), baseTop + 2.5*d43, 1e-15);
    EXPECT_NEAR(bins.centreAboveBase(2), 2.5*d43, 1e-15);
}

TEST(HeightBins, computedEdgesLandInTheirBinHoweverTheyRound)
{
    HeightBins bins(baseTop, d43, 2000);
    for (int i = 0; i < 2000; ++i)
    {
        ASSERT_EQ(bins.index(bins.lower(i)), i) << "edge of bin " << i;
        ASSERT_EQ(bins.index(baseTop + i*d43), i);
    }
}

TEST(HeightBins, coveringIncludesTheTop)
{
    HeightBins b = HeightBins::covering(baseTop, d43, baseTop + 5*d43);
    EXPECT_EQ(b.size(), 6);       // the top lies on an edge: bin 5 is needed for it
    EXPECT_EQ(b.index(baseTop + 5*d43), 5);
    EXPECT_EQ(HeightBins::covering(baseTop, d43, baseTop + 4.2*d43).size(), 5);
    EXPECT_THROW(HeightBins::covering(baseTop, d43, baseTop - d43), Error);
    EXPECT_THROW(HeightBins(baseTop, 0.0, 3), Error);
    EXPECT_TRUE(b.compatible(HeightBins(baseTop + 1e-4*d43, d43, 3)));
    EXPECT_FALSE(b.compatible(HeightBins(baseTop, 1.01*d43, 6)));
}

TEST(WeightedMoments, weightedMeanAndPopulationVariance)
{
    WeightedMoments m;
    m.add(1, 1);
    m.add(2, 1);
    m.add(3, 2);
    m.add(100, 0);       // no weight: ignored
    m.add(NAN, 1);       // no value: ignored
    EXPECT_EQ(m.count(), 3u);
    EXPECT_DOUBLE_EQ(m.weight(), 4.0);
    EXPECT_NEAR(m.mean(), 2.25, 1e-14);
    EXPECT_NEAR(m.variance(), 0.6875, 1e-14);
    WeightedMoments empty;
    EXPECT_TRUE(std::isnan(empty.mean()));
    EXPECT_TRUE(std::isnan(empty.variance()));
}

TEST(WeightedMoments, mergeEqualsPooling)
{
    std::mt19937 rng(3);
    std::normal_distribution<double> v(1.5, 0.2);
    std::uniform_real_distribution<double> w(0.1, 8);
    WeightedMoments all, a, b;
    for (int i = 0; i < 500; ++i)
    {
        const double x = v(rng), wt = w(rng);
        all.add(x, wt);
        (i % 3 ? a : b).add(x, wt);
    }
    a.merge(b);
    EXPECT_NEAR(a.mean(), all.mean(), 1e-13);
    EXPECT_NEAR(a.variance(), all.variance(), 1e-13);
    EXPECT_EQ(a.count(), all.count());
}

TEST(ProfileAccumulator, eq1and2AreVolumeWeighted)
{
    // one bin, two particles d = 1 mm (vx 1) and 2 mm (vx 2, 8x the volume):
    // <vx> = 17/9, var = (1 (1 - 17/9)^2 + 8 (2 - 17/9)^2)/9 = 8/81 (unweighted: 1/4)
    HeightBins bins(0.0, 1.0, 1);
    ProfileAccumulator acc(bins);
    acc.add({0, 0, 0.5, 1.0, 0.0, 0.3, sphereVolume(1e-3)});
    acc.add({0, 0, 0.5, 2.0, 0.6, 0.3, sphereVolume(2e-3)});
    Profile p = acc.profile();
    EXPECT_NEAR(p.meanX[0], 17.0/9.0, 1e-12);
    EXPECT_NEAR(p.varX[0], 8.0/81.0, 1e-12);
    EXPECT_NEAR(p.varY[0], 8.0/81.0*0.36, 1e-12);
    EXPECT_NEAR(p.varZ[0], 0.0, 1e-15);
    EXPECT_NEAR(p.T2D[0], 0.5*8.0/81.0, 1e-12);
    EXPECT_NEAR(p.T3D[0], (8.0/81.0)*(1.0 + 0.36)/3.0, 1e-12);
}

TEST(DemProfile, polydisperseFramesMatchEq1Directly)
{
    // several frames of a polydisperse set; eq 1 and eq 2 by their definition
    HeightBins bins(baseTop, d43, 4);
    const double xLength = 8.75e-3, width = 8.75e-3;
    DemProfile slice(bins, 0.0, width, xLength);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> dDist(0.6e-3, 1.2e-3), pos(0, 1), vel(-0.3, 0.3);
    ProfileAccumulator pooled(bins);
    struct Obs { int bin; double V, v[3]; };
    std::vector<Obs> obs;
    for (int frame = 0; frame < 5; ++frame)
    {
        Frame f;
        for (int p = 0; p < 300; ++p)
        {
            const double d = dDist(rng), z = baseTop + pos(rng)*4*d43;
            const double v[3] = {1.0 + 200*(z - baseTop) + vel(rng), 0.3*vel(rng), vel(rng)};
            addParticle(f, 1, d, pos(rng)*xLength, pos(rng)*width, z, v[0], v[1], v[2]);
            obs.push_back({bins.index(double(f.z.back())), sphereVolume(f.d.back()),
                           {f.vx.back(), f.vy.back(), f.vz.back()}});
        }
        addParticle(f, 2, 1e-3, 0.001, 0.001, baseTop + d43, 9, 9, 9);   // frozen: no velocity
        pooled.merge(slice.accumulate(f));
    }
    Profile p = pooled.profile(slice.binVolume());
    for (int b = 0; b < bins.size(); ++b)
    {
        double sumV = 0, mean[3] = {0, 0, 0};
        for (const Obs& o : obs)
            if (o.bin == b) { sumV += o.V; for (int i = 0; i < 3; ++i) mean[i] += o.V*o.v[i]; }
        for (double& m : mean) m /= sumV;
        double ss[3] = {0, 0, 0};
        for (const Obs& o : obs)
            if (o.bin == b)
                for (int i = 0; i < 3; ++i) ss[i] += o.V*(o.v[i] - mean[i])*(o.v[i] - mean[i]);
        const double T3D = (ss[0] + ss[1] + ss[2])/sumV/3.0;
        const double T2D = (ss[0] + ss[2])/sumV/2.0;
        EXPECT_NEAR(p.meanX[b], mean[0], 1e-6);
        EXPECT_NEAR(p.T3D[b], T3D, 1e-9*T3D + 1e-12) << "bin " << b;
        EXPECT_NEAR(p.T2D[b], T2D, 1e-9*T2D + 1e-12) << "bin " << b;
        EXPECT_GT(p.T2D[b], p.T3D[b]);   // vy spread is small here
    }
    EXPECT_EQ(p.frames, 5);
}

TEST(DemProfile, sliceSelectsByCentreAndSkipsFrozenParticles)
{
    HeightBins bins(0.0, 1e-3, 3);
    DemProfile sv1(bins, 0.0, 2e-3, 1e-2);
    Frame f;
    addParticle(f, 1, 1e-3, 0, 0.5e-3, 0.5e-3, 1, 0, 0);
    addParticle(f, 1, 1e-3, 0, 1.9e-3, 0.5e-3, 3, 0, 0);
    addParticle(f, 1, 1e-3, 0, 2.1e-3, 0.5e-3, 50, 0, 0);   // outside the slice
    addParticle(f, 2, 1e-3, 0, 1.0e-3, 0.5e-3, 0, 0, 0);    // frozen base: volume only
    Profile p = sv1.accumulate(f).profile(sv1.binVolume());
    EXPECT_EQ(p.samples[0], 2);
    EXPECT_NEAR(p.meanX[0], 2.0, 1e-12);
    EXPECT_NEAR(p.varX[0], 1.0, 1e-12);
    EXPECT_TRUE(std::isnan(p.meanX[1]));     // empty bin: NaN, never zero
    EXPECT_TRUE(std::isnan(p.T2D[2]));
    // three whole 1 mm spheres in [0, 1 mm] (the one outside the slice does not count)
    EXPECT_NEAR(p.solidFraction[0], 3*sphereVolume(1e-3)/(1e-2*2e-3*1e-3), 1e-6);   // float d
    EXPECT_NEAR(p.solidFraction[1], 0.0, 1e-12);
}

TEST(DemProfile, sphereSlabVolumeAndLatticeSolidFraction)
{
    const double r = 0.5e-3;
    EXPECT_NEAR(DemProfile::sphereSlabVolume(0, r, -1, 1), 4.0/3.0*pi*r*r*r, 1e-20);
    EXPECT_NEAR(DemProfile::sphereSlabVolume(0, r, 0, 1), 2.0/3.0*pi*r*r*r, 1e-20);
    const double a = 0.3e-3;   // cap of height a: pi a^2 (3r - a)/3
    EXPECT_NEAR(DemProfile::sphereSlabVolume(0, r, r - a, r), pi*a*a*(3*r - a)/3, 1e-20);

    // simple cubic packing of 1 mm spheres at 1 mm spacing: solid fraction pi/6 in every
    // bin, even with bin edges through the sphere centres
    const double d = 1e-3;
    HeightBins bins(0.0, d, 4);
    DemProfile all(bins, 0.0, 10*d, 10*d);
    Frame f;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            for (int k = 0; k < 6; ++k)
                addParticle(f, 1, d, (i + 0.5)*d, (j + 0.5)*d, k*d, 0, 0, 0);
    Profile p = all.accumulate(f).profile(all.binVolume());
    for (int b = 0; b < 4; ++b)
    {
        EXPECT_NEAR(p.solidFraction[b], pi/6, 1e-5) << "bin " << b;
    }
}

TEST(PivProfile, eq4FluctuationsAreAboutTheTimeMeanOfTheBin)
{
    // every vector of frame 1 has u = 1, of frame 2 u = 3: no spread within a frame,
    // but about the time mean 2 the fluctuation is +-1, so T_PIV = 1/2 <u'^2 + w'^2> = 0.5
    HeightBins bins(0.0, 1.0, 2);
    ProfileAccumulator acc(bins);
    for (double uFrame : {1.0, 3.0})
    {
        PivField f;
        f.nx = 4; f.nz = 2; f.x0 = 0.5; f.z0 = 0.5; f.dx = 1; f.dz = 1;
        f.u.assign(8, float(uFrame));
        f.w.assign(8, 0.0f);
        f.flag.assign(8, 0.0f);
        for (int i = 0; i < 4; ++i)
        {
            f.flag[4 + i] = (i == 0) ? 1.0f : 2.0f;    // top row: interpolated or masked
            f.u[4 + i] = 100.0f;
        }
        for (const auto& s : f.validSamples())
        {
            acc.add(s);
        }
        acc.addFrame();
    }
    Profile p = acc.profile();
    EXPECT_EQ(p.samples[0], 8);
    EXPECT_NEAR(p.meanX[0], 2.0, 1e-12);
    EXPECT_NEAR(p.varX[0], 1.0, 1e-12);
    EXPECT_NEAR(p.T2D[0], 0.5, 1e-12);
    EXPECT_EQ(p.samples[1], 0);
    EXPECT_TRUE(std::isnan(p.T2D[1]));      // no valid vectors: NaN, never zero
    EXPECT_TRUE(std::isnan(p.meanX[1]));
}

TEST(PivProfile, eq3IsHalfTheSumOfBothVariances)
{
    HeightBins bins(0.0, 1.0, 1);
    ProfileAccumulator acc(bins);
    const double u[4] = {1, 2, 3, 4}, w[4] = {0, 0, 1, -1};
    for (int i = 0; i < 4; ++i) acc.add({0, 0, 0.5, u[i], 0, w[i], 1.0});
    Profile p = acc.profile();
    EXPECT_NEAR(p.T2D[0], 0.5*(1.25 + 0.5), 1e-12);
}

TEST(PivField, validSamplesSkipNonFiniteAndSelectColumn)
{
    PivField f;
    f.nx = 3; f.nz = 1; f.x0 = 0; f.z0 = 2; f.dx = 1; f.dz = 1;
    f.u = {1, NAN, 3};
    f.w = {0, 0, 0};
    f.flag = {0, 0, 0};
    EXPECT_EQ(f.validSamples().size(), 2u);
    auto s = f.validSamples(1.5, 5);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_DOUBLE_EQ(s[0].vx, 3);
    EXPECT_DOUBLE_EQ(s[0].z, 2);
}

TEST(TransientProfiles, columnMeanAndRegionSpatialVariance)
{
    HeightBins bins(0.0, 1.0, 2);
    TransientProfiles maps(bins, 0.0, 23.0, 10.0);
    // bin 0: u = 1 inside the region (|x| <= 5), u = 10 in the column outside it
    std::vector<VelocitySample> s;
    for (double x : {-4.0, -2.0, 2.0, 4.0}) s.push_back({x, 0, 0.5, (x < 0 ? 0.0 : 2.0), 0, 0, 1});
    for (double x : {-11.0, 11.0}) s.push_back({x, 0, 0.5, 10.0, 0, 0, 1});
    s.push_back({30.0, 0, 0.5, 1000.0, 0, 0, 1});           // outside the column
    maps.addFrame(0.1, s);
    maps.addFrame(0.2, {{0, 0, 0.5, 5, 0, 0, 1}});
    ASSERT_EQ(maps.times().size(), 2u);
    EXPECT_NEAR(maps.meanX()[0][0], (0 + 0 + 2 + 2 + 10 + 10)/6.0, 1e-12);
    EXPECT_NEAR(maps.temperature()[0][0], 0.5*1.0, 1e-12);    // var of {0,0,2,2} is 1
    EXPECT_EQ(maps.columnSamples()[0][0], 6);
    EXPECT_TRUE(std::isnan(maps.temperature()[0][1]));
    EXPECT_NEAR(maps.temperature()[1][0], 0.0, 1e-15);         // one sample: no spread
    EXPECT_THROW(TransientProfiles(bins, 0, 0, 1), Error);
}


TEST(CrossSlopeProfile, surfaceGrainsOnlyVolumeWeightedAndFoldedOntoEachWall)
{
    // a 6-bin chute 0..6 mm; grains at the surface (within 2 mm of the 10 mm flow height)
    // move at u(y) = 1 + y[mm]/10 (larger grains faster by 0.5 in bin 0); grains deeper
    // down and base grains must not count
    const double yLow = 0.0, yHigh = 6e-3, layer = 2e-3, flowHeight = 10e-3;
    CrossSlopeProfile c(yLow, yHigh, 1e-3, layer, baseTop);
    ASSERT_EQ(c.bins(), 6);
    const DemProfile wholeWidth(HeightBins(baseTop, d43, 20), yLow, yHigh, 8.75e-3);
    for (int frame = 0; frame < 3; ++frame)
    {
        Frame f;
        f.time = 0.1*frame;
        for (int k = 0; k < 6; ++k)
        {
            const double y = (k + 0.5)*1e-3, u = 1.0 + 100.0*y;
            addParticle(f, 1, 1e-3, 0.001, y, baseTop + flowHeight - 1e-3, u, 0, 0);
            addParticle(f, 1, 1e-3, 0.001, y, baseTop + flowHeight - 3e-3, 50, 0, 0);   // too deep
            addParticle(f, 2, 1e-3, 0.001, y, baseTop + flowHeight - 0.5e-3, 70, 0, 0); // base type
        }
        // bin 0: a grain of twice the diameter (8x the volume) at u + 0.5
        addParticle(f, 1, 2e-3, 0.002, 0.2e-3, baseTop + flowHeight - 0.5e-3, 1.05 + 0.5, 0, 0);
        addParticle(f, 1, 1e-3, 0.002, 7e-3, baseTop + flowHeight, 90, 0, 0);         // outside y
        // a frame without a height is skipped
        c.addFrame(f.time, wholeWidth.samples(f), frame == 2 ? std::nan("") : flowHeight);
    }
    const CrossSlopeProfile::Table all = c.pooled(-1.0, 1.0);
    EXPECT_EQ(all.frames, 2);
    ASSERT_EQ(all.y.size(), 6u);
    EXPECT_NEAR(all.u[0], (1.05 + 8.0*1.55)/9.0, 1e-6);
    for (int k = 1; k < 6; ++k) EXPECT_NEAR(all.u[k], 1.0 + 0.1*(k + 0.5), 1e-6) << "bin " << k;
    EXPECT_NEAR(all.y[5], 5.5e-3, 1e-12);
    EXPECT_NEAR(all.volume[3], sphereVolume(1e-3), 1e-15);   // one grain per frame
    // only the first frame in [0, 0.05]
    EXPECT_EQ(c.pooled(0.0, 0.05).frames, 1);

    const auto low = CrossSlopeProfile::half(all, true), high = CrossSlopeProfile::half(all, false);
    ASSERT_EQ(low.y.size(), 3u);
    ASSERT_EQ(high.y.size(), 3u);
    for (int k = 0; k < 3; ++k)
    {
        EXPECT_NEAR(low.y[k], (k + 0.5)*1e-3, 1e-12);
        EXPECT_NEAR(high.y[k], (k + 0.5)*1e-3, 1e-12);
        EXPECT_DOUBLE_EQ(high.u[k], all.u[5 - k]);
        EXPECT_DOUBLE_EQ(low.u[k], all.u[k]);
    }
    // an odd number of bins: the central one belongs to neither half
    CrossSlopeProfile odd(0.0, 5e-3, 1e-3, layer, baseTop);
    Frame f;
    addParticle(f, 1, 1e-3, 0.001, 2.5e-3, baseTop + flowHeight, 1, 0, 0);
    odd.addFrame(f.time, DemProfile(HeightBins(baseTop, d43, 20), 0.0, 5e-3, 8.75e-3).samples(f), flowHeight);
    EXPECT_EQ(CrossSlopeProfile::half(odd.pooled(-1, 1), true).y.size(), 2u);
    EXPECT_THROW(CrossSlopeProfile(0.0, 0.0, 1e-3, layer, baseTop), Error);
    EXPECT_THROW(CrossSlopeProfile(0.0, 1e-3, 1e-3, 0.0, baseTop), Error);
}
