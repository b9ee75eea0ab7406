/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of each step of the PIV chain: window grid, FFT
    correlation (integer circular shift exact, linear mode), peak finding with
    border rejection and peak ratio, sub-pixel fits, normalised median test,
    global std and peak-ratio filters, replacement, predictor and deformation.
\*---------------------------------------------------------------------------*/
#include "piv/CorrelationPeak.hpp"
#include "piv/DisplacementPredictor.hpp"
#include "piv/FftCorrelator.hpp"
#include "piv/GlobalStdFilter.hpp"
#include "piv/ImageDeformer.hpp"
#include "piv/NormalisedMedianTest.hpp"
#include "piv/OutlierReplacement.hpp"
#include "piv/PeakRatioFilter.hpp"
#include "piv/SubPixelFit.hpp"
#include "piv/SyntheticImages.hpp"
#include "piv/WindowExtractor.hpp"
#include "piv/WindowGrid.hpp"
#include "caseDict/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace gf;

namespace
{

std::vector<float> randomWindow(int W, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<float> w(W * W);
    for (float& v : w) v = u(rng);
    float mean = 0;
    for (float v : w) mean += v;
    mean /= w.size();
    for (float& v : w) v -= mean;
    return w;
}

// b(x) = a(x - s), periodically
std::vector<float> circularShift(const std::vector<float>& a, int W, int sx, int sy)
{
    std::vector<float> b(W * W);
    for (int y = 0; y < W; ++y)
        for (int x = 0; x < W; ++x)
            b[y * W + x] = a[((y - sy + W) % W) * W + (x - sx + W) % W];
    return b;
}

// A 2D Gaussian peak sampled on a plane, centred at (P/2 + cx, P/2 + cy)
std::vector<float> gaussianPlane(int P, double cx, double cy, double sigma, double base = 0.0)
{
    std::vector<float> plane(P * P);
    for (int y = 0; y < P; ++y)
        for (int x = 0; x < P; ++x)
        {
            const double dx = x - (P / 2 + cx), dy = y - (P / 2 + cy);
            plane[y * P + x] = base + std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
        }
    return plane;
}

VectorField uniformField(int nx, int ny, double u, double v)
{
    WindowGrid g;
    g.windowSize = 16; g.step = 8; g.nx = nx; g.ny = ny;
    VectorField f(g);
    for (std::size_t k = 0; k < f.size(); ++k) { f.u[k] = u; f.v[k] = v; f.peakRatio[k] = 3; }
    return f;
}

} // namespace

TEST(PivWindowGrid, CountsCentresAndErrors)
{
    const WindowGrid g = WindowGrid::make(100, 60, 32, 0.5);
    EXPECT_EQ(g.step, 16);
    EXPECT_EQ(g.nx, 5);           // (100 - 32)/16 + 1
    EXPECT_EQ(g.ny, 2);
    EXPECT_EQ(g.originX, 2);      // (100 - 96)/2: grid centred
    EXPECT_DOUBLE_EQ(g.centreX(0), 2 + 15.5);
    EXPECT_THROW(WindowGrid::make(100, 60, 64, 0.5), Error);   // larger than the image
    EXPECT_THROW(WindowGrid::make(100, 60, 16, 1.0), Error);
}

TEST(PivCorrelator, IntegerCircularShiftIsExact)
{
    for (int W : {8, 16, 32})
    {
        FftCorrelator corr(W);
        const auto a = randomWindow(W, 7 + W);
        for (auto [sx, sy] : std::vector<std::pair<int, int>>{{3, -2}, {-1, 1}, {0, 0}, {W / 2 - 1, -(W / 2 - 1)}})
        {
            const auto b = circularShift(a, W, sx, sy);
            std::vector<float> plane(W * W);
            corr.correlate(a.data(), b.data(), plane.data());
            const CorrelationPeak p = CorrelationPeak::find(plane.data(), W);
            EXPECT_EQ(p.ix - W / 2, sx) << "W " << W;
            EXPECT_EQ(p.iy - W / 2, sy) << "W " << W;
            double ss = 0;
            for (float v : a) ss += v * v;
            // circular correlation of a window with its own shift: the peak is the energy
            EXPECT_NEAR(p.value, ss, 1e-4 * ss);
        }
    }
}

