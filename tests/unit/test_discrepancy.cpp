/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of the parts of src/discrepancy: χ² and normal
    distribution functions, observable stacking and bin averaging, the
    replicate and block-bootstrap noise estimates against a known noise, the
    gap statistics (projection of the re-tuning directions, fitted sizes),
    the effect registry (sorted names, unknown names, registration of a new
    class, expressibility), the 1-D size search, and the set-up errors of a
    study that must come before any model run.
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "discrepancy/BlockBootstrapNoiseModel.hpp"
#include "discrepancy/ChiSquared.hpp"
#include "discrepancy/ContinuumModel.hpp"
#include "discrepancy/EffectRegistry.hpp"
#include "discrepancy/GapStatistics.hpp"
#include "discrepancy/MissingEffectStudy.hpp"
#include "discrepancy/ReplicateNoiseModel.hpp"
#include "discrepancy/SizeSearch.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <random>

using namespace gf;

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double d = 8.754e-4;

MuIProperties chute()
{
    MuIProperties p;
    p.slope = 25*pi/180;
    p.particleDiameter = d;
    p.flowHeight = 20*d;
    p.dilatancy = 0.2;
    p.channelWidth = 10*d;
    return p;
}

std::string errorOf(const std::function<void()>& f)
{
    try { f(); }
    catch (const Error& e) { return e.what(); }
    return "";
}

ChuteObservables synthetic(int bins, double offset)
{
    ChuteObservables o;
    for (int k = 0; k < bins; ++k)
    {
        o.z.push_back((k + 0.5)*d);
        o.u.push_back(0.1 + 0.02*k + offset);
        o.T.push_back(1e-4*(bins - k) + 1e-6 + offset*1e-3);
    }
    o.flowHeight = bins*d + offset*1e-3;
    o.surfaceVelocity = o.u.back() + offset;
    return o;
}
} // namespace


TEST(ChiSquared, KnownValues)
{
    EXPECT_NEAR(chiSquaredSurvival(3.841458821, 1), 0.05, 1e-8);
    EXPECT_NEAR(chiSquaredSurvival(18.30703805, 10), 0.05, 1e-8);
    EXPECT_NEAR(chiSquaredSurvival(2.0, 2), std::exp(-1.0), 1e-12);
    // Q(5, 50) = e^-50 (1 + 50 + 50²/2 + 50³/6 + 50⁴/24)
    EXPECT_NEAR(chiSquaredSurvival(100.0, 10), std::exp(-50.0)*282551.0, 1e-21);
    EXPECT_NEAR(normalQuantile(0.975), 1.959963985, 1e-8);
    EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-12);

    // a scaled χ² recovered from its samples
    std::mt19937_64 rng(3);
    std::chi_squared_distribution<double> chi2(6.0);
    std::vector<double> samples;
    for (int i = 0; i < 20000; ++i) samples.push_back(2.5*chi2(rng));
    const ScaledChiSquared fit = ScaledChiSquared::match(samples);
    EXPECT_NEAR(fit.scale, 2.5, 0.1);
    EXPECT_NEAR(fit.dof, 6.0, 0.3);
    EXPECT_NEAR(fit.survival(2.5*12.59158724), 0.05, 0.005);
}


TEST(ChiSquared, EstimatedNoiseGivesTheHeavierTailOfAnF)
{
    // I_x(a, b): I_0.5(2, 3) = 11/16; F(4, 10) > 3.478 with probability 0.05
    EXPECT_NEAR(betaIncomplete(2.0, 3.0, 0.5), 11.0/16.0, 1e-12);
    ScaledChiSquared f;
    f.scale = 1.0/4.0;
    f.dof = 4.0;
    f.denominatorDof = 10.0;
    EXPECT_NEAR(f.survival(3.47805), 0.05, 2e-5);

    // 10 · χ²_8/(χ²_12/12): the plain two-moment χ² puts its 0.1 % point far too low,
    // the F match finds it
    std::mt19937_64 rng(5);
    std::chi_squared_distribution<double> num(8.0), den(12.0);
    std::vector<double> samples;
    for (int i = 0; i < 40000; ++i) samples.push_back(10.0*num(rng)/(den(rng)/12.0));
    std::vector<double> sorted = samples;
    std::sort(sorted.begin(), sorted.end());
    const double q999 = sorted[std::size_t(0.999*sorted.size())];
    const ScaledChiSquared heavy = ScaledChiSquared::matchWithEstimatedNoise(samples, 8.0);
    EXPECT_NEAR(heavy.denominatorDof, 12.0, 1.5);
    EXPECT_NEAR(heavy.survival(q999), 0.001, 0.0004);
    EXPECT_LT(ScaledChiSquared::match(samples).survival(q999), 0.0004);
    // samples no wider than a χ²_8: c χ²_8
    std::vector<double> plain;
    for (int i = 0; i < 20000; ++i) plain.push_back(3.0*num(rng));
    const ScaledChiSquared c = ScaledChiSquared::matchWithEstimatedNoise(plain, 8.0);
    EXPECT_EQ(c.denominatorDof, 0.0);
    EXPECT_EQ(c.dof, 8.0);
    EXPECT_NEAR(c.scale, 3.0, 0.05);
}


