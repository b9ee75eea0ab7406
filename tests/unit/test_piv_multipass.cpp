/*---------------------------------------------------------------------------*\
Description
    Accuracy of the whole multi-pass chain on seeded synthetic particle images
    with a known displacement (issue 5): uniform sub-pixel shift, linear
    shear, masks, texture-free images and configuration errors.
\*---------------------------------------------------------------------------*/
#include "piv/MultiPassPiv.hpp"
#include "piv/SyntheticImages.hpp"
#include "caseDict/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <regex>

using namespace gf;

namespace
{

struct Errors
{
    double biasU = 0, biasV = 0, rms = 0;
    std::size_t n = 0;
};

//- Bias and RMS of the vectors flagged valid against the known displacement
Errors compare(const VectorField& f, const SyntheticImages::Displacement& truth)
{
    Errors e;
    double se = 0;
    for (int j = 0; j < f.ny(); ++j)
        for (int i = 0; i < f.nx(); ++i)
        {
            const std::size_t k = f.index(i, j);
            if (f.flag[k] != VectorFlag::valid) continue;
            const auto [tu, tv] = truth(f.grid.centreX(i), f.grid.centreY(j));
            e.biasU += f.u[k] - tu;
            e.biasV += f.v[k] - tv;
            se += (f.u[k] - tu) * (f.u[k] - tu) + (f.v[k] - tv) * (f.v[k] - tv);
            ++e.n;
        }
    if (e.n)
    {
        e.biasU /= e.n;
        e.biasV /= e.n;
        e.rms = std::sqrt(se / e.n);
    }
    return e;
}

SyntheticImages::Options particles(unsigned seed)
{
    SyntheticImages::Options o;
    o.seed = seed;
    o.density = 0.06;
    o.diameter = 3.0;
    return o;
}

} // namespace

TEST(PivMultiPass, UniformSubPixelShiftThreePassesDownTo16px)
{
    const auto truth = [](double, double) { return std::pair{3.3, 1.7}; };
    auto [a, b] = SyntheticImages(particles(21)).pair(256, 256, truth);
    PivSettings s;
    s.windowSizes = {64, 32, 16};
    MultiPassPiv piv(s);
    const VectorField f = piv.process(a, b);
    EXPECT_EQ(f.grid.windowSize, 16);
    const Errors e = compare(f, truth);
    EXPECT_GT(e.n, 0.95 * f.size());
    EXPECT_LE(std::abs(e.biasU), 0.01) << "bias u " << e.biasU;
    EXPECT_LE(std::abs(e.biasV), 0.01) << "bias v " << e.biasV;
    EXPECT_LE(e.rms, 0.03) << "rms " << e.rms;
    // the single-pass 64 px result is good too but the deformation passes improve it
    EXPECT_EQ(piv.passFields().size(), 3u);
}

TEST(PivMultiPass, DeformationPassesRemoveTheLossOfPairsBias)
{
    // One pass is biased towards zero by the loss of pairs at the window
    // edges; deformation passes of the same window size remove the bias.
    const auto truth = [](double, double) { return std::pair{-2.0, 3.0}; };
    auto [a, b] = SyntheticImages(particles(4)).pair(128, 128, truth);
    PivSettings s;
    s.windowSizes = {32};
    const Errors e1 = compare(MultiPassPiv(s).process(a, b), truth);
    s.windowSizes = {32, 32, 32};
    const VectorField f = MultiPassPiv(s).process(a, b);
    const Errors e3 = compare(f, truth);
    EXPECT_GT(std::hypot(e1.biasU, e1.biasV), 0.03) << "single pass, 32 px";
    EXPECT_EQ(e3.n, f.size());
    EXPECT_LT(std::hypot(e3.biasU, e3.biasV), 0.01);
    EXPECT_LT(e3.rms, 0.5 * e1.rms);
}

TEST(PivMultiPass, ShearFourPassesBeatOnePass)
{
    const int H = 256;
    const auto truth = [H](double, double y) { return std::pair{8.0 * (H - 1 - y) / H, 0.0}; };
    auto [a, b] = SyntheticImages(particles(8)).pair(256, H, truth);
    PivSettings one;
    one.windowSizes = {32};
    PivSettings four;
    four.windowSizes = {64, 32, 16, 8};
    const Errors e1 = compare(MultiPassPiv(one).process(a, b), truth);
    const Errors e4 = compare(MultiPassPiv(four).process(a, b), truth);
    EXPECT_LT(e4.rms, 0.6 * e1.rms) << "1 pass " << e1.rms << ", 4 passes " << e4.rms;
    EXPECT_LT(e4.rms, 0.10) << "OpenPIV 64/32/16/8 measured 0.10 px on particle images";
}