TEST(PivCorrelator, RawWindowsInPlaceMatchMeanRemovedWindows)
{
    // correlateRaw removes the means in the spectrum and takes the energies
    // from Parseval: the same plane and sums of squares as explicit removal
    const int W = 16, stride = 40;
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0.2f, 1.0f);
    std::vector<float> imgA(stride * W), imgB(stride * W);
    for (auto& v : imgA) v = u(rng);
    for (auto& v : imgB) v = u(rng);
    for (auto mode : {FftCorrelator::Mode::circular, FftCorrelator::Mode::linear})
    {
        FftCorrelator corr(W, mode);
        const int P = corr.planeSize();
        std::vector<float> a(W * W), b(W * W);
        double ma = 0, mb = 0;
        for (int y = 0; y < W; ++y)
            for (int x = 0; x < W; ++x) { a[y * W + x] = imgA[y * stride + 5 + x]; b[y * W + x] = imgB[y * stride + 5 + x]; }
        for (int k = 0; k < W * W; ++k) { ma += a[k]; mb += b[k]; }
        ma /= W * W; mb /= W * W;
        double ea = 0, eb = 0;
        for (int k = 0; k < W * W; ++k) { a[k] -= ma; b[k] -= mb; ea += a[k] * a[k]; eb += b[k] * b[k]; }
        std::vector<float> p1(P * P), p2(P * P);
        corr.correlate(a.data(), b.data(), p1.data());
        const FftCorrelator::Energies e = corr.correlateRaw(imgA.data() + 5, stride, imgB.data() + 5, stride, p2.data());
        EXPECT_NEAR(e.meanA, ma, 1e-6);
        EXPECT_NEAR(e.meanB, mb, 1e-6);
        EXPECT_NEAR(e.energyA, ea, 1e-4 * ea);
        EXPECT_NEAR(e.energyB, eb, 1e-4 * eb);
        for (int k = 0; k < P * P; ++k) ASSERT_NEAR(p1[k], p2[k], 1e-4) << "cell " << k;
    }
}

TEST(PivCorrelator, InPlaceAndDirectPlanesMatchTheTransformsOfCopies)
{
    // correlateRaw transforms windows in place (aligned ones, a plan for the
    // image's row length) or copies them, and computes the 8 px circular
    // correlation directly: all the same plane as the transforms of
    // mean-removed copies, within float rounding
    const int stride = 72;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.2f, 1.0f);
    for (int W : {8, 16, 32})
    {
        std::vector<float> imgA(stride * W), imgB(stride * W);
        for (auto& v : imgA) v = u(rng);
        for (auto& v : imgB) v = u(rng);
        const FftCorrelator reference(W, FftCorrelator::Mode::circular, false);
        const FftCorrelator corr(W);
        for (int x0 : {4, 5, 36})
        {
            std::vector<float> a(W * W), b(W * W);
            for (int y = 0; y < W; ++y)
                for (int x = 0; x < W; ++x)
                {
                    a[y * W + x] = imgA[y * stride + x0 + x];
                    b[y * W + x] = imgB[y * stride + x0 + x];
                }
            double ma = 0, mb = 0;
            for (int k = 0; k < W * W; ++k) { ma += a[k]; mb += b[k]; }
            ma /= W * W; mb /= W * W;
            double ea = 0, eb = 0;
            for (int k = 0; k < W * W; ++k) { a[k] -= ma; b[k] -= mb; ea += a[k] * a[k]; eb += b[k] * b[k]; }
            std::vector<float> p1(W * W), p2(W * W), p3(W * W);
            reference.correlate(a.data(), b.data(), p1.data());
            const FftCorrelator::Energies e =
                corr.correlateRaw(imgA.data() + x0, stride, imgB.data() + x0, stride, p2.data());
            corr.correlate(a.data(), b.data(), p3.data());
            EXPECT_NEAR(e.meanA, ma, 1e-6);
            EXPECT_NEAR(e.meanB, mb, 1e-6);
            EXPECT_NEAR(e.energyA, ea, 1e-4 * ea);
            EXPECT_NEAR(e.energyB, eb, 1e-4 * eb);
            for (int k = 0; k < W * W; ++k)
            {
                ASSERT_NEAR(p1[k], p2[k], 1e-4) << "W " << W << " x0 " << x0 << " cell " << k;
                ASSERT_NEAR(p1[k], p3[k], 1e-4) << "W " << W << " x0 " << x0 << " cell " << k;
            }
        }
    }
}