TEST(ChiSquared, FewNullSamplesNeverLightenTheTailOfOneEntry)
{
    // one held-out scalar, 150 null samples of 2 χ²_1: their variance falls below a
    // χ²_1's in about half the draws, and the match kept a two-moment χ² with ν > 1 there,
    // whose tail is lighter (blind seeds "contradicted by holdup" at χ² 8.5). At the
    // 0.4 % point of 2 χ²_1 (2 × 8.28) p < 0.001 came in 13 of 200 draws; with ν kept at
    // 1 and c from the mean, only when the mean of 150 samples is 25 % low (1 of 200)
    std::mt19937_64 rng(11);
    std::chi_squared_distribution<double> one(1.0);
    int lighter = 0;
    for (int draw = 0; draw < 200; ++draw)
    {
        std::vector<double> samples;
        for (int i = 0; i < 150; ++i) samples.push_back(2.0*one(rng));
        const ScaledChiSquared m = ScaledChiSquared::matchWithEstimatedNoise(samples, 1.0);
        EXPECT_GE(m.dof, 1.0);
        if (m.survival(2.0*8.28) < 0.001) ++lighter;
    }
    EXPECT_LE(lighter, 4);
}


TEST(ObservableLayout, StackingOrderAndNames)
{
    const ChuteObservables o = synthetic(8, 0.0);
    const ObservableLayout layout = ObservableLayout::forMeasured(
        {"flowHeight", "velocity", "temperature", "surfaceVelocity"}, o);
    ASSERT_EQ(layout.size(), 18u);
    const Eigen::VectorXd v = layout.stack(o);
    EXPECT_DOUBLE_EQ(v(0), o.flowHeight);
    EXPECT_DOUBLE_EQ(v(1), o.u[0]);
    EXPECT_DOUBLE_EQ(v(9), o.T[0]);
    EXPECT_DOUBLE_EQ(v(17), o.surfaceVelocity);
    EXPECT_EQ(layout.block("temperature").begin, 9u);

    const std::string e = errorOf([&] { ObservableLayout({"velocity", "bedShear"}, o.z); });
    EXPECT_NE(e.find("unknown observable 'bedShear'; valid observables: boundaryTrace crossSlope flowHeight "
                     "holdup solidFraction surfaceVelocity temperature velocity"), std::string::npos) << e;
    // bins whose centre is within 1.5 d of the surface (7.5 d) are left out
    EXPECT_EQ(ObservableLayout::forMeasured({"velocity"}, o, 1.5*d).size(), 7u);
}