TEST(PivMultiPass, EveryInterpolationAndDeformationModeConverges)
{
    // Polynomial kernels (bilinear, bicubic) have a phase error on 3 px
    // particles that leaves a bias of a few hundredths of a pixel; the
    // prefiltered B-spline removes most of it.
    const auto truth = [](double, double) { return std::pair{3.3, 1.7}; };
    auto [a, b] = SyntheticImages(particles(5)).pair(192, 192, truth);
    double biasSpline = 0, biasLinear = 0;
    for (bool symmetric : {true, false})
        for (auto m : {ImageDeformer::Interpolation::bilinear, ImageDeformer::Interpolation::bicubic,
                       ImageDeformer::Interpolation::spline})
        {
            PivSettings s;
            s.windowSizes = {64, 32, 16};
            s.interpolation = m;
            s.symmetricDeformation = symmetric;
            const Errors e = compare(MultiPassPiv(s).process(a, b), truth);
            EXPECT_LT(e.rms, 0.08);
            const double bias = std::hypot(e.biasU, e.biasV);
            EXPECT_LT(bias, 0.07);
            if (m == ImageDeformer::Interpolation::spline) biasSpline += bias;
            if (m == ImageDeformer::Interpolation::bilinear) biasLinear += bias;
        }
    EXPECT_LT(biasSpline, 0.5 * biasLinear);
}

TEST(PivMultiPass, MaskedWindowsGiveNoVectors)
{
    const auto truth = [](double, double) { return std::pair{1.5, -0.5}; };
    auto [a, b] = SyntheticImages(particles(6)).pair(128, 128, truth);
    PivMask mask(a.size(), 0);
    for (int y = 0; y < 48; ++y) for (int x = 0; x < 128; ++x) mask[y * 128 + x] = 1;  // top band
    PivSettings s;
    s.windowSizes = {32, 16};
    const VectorField f = MultiPassPiv(s).process(a, b, mask);
    std::size_t masked = 0;
    for (int j = 0; j < f.ny(); ++j)
        for (int i = 0; i < f.nx(); ++i)
        {
            const std::size_t k = f.index(i, j);
            const bool insideMask = f.grid.windowY(j) < 48 - 8;   // more than half masked
            if (insideMask)
            {
                EXPECT_EQ(f.flag[k], VectorFlag::masked);
                EXPECT_TRUE(std::isnan(f.u[k]));
                ++masked;
            }
            if (f.grid.windowY(j) >= 48) { EXPECT_NE(f.flag[k], VectorFlag::masked); }
        }
    EXPECT_GT(masked, 0u);
    const Errors e = compare(f, truth);
    EXPECT_LT(e.rms, 0.05);
}

TEST(PivMultiPass, TextureFreeImageGivesFlaggedVectorsNeverNaNValid)
{
    PivImage a(96, 96, 0.3f), b(96, 96, 0.3f);
    PivSettings s;
    s.windowSizes = {32, 16};
    const VectorField f = MultiPassPiv(s).process(a, b);
    ASSERT_GT(f.size(), 0u);
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        EXPECT_NE(f.flag[k], VectorFlag::valid);
        if (std::isnan(f.u[k])) { EXPECT_EQ(f.flag[k], VectorFlag::masked); }
    }

    // half textured, half flat: flat windows are never valid
    auto [c, d] = SyntheticImages(particles(9)).pair(96, 96, [](double, double) { return std::pair{1.0, 0.0}; });
    for (int y = 0; y < 96; ++y) for (int x = 48; x < 96; ++x) { c(x, y) = 0.2f; d(x, y) = 0.2f; }
    const VectorField g = MultiPassPiv(s).process(c, d);
    for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i)
        {
            const std::size_t k = g.index(i, j);
            if (g.grid.windowX(i) >= 48) { EXPECT_NE(g.flag[k], VectorFlag::valid); }
            if (g.flag[k] == VectorFlag::valid) { EXPECT_TRUE(std::isfinite(g.u[k])); }
        }
}