TEST(PivCorrelator, PairsOfWindowsMatchTwoSingleCorrelations)
{
    // correlateRawPair packs a + i b of each window into one complex transform
    // and the two products into one inverse: the planes, means and energies of
    // two correlateRaw calls within float rounding, for power-of-2 and other
    // even sizes (the d43 rule gives 88, 44, 22 and 10 px: the AVX2 path for
    // multiples of 4, 12 and 44 with a tail of four, the plain one for 10 and 22); a flat window paired with
    // a textured one keeps an energy of round-off (the texture test then
    // rejects it), not a share of its neighbour's
    const int stride = 100;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.2f, 1.0f);
    for (int W : {10, 12, 16, 22, 32, 44, 64})
    {
        std::vector<float> imgA(stride * W), imgB(stride * W);
        for (auto& v : imgA) v = u(rng);
        for (auto& v : imgB) v = u(rng);
        // the second window of A flat
        for (int y = 0; y < W; ++y)
            for (int x = 0; x < W; ++x) imgA[y * stride + 33 + x] = 0.5f;
        const FftCorrelator corr(W);
        ASSERT_TRUE(corr.pairs());
        const int P = corr.planeSize();
        std::vector<float> r0(P * P), r1(P * P), p0(P * P), p1(P * P);
        const FftCorrelator::Energies s0 = corr.correlateRaw(imgA.data() + 3, stride, imgB.data() + 3, stride, r0.data());
        const FftCorrelator::Energies s1 = corr.correlateRaw(imgA.data() + 33, stride, imgB.data() + 33, stride, r1.data());
        FftCorrelator::Energies e0, e1;
        corr.correlateRawPair
        (
            imgA.data() + 3, imgB.data() + 3, imgA.data() + 33, imgB.data() + 33, stride,
            p0.data(), p1.data(), e0, e1
        );
        EXPECT_NEAR(e0.meanA, s0.meanA, 1e-6);
        EXPECT_NEAR(e0.meanB, s0.meanB, 1e-6);
        EXPECT_NEAR(e1.meanA, 0.5, 1e-6);
        EXPECT_NEAR(e1.meanB, s1.meanB, 1e-6);
        EXPECT_NEAR(e0.energyA, s0.energyA, 1e-4 * s0.energyA);
        EXPECT_NEAR(e0.energyB, s0.energyB, 1e-4 * s0.energyB);
        EXPECT_NEAR(e1.energyB, s1.energyB, 1e-4 * s1.energyB);
        EXPECT_LT(e1.energyA, 1e-9 * e1.energyB) << "W " << W;
        for (int k = 0; k < P * P; ++k)
        {
            ASSERT_NEAR(p0[k], r0[k], 1e-4) << "W " << W << " cell " << k;
            ASSERT_NEAR(p1[k], 0.0f, 1e-4) << "W " << W << " cell " << k;
        }
    }
    EXPECT_FALSE(FftCorrelator(16, FftCorrelator::Mode::linear).pairs());
}