TEST(ObservableLayout, CombinedExperimentsStackInOrderOnTheirOwnBins)
{
    // a designed second experiment: another flow (here 6 bins instead of 8), its blocks
    // prefixed with its name, stacked after the first experiment's
    const ChuteObservables a = synthetic(8, 0.0), b = synthetic(6, 0.0);
    const ObservableLayout la = ObservableLayout::forMeasured({"velocity", "flowHeight"}, a);
    const ObservableLayout lb = ObservableLayout::forMeasured({"velocity", "flowHeight"}, b);
    const ObservableLayout both = ObservableLayout::combine({"", "wide"}, {la, lb});
    ASSERT_EQ(both.size(), la.size() + lb.size());
    ASSERT_EQ(both.experiments(), 2u);
    EXPECT_EQ(both.experimentName(1), "wide");
    EXPECT_EQ(both.block("wide/velocity").begin, la.size());
    EXPECT_EQ(both.block("wide/velocity").observable, "velocity");
    EXPECT_EQ(both.block("wide/flowHeight").experiment, 1u);
    EXPECT_TRUE(both.has("velocity"));
    EXPECT_EQ(both.experiment(1).binZ().size(), b.z.size());
    const Eigen::VectorXd v = both.stack(std::vector<ChuteObservables>{a, b});
    EXPECT_DOUBLE_EQ(v(Eigen::Index(la.size() - 1)), a.flowHeight);
    EXPECT_DOUBLE_EQ(v(Eigen::Index(la.size())), b.u[0]);
    EXPECT_DOUBLE_EQ(v(Eigen::Index(both.size() - 1)), b.flowHeight);
    // the fitted part of a combined layout keeps each experiment's bins
    const ObservableLayout velocities = both.subset({"velocity", "wide/velocity"});
    EXPECT_EQ(velocities.size(), a.z.size() + b.z.size());
    EXPECT_EQ(velocities.block("wide/velocity").begin, a.z.size());
    // one experiment's observables for two, a repeated name: clear errors
    EXPECT_NE(errorOf([&] { both.stack(a); }).find("needs the observables of each"), std::string::npos);
    EXPECT_NE(errorOf([&] { ObservableLayout::combine({"", "wide", "wide"}, {la, lb, lb}); })
              .find("distinct"), std::string::npos);
}


TEST(ObservableLayout, UnstackIsTheInverseOfStack)
{
    const ChuteObservables o = synthetic(8, 0.0);
    const ObservableLayout layout = ObservableLayout::forMeasured(
        {"flowHeight", "velocity", "temperature", "surfaceVelocity"}, o);
    const Eigen::VectorXd v = layout.stack(o);
    const ChuteObservables back = layout.unstack(v);
    ASSERT_EQ(back.u.size(), o.u.size());
    for (std::size_t k = 0; k < o.u.size(); ++k)
    {
        EXPECT_DOUBLE_EQ(back.u[k], o.u[k]);
        EXPECT_DOUBLE_EQ(back.T[k], o.T[k]);
    }
    EXPECT_DOUBLE_EQ(back.flowHeight, o.flowHeight);
    EXPECT_DOUBLE_EQ(back.surfaceVelocity, o.surfaceVelocity);
    EXPECT_TRUE(back.traceTime.empty());
    EXPECT_EQ((layout.stack(back) - v).norm(), 0.0);
}


TEST(ObservableLayout, PointProfilesAreBinAveraged)
{
    // u = z on a fine grid up to h = 4.5 d: full bins average to their centre,
    // the half bin [4d, 4.5d] to 4.25 d, a bin above h takes u(h)
    ChuteObservables o;
    for (int i = 0; i <= 900; ++i) { o.pointZ.push_back(i*4.5*d/900); o.pointU.push_back(o.pointZ.back()); }
    o.pointT = o.pointU;
    o.z = {0.5*d};
    o.u = {0.0};
    o.T = {0.0};
    const ObservableLayout layout({"velocity"}, {0.5*d, 1.5*d, 2.5*d, 3.5*d, 4.5*d, 5.5*d});
    const Eigen::VectorXd v = layout.stack(o);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(v(k), (k + 0.5)*d, 1e-9*d);
    EXPECT_NEAR(v(4), 4.25*d, 1e-9*d);
    EXPECT_NEAR(v(5), 4.5*d, 1e-12);
}


namespace
{
//- One view: the stacked truth y plus the correlated noise L z
ChuteObservables noisyView(const ObservableLayout& layout, const Eigen::VectorXd& y, const Eigen::MatrixXd& L,
                           std::mt19937_64& rng)
{
    std::normal_distribution<double> normal;
    Eigen::VectorXd z(y.size());
    for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = normal(rng);
    return layout.unstack(y + L*z);
}
} // namespace