TEST(PivMultiPass, DisableAutocorrelationIgnoresAStationaryPattern)
{
    // moving particles over a brighter pattern that does not move (a scratched window,
    // a fixed reflection): the zero-displacement peak wins unless it is suppressed
    const auto truth = [](double, double) { return std::pair{4.0, 0.0}; };
    auto [a, b] = SyntheticImages(particles(12)).pair(128, 128, truth);
    SyntheticImages::Options fixedOptions = particles(13);
    fixedOptions.intensity = 1.2;
    auto [fixedA, fixedB] = SyntheticImages(fixedOptions).pair(128, 128, [](double, double) { return std::pair{0.0, 0.0}; });
    for (std::size_t k = 0; k < a.size(); ++k) { a.data()[k] += fixedA.data()[k]; b.data()[k] += fixedB.data()[k]; }
    PivSettings s;
    s.windowSizes = {32, 32};
    s.medianTest = false;
    s.stdThreshold = 0;
    // fraction of the vectors within 0.5 px of the moving particles' displacement
    auto right = [](const VectorField& f)
    {
        int good = 0;
        for (std::size_t k = 0; k < f.size(); ++k) good += std::hypot(f.u[k] - 4.0, f.v[k]) < 0.5;
        return static_cast<double>(good) / f.size();
    };
    const double plain = right(MultiPassPiv(s).process(a, b));
    s.disableAutocorrelation = true;
    const double suppressed = right(MultiPassPiv(s).process(a, b));
    EXPECT_LT(plain, 0.2) << "the stationary pattern dominates";
    EXPECT_GT(suppressed, 0.8);
}

TEST(PivMultiPass, ConfigurationErrorsAreClear)
{
    PivImage a(64, 64, 0.0f), b(64, 64, 0.0f), c(64, 48, 0.0f);
    auto expectError = [](const std::function<void()>& f, const std::string& pattern)
    {
        try { f(); FAIL() << "no error, expected /" << pattern << "/"; }
        catch (const Error& e)
        {
            EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << e.what();
        }
    };
    PivSettings big;
    big.windowSizes = {128, 64};
    expectError([&] { MultiPassPiv(big).process(a, b); }, "window size 128 px is larger than the image");
    PivSettings grows;
    grows.windowSizes = {32, 64};
    expectError([&] { MultiPassPiv p(grows); }, "pass list grows");
    PivSettings many;
    many.windowSizes = {64, 32, 16, 8, 8};
    expectError([&] { MultiPassPiv p(many); }, "at most 4");
    PivSettings s;
    s.windowSizes = {32};
    expectError([&] { MultiPassPiv(s).process(a, c); }, "differ in size");
}

TEST(PivMultiPass, ValidationOffWritesTheLastPassAsCorrelated)
{
    // issue 17: `validation off;` replaces nothing. Noisy sparse images give outliers at 16 px
    // that the default chain replaces; raw keeps them, and every vector the default chain kept
    // valid is bit for bit the raw one (same passes before, same correlation in the last)
    const auto truth = [](double, double) { return std::pair{2.6, -1.2}; };
    SyntheticImages::Options o = particles(31);
    o.density = 0.02;
    o.noise = 0.25;
    auto [a, b] = SyntheticImages(o).pair(192, 192, truth);
    PivSettings s;
    s.windowSizes = {48, 16};
    const VectorField validated = MultiPassPiv(s).process(a, b);
    s.validateLastPass = false;
    const VectorField raw = MultiPassPiv(s).process(a, b);
    ASSERT_EQ(raw.size(), validated.size());
    std::size_t replaced = 0, rawReplaced = 0, same = 0, kept = 0, outliers = 0;
    for (std::size_t k = 0; k < raw.size(); ++k)
    {
        replaced += validated.flag[k] == VectorFlag::replaced;
        rawReplaced += raw.flag[k] == VectorFlag::replaced;
        if (validated.flag[k] == VectorFlag::valid)
        {
            ++kept;
            same += raw.flag[k] == VectorFlag::valid && raw.u[k] == validated.u[k] && raw.v[k] == validated.v[k];
        }
        if (validated.flag[k] == VectorFlag::replaced && raw.flag[k] == VectorFlag::valid
            && std::hypot(raw.u[k] - 2.6, raw.v[k] + 1.2) > 1.0)
        {
            ++outliers;
        }
    }
    EXPECT_GT(replaced, 5u) << "the images must give outliers for the test to mean anything";
    EXPECT_EQ(rawReplaced, 0u);
    EXPECT_EQ(same, kept);
    EXPECT_GT(outliers, 0u) << "raw keeps the outliers the default chain replaced";
}