TEST(PivCorrelator, LinearModeIsZeroPaddedAndFindsShift)
{
    const int W = 16;
    FftCorrelator corr(W, FftCorrelator::Mode::linear);
    EXPECT_EQ(corr.planeSize(), 32);
    // a localised blob, shifted without wrap-around
    std::vector<float> a(W * W, 0.0f), b(W * W, 0.0f);
    for (int y = 4; y < 8; ++y) for (int x = 5; x < 9; ++x) a[y * W + x] = 1.0f;
    for (int y = 4; y < 8; ++y) for (int x = 5; x < 9; ++x) b[(y + 3) * W + (x - 4)] = 1.0f;
    std::vector<float> plane(32 * 32);
    corr.correlate(a.data(), b.data(), plane.data());
    const CorrelationPeak p = CorrelationPeak::find(plane.data(), 32);
    EXPECT_EQ(p.ix - 16, -4);
    EXPECT_EQ(p.iy - 16, 3);
    EXPECT_NEAR(p.value, 16.0, 1e-4);
    EXPECT_EQ(FftCorrelator::modeFromName("linear"), FftCorrelator::Mode::linear);
    EXPECT_THROW(FftCorrelator::modeFromName("phase"), Error);
    EXPECT_THROW(FftCorrelator(15), Error);
}

TEST(PivPeak, BorderPeakIsRejectedAndRatioMeasured)
{
    const int P = 16;
    auto plane = gaussianPlane(P, 2, 1, 1.0);
    // a second peak of height 0.5 far away
    plane[2 * P + 2] = 0.5f;
    CorrelationPeak p = CorrelationPeak::find(plane.data(), P);
    EXPECT_FALSE(p.onBorder);
    EXPECT_EQ(p.ix, P / 2 + 2);
    EXPECT_NEAR(p.peakRatio(), (1.0 - p.minValue) / (0.5 - p.minValue), 1e-6);
    auto edge = gaussianPlane(P, -P / 2, 0, 1.0);   // peak at column 0
    EXPECT_TRUE(CorrelationPeak::find(edge.data(), P).onBorder);
}

TEST(PivPeak, MatchesAPlainScanOfThePlane)
{
    // the vectorised searches (SSE2 for any size, AVX2 for multiples of 8)
    // against the definition: the first cell (row by row) holding the highest
    // value, the lowest value, the highest value outside the box of
    // Chebyshev radius r about the first; with ties and peaks at the edges
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> level(0, 40);   // coarse values: ties
    for (int P : {8, 10, 16, 22, 32, 64})
    {
        for (int trial = 0; trial < 50; ++trial)
        {
            std::vector<float> plane(P * P);
            for (auto& v : plane) v = 0.25f * level(rng) - 3.0f;
            if (trial % 5 == 0) plane[(trial / 5) % P] = 20.0f;                 // top row
            if (trial % 7 == 0) plane[P * P - 1 - trial % P] = 20.0f;          // bottom row
            for (int r : {1, 2})
            {
                int bi = 0;
                float lowest = plane[0];
                for (int k = 0; k < P * P; ++k)
                {
                    if (plane[k] > plane[bi]) bi = k;
                    lowest = std::min(lowest, plane[k]);
                }
                float second = lowest;
                for (int k = 0; k < P * P; ++k)
                {
                    if (std::max(std::abs(k % P - bi % P), std::abs(k / P - bi / P)) > r)
                        second = std::max(second, plane[k]);
                }
                const CorrelationPeak p = CorrelationPeak::find(plane.data(), P, r);
                ASSERT_EQ(p.ix, bi % P) << "P " << P << " trial " << trial;
                ASSERT_EQ(p.iy, bi / P) << "P " << P << " trial " << trial;
                ASSERT_EQ(p.value, plane[bi]);
                ASSERT_EQ(p.minValue, lowest);
                ASSERT_EQ(p.secondValue, second) << "P " << P << " trial " << trial << " r " << r;
            }
        }
    }
}