TEST(NoiseModel, ReplicatesRecoverAKnownCorrelatedNoise)
{
    const ChuteObservables truth = synthetic(24, 0.0);
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "flowHeight"}, truth);
    const Eigen::VectorXd y = layout.stack(truth);
    Eigen::VectorXd sigmaView(y.size());
    for (Eigen::Index i = 0; i < 24; ++i) sigmaView(i) = 0.01 + 0.0005*i;
    sigmaView(24) = 0.2*d;
    const NoiseCovariance view = NoiseCovariance::build(layout, sigmaView, {{"velocity", 0.5}});
    const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(view.matrix).matrixL();

    NoiseSettings settings;
    settings.scalarResolution = {{"flowHeight", 0.2*d/std::sqrt(2.0)/truth.flowHeight}};
    std::mt19937_64 rng(7);
    double meanRatio = 0.0, meanRho = 0.0, meanHeight = 0.0;
    const int pairs = 300;
    for (int r = 0; r < pairs; ++r)
    {
        const ReplicateNoiseModel noise(layout, noisyView(layout, y, L, rng), noisyView(layout, y, L, rng),
                                        settings);
        const NoiseCovariance c = noise.estimate();
        for (Eigen::Index i = 4; i < 20; ++i)
        {
            meanRatio += c.sigma(i)*c.sigma(i)/(0.5*sigmaView(i)*sigmaView(i))/(16.0*pairs);
        }
        meanRho += c.correlation.at("velocity")/pairs;
        meanHeight += c.sigma(24)/(sigmaView(24)/std::sqrt(2.0))/pairs;
    }
    // var(mean) = σ_view²/2, unbiased; ρ too, through the bias curve (the raw lag-1 estimate,
    // standardised by its own pooled σ, is low: below)
    EXPECT_NEAR(meanRatio, 1.0, 0.1);
    EXPECT_NEAR(meanRho, 0.5, 0.04);
    EXPECT_NEAR(meanHeight, 1.0, 0.2);
}


TEST(NoiseModel, RawCorrelationEstimateIsLowAndTheBiasCurveMendsIt)
{
    // one difference of two views of an 18-bin profile, AR(1): the raw lag-1 estimate is low,
    // the mapped one the truth within 0.04. Measured (400 pairs): ρ 0.6, constant σ (the case
    // the curve was first measured on): raw 0.50, mapped 0.61; ρ 0.3 and 0.8 with a σ that
    // grows 3 times along depth (as a velocity's does): raw 0.27 and 0.66, mapped 0.34 and
    // 0.77 (at 0.3 the estimates mapped below 0, clamped there, raise the mean; near the cap
    // of 0.9 the clamp lowers it)
    const ChuteObservables truth = synthetic(18, 0.0);
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity"}, truth);
    const Eigen::VectorXd y = layout.stack(truth);
    NoiseSettings raw;
    raw.correlationBiasDraws = 0;
    struct Case { double rho; double growth; };
    for (const Case c : {Case{0.6, 1.0}, Case{0.3, 3.0}, Case{0.8, 3.0}})
    {
        Eigen::VectorXd sigmaView(y.size());
        for (Eigen::Index k = 0; k < y.size(); ++k) sigmaView(k) = 0.01*(1.0 + (c.growth - 1.0)*k/(y.size() - 1.0));
        const NoiseCovariance view = NoiseCovariance::build(layout, sigmaView, {{"velocity", c.rho}});
        const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(view.matrix).matrixL();
        std::mt19937_64 rng(11);
        double meanRaw = 0.0, meanMapped = 0.0;
        const int pairs = 400;
        for (int r = 0; r < pairs; ++r)
        {
            const ChuteObservables a = noisyView(layout, y, L, rng), b = noisyView(layout, y, L, rng);
            meanRaw += ReplicateNoiseModel(layout, a, b, raw).estimate().correlation.at("velocity")/pairs;
            meanMapped += ReplicateNoiseModel(layout, a, b).estimate().correlation.at("velocity")/pairs;
        }
        EXPECT_LT(meanRaw, c.rho - 0.02) << "rho " << c.rho;
        EXPECT_NEAR(meanMapped, c.rho, 0.04) << "rho " << c.rho;
    }
}


TEST(NoiseModel, ShrunkCorrelationsPoolAlikeProfilesAndKeepDifferentOnesApart)
{
    // alike within sampling (±0.19 for 17 pairs): all moved to the pairs-weighted mean 0.5
    const std::vector<ProfileCorrelation> alike =
        shrunkCorrelations({{"velocity", 0.3, 17}, {"temperature", 0.6, 17}, {"solidFraction", 0.6, 17}});
    for (const ProfileCorrelation& p : alike) EXPECT_NEAR(p.rho, 0.5, 1e-12) << p.name;
    // far beyond sampling (±0.06 for 200 pairs): each keeps nearly its own
    const std::vector<ProfileCorrelation> apart =
        shrunkCorrelations({{"velocity", 0.1, 200}, {"temperature", 0.8, 200}});
    EXPECT_NEAR(apart[0].rho, 0.1, 0.02);
    EXPECT_NEAR(apart[1].rho, 0.8, 0.02);
    // between: apart beyond sampling at 1 % (Cochran's Q 9, p 0.003), shrunk part of the way,
    // the order kept
    const std::vector<ProfileCorrelation> between =
        shrunkCorrelations({{"velocity", 0.15, 40}, {"temperature", 0.75, 40}});
    EXPECT_GT(between[0].rho, 0.15);
    EXPECT_LT(between[0].rho, between[1].rho - 0.3);
    EXPECT_LT(between[1].rho, 0.75);
    // apart by less (Q 6.3, p 0.012): sampling can explain it, so one ρ (DerSimonian-Laird
    // alone kept 0.22 and 0.68 apart; with three profiles its τ² is itself noisy)
    const std::vector<ProfileCorrelation> within =
        shrunkCorrelations({{"velocity", 0.2, 40}, {"temperature", 0.7, 40}});
    EXPECT_NEAR(within[0].rho, 0.45, 1e-12);
    EXPECT_NEAR(within[1].rho, 0.45, 1e-12);
    // one profile: its own
    EXPECT_DOUBLE_EQ(shrunkCorrelations({{"velocity", 0.37, 17}})[0].rho, 0.37);
}


TEST(NoiseModel, PooledCorrelationIsTighterForProfilesMeasuredAlike)
{
    // velocity and temperature with the same AR(1) ρ = 0.5 over 18 bins: pooling the two
    // profiles' ρ narrows the spread of the estimate (one difference of two views each)
    const ChuteObservables truth = synthetic(18, 0.0);
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "temperature"}, truth);
    const Eigen::VectorXd y = layout.stack(truth);
    Eigen::VectorXd sigmaView(y.size());
    for (Eigen::Index i = 0; i < y.size(); ++i) sigmaView(i) = 0.05*std::abs(y(i)) + 1e-6;
    const NoiseCovariance view = NoiseCovariance::build(layout, sigmaView, {{"velocity", 0.5}, {"temperature", 0.5}});
    const Eigen::MatrixXd L = Eigen::LLT<Eigen::MatrixXd>(view.matrix).matrixL();
    std::mt19937_64 rng(23);
    std::normal_distribution<double> normal;
    auto draw = [&]
    {
        Eigen::VectorXd z(y.size());
        for (Eigen::Index i = 0; i < z.size(); ++i) z(i) = normal(rng);
        return layout.unstack(y + L*z);
    };
    NoiseSettings own;
    own.poolCorrelation = false;
    double pooledMean = 0.0, pooled2 = 0.0, ownMean = 0.0, own2 = 0.0;
    const int pairs = 400;
    for (int r = 0; r < pairs; ++r)
    {
        const ChuteObservables a = draw(), b = draw();
        const double p = ReplicateNoiseModel(layout, a, b).estimate().correlation.at("temperature");
        const double o = ReplicateNoiseModel(layout, a, b, own).estimate().correlation.at("temperature");
        pooledMean += p/pairs;
        pooled2 += p*p/pairs;
        ownMean += o/pairs;
        own2 += o*o/pairs;
    }
    const double pooledSd = std::sqrt(pooled2 - pooledMean*pooledMean);
    const double ownSd = std::sqrt(own2 - ownMean*ownMean);
    EXPECT_LT(pooledSd, 0.85*ownSd) << "pooled " << pooledSd << " own " << ownSd;
    EXPECT_NEAR(pooledMean, ownMean, 0.03);
}


TEST(NoiseModel, BlockBootstrapOfIndependentWindows)
{
    const ChuteObservables truth = synthetic(12, 0.0);
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity"}, truth);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> normal;
    std::vector<ChuteObservables> windows;
    const double sigmaWindow = 0.02;
    for (int w = 0; w < 40; ++w)
    {
        ChuteObservables o = truth;
        for (double& u : o.u) u += sigmaWindow*normal(rng);
        windows.push_back(o);
    }
    const BlockBootstrapNoiseModel noise(layout, windows, 2, 400, 5);
    const NoiseCovariance c = noise.estimate();
    const double expected = sigmaWindow/std::sqrt(40.0);
    EXPECT_NEAR(c.sigma.mean(), expected, 0.15*expected);
    EXPECT_LT(c.correlation.at("velocity"), 0.3);
    EXPECT_THROW(BlockBootstrapNoiseModel(layout, {windows[0], windows[1]}), Error);
}