TEST(PivSubPixel, GaussianFitsRecoverAGaussianPeak)
{
    const int P = 16;
    for (auto [cx, cy] : std::vector<std::pair<double, double>>{{0.3, -0.4}, {-0.45, 0.2}, {0.0, 0.49}})
    {
        const auto plane = gaussianPlane(P, cx, cy, 1.2);
        const CorrelationPeak p = CorrelationPeak::find(plane.data(), P);
        for (auto m : {SubPixelFit::Method::gauss2x3, SubPixelFit::Method::gauss2D})
        {
            const SubPixelResult r = SubPixelFit(m).fit(plane.data(), P, p);
            EXPECT_FALSE(r.fallback);
            EXPECT_NEAR(p.ix - P / 2 + r.dx, cx, 1e-5);
            EXPECT_NEAR(p.iy - P / 2 + r.dy, cy, 1e-5);
        }
        // the centroid is biased towards the cell centre but has the right sign
        const SubPixelResult c = SubPixelFit(SubPixelFit::Method::centroid).fit(plane.data(), P, p);
        const double x = p.ix - P / 2 + c.dx;
        EXPECT_LT(std::abs(x - cx), 0.3);
        EXPECT_GE(x * cx, 0.0);
    }
}

TEST(PivSubPixel, FallsBackToCentroidWhenTheLogIsUndefined)
{
    const int P = 8;
    std::vector<float> plane(P * P, 0.0f);
    plane[4 * P + 4] = 1.0f;
    plane[4 * P + 5] = 0.5f;   // left neighbour 0, min 0: ln 0 undefined
    const CorrelationPeak p = CorrelationPeak::find(plane.data(), P);
    const SubPixelResult r = SubPixelFit().fit(plane.data(), P, p);
    EXPECT_TRUE(r.fallback);
    EXPECT_NEAR(r.dx, 0.5 / 1.5, 1e-6);
    EXPECT_NEAR(r.dy, 0.0, 1e-9);
    EXPECT_THROW(SubPixelFit::methodFromName("parabola"), Error);
}

TEST(PivValidation, MedianTestCatchesPlantedOutliers)
{
    VectorField f = uniformField(12, 10, 2.0, -1.0);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.03);
    for (std::size_t k = 0; k < f.size(); ++k) { f.u[k] += noise(rng); f.v[k] += noise(rng); }
    const std::vector<std::size_t> planted{f.index(3, 3), f.index(7, 5), f.index(0, 0), f.index(11, 9)};
    f.u[planted[0]] += 2.0;
    f.v[planted[1]] -= 1.5;
    f.u[planted[2]] = -4.0;
    f.v[planted[3]] = 6.0;
    const std::size_t n = NormalisedMedianTest(2.0, 0.1, 3).apply(f);
    EXPECT_EQ(n, planted.size());
    for (std::size_t k : planted) EXPECT_EQ(f.flag[k], VectorFlag::rejected);

    // 5x5 neighbourhood finds them too; a gentle linear gradient is not rejected
    VectorField g = uniformField(12, 10, 0, 0);
    for (int j = 0; j < 10; ++j) for (int i = 0; i < 12; ++i) g.u[g.index(i, j)] = 0.3 * j;
    g.u[g.index(5, 5)] += 1.0;
    EXPECT_EQ(NormalisedMedianTest(2.0, 0.1, 5).apply(g), 1u);
    EXPECT_EQ(g.flag[g.index(5, 5)], VectorFlag::rejected);
    EXPECT_THROW(NormalisedMedianTest(2.0, 0.1, 4), Error);
}