TEST(GapStatistics, ProjectionAndFittedSizes)
{
    const int n = 30;
    Eigen::MatrixXd J(n, 1), G(n, 2);
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i)
    {
        const double x = -1.0 + 2.0*i/(n - 1);
        J(i, 0) = 1.0;                 // re-tuning absorbs a uniform offset
        G(i, 0) = x;                   // candidate 0: a linear trend
        G(i, 1) = 1.0 + 0.1*x;         // candidate 1: mostly an offset
        r(i) = 5.0 + 0.7*x;            // offset (absorbed) + 0.7 × candidate 0
    }
    const Eigen::MatrixXd S(n, 0);
    const GapStatistics s = GapStatistics::compute(r, J, S, G);
    EXPECT_NEAR(s.omnibus, 0.49*G.col(0).squaredNorm(), 1e-9);
    EXPECT_EQ(s.omnibusDof, n - 1);
    EXPECT_NEAR(s.size[0], 0.7, 1e-12);
    EXPECT_NEAR(s.deltaChi2[0], s.omnibus, 1e-9);
    // what is left of candidate 1 after the offset is projected out is 0.1 x
    EXPECT_NEAR(s.size[1], 7.0, 1e-9);
    EXPECT_NEAR(s.signatureNorm[1], 0.1*G.col(0).norm(), 1e-9);
    EXPECT_NEAR(s.structuredGap, s.omnibus, 1e-9);

    // Legendre structure basis: orthogonal columns (up to the discrete grid)
    const ChuteObservables o = synthetic(40, 0.0);
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "flowHeight"}, o);
    const Eigen::MatrixXd B = structureBasis(layout, 3);
    ASSERT_EQ(B.cols(), 5);
    const Eigen::MatrixXd gram = B.transpose()*B;
    EXPECT_LT(std::abs(gram(0, 2))/std::sqrt(gram(0, 0)*gram(2, 2)), 0.06);
    EXPECT_NEAR(gram(0, 1), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(B(40, 4), 1.0);
}


namespace
{
class SlipEffect : public Effect
{
public:
    SlipEffect() { name_ = "basalSlip"; probeStep_ = 0.01; separationHint_ = "look at the base"; }
    std::string key(const std::string& kind) const override
    {
        return kind == "muIChuteFoam" ? "constant/muIProperties/slip" : "";
    }
};
} // namespace


TEST(EffectRegistry, CatalogueAndRegistration)
{
    EffectRegistry& registry = EffectRegistry::instance();
    const std::vector<std::string> builtIn =
        {"basalRoughness", "cohesion", "debulking", "dilatancy", "pivNoiseFloor",
         "pivSpatialAveraging", "restitution", "rollingResistance", "sidewallFriction"};
    for (const std::string& name : builtIn) EXPECT_TRUE(registry.found(name)) << name;

    const std::string e = errorOf([&] { registry.create("rollingFriction"); });
    EXPECT_NE(e.find("unknown effect 'rollingFriction'; valid effects: basalRoughness cohesion"
                     " debulking dilatancy pivNoiseFloor pivSpatialAveraging restitution rollingResistance"
                     " sidewallFriction"),
              std::string::npos) << e;

    for (std::string name : {"cohesion", "basalRoughness", "debulking"})
    {
        EXPECT_FALSE(registry.create(name)->expressibleBy("muIChuteFoam")) << name;
    }
    const auto wall = registry.create("sidewallFriction");
    EXPECT_EQ(wall->key("muIChuteFoam"), "constant/muIProperties/wallFriction");
    EXPECT_EQ(wall->key("demChuteFoam"), "constant/granularProperties/wallFriction");
    EXPECT_TRUE(wall->oneSided());
    EXPECT_FALSE(registry.create("restitution")->oneSided());
    // every muIChuteFoam key is a keyword of constant/muIProperties
    for (const std::string& name : registry.names())
    {
        const auto effect = registry.create(name);
        if (!effect->expressibleBy("muIChuteFoam")) continue;
        EXPECT_NO_THROW(chute().get(ContinuumModel::keyword(effect->key("muIChuteFoam")))) << name;
    }

    if (!registry.found("basalSlip"))
    {
        registry.add("basalSlip", [] { return std::unique_ptr<Effect>(new SlipEffect()); });
    }
    EXPECT_EQ(registry.create("basalSlip")->separationHint(), "look at the base");
    EXPECT_THROW(registry.add("basalSlip", [] { return std::unique_ptr<Effect>(new SlipEffect()); }),
                 Error);
}


TEST(SizeSearch, ParabolaMinimumAndInterval)
{
    const SizeFit fit = SizeSearch(30).minimise(
        [](double s) { return 5.0 + (s - 0.3)*(s - 0.3)/(0.01*0.01); }, 0.0, 1.0, 1.0);
    EXPECT_NEAR(fit.size, 0.3, 1e-4);
    EXPECT_NEAR(fit.chi2, 5.0, 1e-3);
    EXPECT_NEAR(fit.lower, 0.29, 1e-3);
    EXPECT_NEAR(fit.upper, 0.31, 1e-3);
    EXPECT_EQ(fit.evaluations, 30);
}


TEST(SizeSearch, NoisyTrialsIntervalHoldsTheTruth)
{
    // a model with sampling noise of its own (m = 2): each trial's run adds its own noise,
    // m/(1 + m) of the gap's per whitened entry, to a measured gap of 1/(1 + m); the
    // effect's signature g gives a 95 % half-width of 20 % of the truth from the gap's
    // noise. The interval fitted to every trial holds the truth in 397 of 400 draws; the
    // parabola through the three best trials, which takes their noise for curvature, in 215
    const int n = 36, draws = 400;
    const double m = 2.0, share = m/(1.0 + m), truth = 0.1;
    const Eigen::VectorXd g = Eigen::VectorXd::Constant(n, 1.96/(0.2*truth)/std::sqrt(double(n)));
    std::mt19937_64 rng(4242);
    std::normal_distribution<double> normal;
    auto draw = [&](double variance)
    {
        Eigen::VectorXd v(n);
        for (int i = 0; i < n; ++i) v(i) = std::sqrt(variance)*normal(rng);
        return v;
    };
    int regression = 0, threeBest = 0;
    std::vector<double> halfWidths;
    for (int k = 0; k < draws; ++k)
    {
        const Eigen::VectorXd measured = truth*g + draw(1.0 - share);
        SizeFit fit = SizeSearch(10).minimise(
            [&](double size) { return (measured - size*g - draw(share)).squaredNorm(); },
            0.0, 2.0*truth, 3.84);
        threeBest += fit.lower <= truth && truth <= fit.upper;
        regressionInterval(fit, 3.84, 0.0, 2.0*truth, share, double(n));
        regression += fit.lower <= truth && truth <= fit.upper;
        halfWidths.push_back(0.5*(fit.upper - fit.lower)/truth);
    }
    std::sort(halfWidths.begin(), halfWidths.end());
    const double median = halfWidths[halfWidths.size()/2];
    std::cout << "held the truth in " << regression << " of " << draws << " (three best: "
              << threeBest << "), median half-width " << median << " of the truth" << std::endl;
    EXPECT_GE(regression, int(0.9*draws));
    // wider than the 0.2 the gap's noise alone gives (the trials' own noise spreads the
    // best of them; measured 0.32), but not the whole range
    EXPECT_GT(median, 0.25);
    EXPECT_LT(median, 0.6);
    EXPECT_LT(threeBest, int(0.8*draws));
}


TEST(MissingEffectStudy, SetUpErrorsComeBeforeAnyRun)
{
    ContinuumModel model(chute());
    const ChuteObservables measured = model.run({});
    const ObservableLayout layout =
        ObservableLayout::forMeasured({"velocity", "temperature", "flowHeight"}, measured);
    ChuteObservables other = measured;
    for (double& u : other.u) u *= 1.01;
    for (double& u : other.pointU) u *= 1.01;
    other.flowHeight *= 1.002;
    const ReplicateNoiseModel noise(layout, measured, other);
    const std::vector<RetuneParameter> retune = {{"constant/muIProperties/muS", 0.002, 0.2, 0.46}};
    const int before = model.runs();

    std::string e = errorOf([&]
        { MissingEffectStudy(model, layout, measured, noise, retune, {"rollingFriction"}); });
    EXPECT_NE(e.find("valid effects: basalRoughness"), std::string::npos) << e;

    StudySettings tight;
    tight.runBudget = 10;
    e = errorOf([&] { MissingEffectStudy(model, layout, measured, noise, retune,
                                         {"rollingResistance", "sidewallFriction"}, tight); });
    EXPECT_NE(e.find("run budget 10 is too small for 2 candidate(s)"), std::string::npos) << e;

    e = errorOf([&] { MissingEffectStudy(model, layout, measured, noise, retune,
                                         {"cohesion", "debulking"}); });
    EXPECT_NE(e.find("none of the candidate effects can be expressed by a muIChuteFoam model"),
              std::string::npos) << e;
    EXPECT_EQ(model.runs(), before);
}