TEST(PivValidation, MedianTestOfFourAtOnceEqualsOneByOne)
{
    // inside the field, where a 3 x 6 block is all valid, four vectors are
    // tested at once (AVX2); the decision must be the one of residual() for
    // every vector: noisy field, outliers, invalid vectors, odd widths
    for (int nx : {5, 13, 30})
    {
        VectorField f = uniformField(nx, 9, 1.5, 0.5);
        std::mt19937 rng(nx);
        std::normal_distribution<double> noise(0.0, 0.2);
        std::uniform_int_distribution<int> pick(0, static_cast<int>(f.size()) - 1);
        for (std::size_t k = 0; k < f.size(); ++k) { f.u[k] += noise(rng); f.v[k] += noise(rng); }
        for (int m = 0; m < 6; ++m) f.u[pick(rng)] += 3.0;
        for (int m = 0; m < 4; ++m) f.flag[pick(rng)] = VectorFlag::rejected;
        const NormalisedMedianTest test(2.0, 0.1, 3);
        std::vector<VectorFlag> expected(f.flag);
        for (int j = 0; j < f.ny(); ++j)
            for (int i = 0; i < f.nx(); ++i)
            {
                const std::size_t k = f.index(i, j);
                if (f.flag[k] == VectorFlag::valid && test.residual(f, i, j) > 2.0) expected[k] = VectorFlag::rejected;
            }
        std::size_t newlyRejected = 0;
        for (std::size_t k = 0; k < f.size(); ++k) newlyRejected += expected[k] != f.flag[k];
        // the planted outliers are caught (some may sit on an invalid vector)
        EXPECT_GE(newlyRejected, 4u) << "nx " << nx;
        EXPECT_EQ(test.apply(f), newlyRejected) << "nx " << nx;
        for (std::size_t k = 0; k < f.size(); ++k)
        {
            ASSERT_EQ(f.flag[k], expected[k]) << "nx " << nx << " vector " << k;
        }
    }
}

TEST(PivValidation, StdAndPeakRatioFilters)
{
    VectorField f = uniformField(10, 10, 1.0, 0.0);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.1);
    for (std::size_t k = 0; k < f.size(); ++k) f.u[k] += noise(rng);
    f.u[17] = 30.0;
    EXPECT_EQ(GlobalStdFilter(5.0).apply(f), 1u);
    EXPECT_EQ(f.flag[17], VectorFlag::rejected);
    EXPECT_EQ(GlobalStdFilter(0.0).apply(f), 0u);
    f.peakRatio[40] = 1.1;
    EXPECT_EQ(PeakRatioFilter(1.3).apply(f), 1u);
    EXPECT_EQ(f.flag[40], VectorFlag::rejected);
}

TEST(PivValidation, ReplacementInterpolatesAndFlags)
{
    VectorField f = uniformField(9, 9, 0, 0);
    for (int j = 0; j < 9; ++j) for (int i = 0; i < 9; ++i) f.u[f.index(i, j)] = i;  // linear in x
    for (int j = 3; j <= 5; ++j)
        for (int i = 3; i <= 5; ++i) { f.u[f.index(i, j)] = 99; f.flag[f.index(i, j)] = VectorFlag::rejected; }
    f.flag[f.index(0, 8)] = VectorFlag::masked;
    f.u[f.index(0, 8)] = NAN;
    EXPECT_EQ(OutlierReplacement(50).apply(f), 9u);
    for (int j = 3; j <= 5; ++j)
        for (int i = 3; i <= 5; ++i)
        {
            EXPECT_EQ(f.flag[f.index(i, j)], VectorFlag::replaced);
            EXPECT_NEAR(f.u[f.index(i, j)], i, 0.05);
        }
    EXPECT_EQ(f.flag[f.index(0, 8)], VectorFlag::masked);   // masked stays masked

    // nothing valid to interpolate from: masked with NaN, never valid
    VectorField g = uniformField(4, 4, 0, 0);
    for (auto& fl : g.flag) fl = VectorFlag::rejected;
    OutlierReplacement().apply(g);
    for (std::size_t k = 0; k < g.size(); ++k)
    {
        EXPECT_EQ(g.flag[k], VectorFlag::masked);
        EXPECT_TRUE(std::isnan(g.u[k]));
    }
}

TEST(PivPredictor, InterpolatesBetweenCentresAndHoldsOutside)
{
    const WindowGrid grid = WindowGrid::make(64, 64, 16, 0.5);   // centres 7.5, 15.5, ...
    VectorField f(grid);
    for (int j = 0; j < f.ny(); ++j)
        for (int i = 0; i < f.nx(); ++i)
        {
            f.u[f.index(i, j)] = 0.1 * grid.centreX(i);
            f.v[f.index(i, j)] = -0.2 * grid.centreY(j);
        }
    f.flag[f.index(2, 2)] = VectorFlag::masked;   // filled for the predictor
    f.u[f.index(2, 2)] = NAN;
    DisplacementPredictor pred(f);
    double u, v;
    pred.at(20.0, 30.0, u, v);
    EXPECT_NEAR(u, 2.0, 0.15);   // hole at (2,2) filled by neighbour mean
    EXPECT_NEAR(v, -6.0, 1e-9);
    pred.at(40.0, 40.0, u, v);
    EXPECT_NEAR(u, 4.0, 1e-9);
    pred.at(0.0, 0.0, u, v);     // outside the centres: the edge value
    EXPECT_NEAR(u, 0.75, 1e-9);
    PivImage du, dv;
    pred.toPixels(64, 64, du, dv);
    EXPECT_NEAR(du(40, 40), 4.0, 1e-5);
    EXPECT_NEAR(dv(40, 63), -0.2 * grid.centreY(grid.ny - 1), 1e-5);
}

TEST(PivDeformer, ShiftsAPlaneAndASmoothImage)
{
    PivImage img(32, 32);
    for (int y = 0; y < 32; ++y) for (int x = 0; x < 32; ++x) img(x, y) = 2.0f * x + 3.0f * y;
    PivImage du(32, 32, 1.25f), dv(32, 32, -0.5f);
    for (auto m : {ImageDeformer::Interpolation::bilinear, ImageDeformer::Interpolation::bicubic})
    {
        const PivImage out = ImageDeformer(m).deform(img, du, dv, 1.0);
        // a linear ramp is reproduced exactly by both kernels
        EXPECT_NEAR(out(10, 10), 2.0 * 11.25 + 3.0 * 9.5, 1e-4);
    }
    // bicubic is closer than bilinear on a smooth, curved image
    PivImage s(64, 64);
    for (int y = 0; y < 64; ++y) for (int x = 0; x < 64; ++x) s(x, y) = std::sin(0.4 * x) * std::cos(0.3 * y);
    PivImage zu(64, 64, 0.5f), zv(64, 64, 0.25f);
    double eLin = 0, eCub = 0;
    const PivImage lin = ImageDeformer(ImageDeformer::Interpolation::bilinear).deform(s, zu, zv, 1.0);
    const PivImage cub = ImageDeformer(ImageDeformer::Interpolation::bicubic).deform(s, zu, zv, 1.0);
    for (int y = 8; y < 56; ++y)
        for (int x = 8; x < 56; ++x)
        {
            const double truth = std::sin(0.4 * (x + 0.5)) * std::cos(0.3 * (y + 0.25));
            eLin = std::max(eLin, std::abs(lin(x, y) - truth));
            eCub = std::max(eCub, std::abs(cub(x, y) - truth));
        }
    EXPECT_LT(eCub, 0.3 * eLin);
    EXPECT_LT(eLin, 0.05);
    EXPECT_THROW(ImageDeformer::interpolationFromName("lanczos"), Error);
}