TEST(MissingEffectStudy, StopsAtItsRunBudget)
{
    MuIProperties truth = chute();
    truth.wallFriction = 0.03;
    ContinuumModel truthModel(truth);
    const ChuteObservables a = truthModel.run({});
    ChuteObservables b = a;
    for (std::size_t k = 0; k < b.u.size(); ++k)
    {
        b.u[k] *= 1.0 + 0.01*((k % 2) ? 1 : -1);
        b.T[k] *= 1.0 + 0.03*((k % 3) ? 1 : -1);
    }
    const ObservableLayout layout =
        ObservableLayout::forMeasured({"velocity", "temperature", "flowHeight"}, a, 1.5*d);
    const ReplicateNoiseModel noise(layout, a, b);
    ChuteObservables mean = a;
    ContinuumModel model(chute());
    StudySettings settings;
    settings.nullSamples = 50;
    MissingEffectStudy probe(model, layout, mean, noise,
                             {{"constant/muIProperties/muS", 0.002, 0.2, 0.46}},
                             {"sidewallFriction", "rollingResistance"}, settings);
    settings.runBudget = probe.minimumRuns();
    MissingEffectStudy study(model, layout, mean, noise,
                             {{"constant/muIProperties/muS", 0.002, 0.2, 0.46}},
                             {"sidewallFriction", "rollingResistance"}, settings);
    const int before = model.runs();
    const std::string e = errorOf([&] { study.run(); });
    EXPECT_NE(e.find("exhausted"), std::string::npos) << e;
    EXPECT_EQ(model.runs() - before, settings.runBudget);

    // with room, the wall friction is named and calibrated
    settings.runBudget = 400;
    MissingEffectStudy roomy(model, layout, mean, noise,
                             {{"constant/muIProperties/muS", 0.002, 0.2, 0.46}},
                             {"sidewallFriction", "rollingResistance"}, settings);
    const StudyReport report = roomy.run();
    EXPECT_EQ(report.verdict.kind, "named") << report.verdict.message;
    EXPECT_EQ(report.verdict.effect, "sidewallFriction");
    EXPECT_NEAR(report.fit.size, 0.03, 0.003);
    EXPECT_LT(report.chi2After, 0.2*report.chi2Before);
}


TEST(MissingEffectStudy, WithoutRetuningOrCandidates)
{
    MuIProperties truth = chute();
    truth.pivTemperatureLoss = 0.3;
    ContinuumModel truthModel(truth);
    const ChuteObservables a = truthModel.run({});
    ChuteObservables b = a;
    for (std::size_t k = 0; k < b.u.size(); ++k)
    {
        b.u[k] *= 1.0 + 0.01*((k % 2) ? 1 : -1);
        b.T[k] *= 1.0 + 0.03*((k % 3) ? 1 : -1);
    }
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "temperature"}, a, 1.5*d);
    const ReplicateNoiseModel noise(layout, a, b);
    ContinuumModel model(chute());
    StudySettings settings;
    settings.nullSamples = 50;
    const StudyReport named = MissingEffectStudy(model, layout, a, noise, {},
                                                 {"pivSpatialAveraging"}, settings).run();
    EXPECT_EQ(named.verdict.effect, "pivSpatialAveraging") << named.verdict.message;
    EXPECT_NEAR(named.fit.size, 0.3, 0.01);
    // no candidates: the gap is detected but nothing can be named
    const StudyReport none = MissingEffectStudy(model, layout, a, noise, {}, {}, settings).run();
    EXPECT_EQ(none.verdict.kind, "unexplained") << none.verdict.message;
}