TEST(PivDeformer, SplineRowsEqualPointSamples)
{
    // the four-pixel fast path of the spline resampling must give the same
    // floats as the point-by-point spline, also where the displacement crosses
    // a pixel boundary (runs broken), near the border and outside the image
    const int w = 61, h = 47;
    PivImage img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img(x, y) = static_cast<float>(std::sin(0.7 * x + 0.2 * y * y) + 0.01 * x);
    // a smooth field, and one jittering about zero (a still bed: runs of eight
    // pixels whose samples fall in two neighbouring cells, the staggered path)
    PivImage du(w, h), dv(w, h), du0(w, h), dv0(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            du(x, y) = static_cast<float>(1.3 + 1.9 * std::sin(0.05 * x + 0.11 * y));
            dv(x, y) = static_cast<float>(-0.6 + 1.4 * std::cos(0.09 * x - 0.04 * y));
            du0(x, y) = static_cast<float>(0.03 * std::sin(1.7 * x + 0.3 * y));
            dv0(x, y) = static_cast<float>(0.02 * std::cos(2.3 * x - 0.7 * y));
        }
    const ImageDeformer spline(ImageDeformer::Interpolation::spline);
    const PivImage prepared = spline.prepare(img);
    for (double fraction : {1.0, 0.5, -0.5, 2.0})
    {
        // fraction 2: the jittering field (doubled)
        if (fraction == 2.0) { du = du0; dv = dv0; }
        const PivImage out = spline.deformPrepared(prepared, du, dv, fraction);
        const float f = static_cast<float>(fraction);
        int mismatches = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                const float expected = spline.samplePrepared(prepared, x + f * du(x, y), y + f * dv(x, y));
                mismatches += (out(x, y) != expected);
            }
        EXPECT_EQ(mismatches, 0) << "fraction " << fraction;
    }
    // the prefilter (rows in blocks of eight, 47 rows = 5 blocks + 7) makes an
    // interpolating spline: no displacement gives the pixels back, borders too
    const PivImage same = spline.deformPrepared(prepared, PivImage(w, h), PivImage(w, h), 1.0);
    double worst = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) worst = std::max(worst, std::abs(double(same(x, y)) - img(x, y)));
    EXPECT_LT(worst, 2e-6);
    // and a uniform shift reproduces the image moved by whole pixels exactly
    const PivImage shifted = spline.deformPrepared(prepared, PivImage(w, h, 2.0f), PivImage(w, h, 1.0f), 1.0);
    EXPECT_NEAR(shifted(20, 20), img(22, 21), 1e-5);
}

TEST(PivWindow, ExtractRemovesMeanAndHonoursMask)
{
    PivImage img(8, 8, 5.0f);
    img(2, 2) = 9.0f;
    std::vector<float> w(16);
    PivMask none;
    WindowStats s = extractWindow(img, 0, 0, 4, none, w.data());
    EXPECT_NEAR(s.mean, 5.25, 1e-9);
    EXPECT_NEAR(w[2 * 4 + 2], 3.75, 1e-6);
    PivMask mask(64, 0);
    mask[2 * 8 + 2] = 1;
    s = extractWindow(img, 0, 0, 4, mask, w.data());
    EXPECT_NEAR(s.mean, 5.0, 1e-9);
    EXPECT_NEAR(s.sumSquares, 0.0, 1e-12);   // texture-free once the masked pixel is out
    EXPECT_NEAR(s.maskedFraction, 1.0 / 16, 1e-12);
}

TEST(PivSynthetic, SeededAndShifted)
{
    SyntheticImages::Options o;
    o.seed = 11;
    auto [a, b] = SyntheticImages(o).pair(64, 48, [](double, double) { return std::pair{0.0, 0.0}; });
    auto [c, d] = SyntheticImages(o).pair(64, 48, [](double, double) { return std::pair{0.0, 0.0}; });
    ASSERT_EQ(a.width(), 64);
    double diff = 0, sum = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
    {
        diff += std::abs(a.data()[k] - b.data()[k]) + std::abs(a.data()[k] - c.data()[k]);
        sum += a.data()[k];
    }
    EXPECT_EQ(diff, 0.0);          // zero displacement: B == A; same seed: same image
    // about density * area * (pi d^2 / 8) * mean scale of intensity
    EXPECT_NEAR(sum / (64 * 48), 0.05 * M_PI * 9 / 8 * 0.75, 0.03);
}
