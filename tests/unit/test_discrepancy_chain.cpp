/*---------------------------------------------------------------------------*\
Description
    Unit tests of the parts of src/discrepancy that the DEM chain model uses:
    observables read from granularProfiles tables (heights above their own
    base top, the flow height from the samples per bin, the mean of views),
    the model's own sampling noise in the noise of the gap (modelNoise), probe
    sizes given by the study, and the "backwards look-alike" rule of naming.

Usage
    build/tests/test_discrepancy_chain
\*---------------------------------------------------------------------------*/
#include "TestSupport.hpp"

#include "caseDict/Error.hpp"
#include "discrepancy/ContinuumModel.hpp"
#include "discrepancy/EffectAttribution.hpp"
#include "discrepancy/EffectRegistry.hpp"
#include "discrepancy/GapStatistics.hpp"
#include "discrepancy/MissingEffectStudy.hpp"
#include "discrepancy/NullCalibration.hpp"
#include "discrepancy/ReplicateNoiseModel.hpp"
#include "discrepancy/SeedAveragedModel.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>

#include <cmath>
#include <random>

using namespace gf;
using gf::test::expectErrorMatching;
using gf::test::HasSubstr;

namespace
{
constexpr double d = 8.754e-4;

//- A granularProfiles-like PIV table: base top 0.8 mm, 10 bins, samples alternating
//  13000/11000 (vector rows aliasing with bins) and 2000 in the top bin
DatTable pivTable(double uScale)
{
    DatTable t({{"z", "m"}, {"zD43", ""}, {"samples", ""}, {"u", "m/s"}, {"T", "m^2/s^2"}});
    t.addComment("binHeight 0.0008754 [m]");
    t.addComment("baseTop 0.0008 [m]");
    t.addComment("d43 0.0008754 [m]");
    for (int k = 0; k < 10; ++k)
    {
        const double zD43 = k + 0.5;
        const double samples = k < 9 ? (k % 2 ? 11000.0 : 13000.0) : 2000.0;
        t.addRow({0.0008 + zD43*d, zD43, samples, uScale*0.03*zD43, 1e-4*(10 - k)});
    }
    return t;
}

//- Two signatures over n bins: g0 = 1 + 0.1 i, and g1 = sign g0 + lean h, h orthogonal to g0
//  and as long
Eigen::MatrixXd twoSignatures(int n, double sign, double lean)
{
    Eigen::MatrixXd G(n, 2);
    Eigen::VectorXd h(n);
    for (int i = 0; i < n; ++i)
    {
        G(i, 0) = 1.0 + 0.1*i;
        h(i) = std::cos(0.8*i);
    }
    h -= h.dot(G.col(0))/G.col(0).squaredNorm()*G.col(0);
    h *= G.col(0).norm()/h.norm();
    G.col(1) = sign*G.col(0) + lean*h;
    return G;
}

//- A velocity layout of n bins and the null distributions of signatures G (no nuisance, structure
//  S) for the replicate noise of two views that differ by ±2 per bin
struct AlternatingNoise
{
    ObservableLayout layout;
    NullCalibration null;
};

AlternatingNoise alternatingNoise(int n, const Eigen::MatrixXd& G, const Eigen::MatrixXd& S)
{
    ChuteObservables a;
    for (int k = 0; k < n; ++k) { a.z.push_back((k + 0.5)*d); a.u.push_back(1.0); a.T.push_back(1.0); }
    a.flowHeight = (n + 2)*d;
    a.surfaceVelocity = 1.0;
    ChuteObservables b = a;
    for (int k = 0; k < n; ++k) b.u[k] = 1.0 + ((k % 2) ? 2.0 : -2.0);
    const ObservableLayout layout({"velocity"}, a.z);
    const ReplicateNoiseModel noise(layout, a, b);
    return {layout, NullCalibration(noise, Eigen::MatrixXd(n, 0), S, G, 200, 1)};
}

//- Rolling resistance and side-wall friction as candidates whose signatures are
//  twoSignatures(n, sign, lean), with a constant structure basis, no nuisance and the
//  alternating noise
struct TwoCandidates
{
    Eigen::MatrixXd G, none, S;
    AlternatingNoise noise;
    std::unique_ptr<Effect> rolling, wall;
};

TwoCandidates twoCandidates(int n, double sign, double lean)
{
    const Eigen::MatrixXd G = twoSignatures(n, sign, lean);
    Eigen::MatrixXd S(n, 1);
    S.col(0) = Eigen::VectorXd::Ones(n);
    return {G, Eigen::MatrixXd(n, 0), S, alternatingNoise(n, G, S),
            EffectRegistry::instance().create("rollingResistance"),
            EffectRegistry::instance().create("sidewallFriction")};
}

//- A 25° chute 20 d43 deep between walls 10 d43 apart
MuIProperties narrowChute()
{
    MuIProperties p;
    p.slope = 25*3.14159265358979323846/180;
    p.particleDiameter = d;
    p.flowHeight = 20*d;
    p.channelWidth = 10*d;
    return p;
}

} // namespace


TEST(ChuteObservables, GranularProfilesTablesGiveHeightsAboveTheirBase)
{
    const ChuteObservables o = ChuteObservables::fromTable(pivTable(1.0));
    ASSERT_EQ(o.z.size(), 10u);
    EXPECT_NEAR(o.z[0], 0.5*d, 1e-12);             // zD43·d43, not the chute-frame z
    EXPECT_NEAR(o.z[9], 9.5*d, 1e-12);
    // half the bulk level (the median of the lower half, bins 0-4: 13000 11000 13000
    // 11000 13000 -> 13000) = 6500, crossed between 8.5 (13000) and 9.5 (2000) d43
    const double h = (8.5 + (13000.0 - 6500.0)/(13000.0 - 2000.0))*d;
    EXPECT_NEAR(o.flowHeight, h, 1e-9);
    // surface velocity: u half a bin below h, interpolated
    EXPECT_NEAR(o.surfaceVelocity, 0.03*(h/d - 0.5), 1e-9);

    // header lines win over the computed values
    DatTable withHeader = pivTable(1.0);
    withHeader.addComment("flowHeight 0.007 [m]");
    withHeader.addComment("surfaceVelocity 0.25 [m/s]");
    const ChuteObservables w = ChuteObservables::fromTable(withHeader);
    EXPECT_DOUBLE_EQ(w.flowHeight, 0.007);
    EXPECT_DOUBLE_EQ(w.surfaceVelocity, 0.25);
}


TEST(ChuteObservables, MeanOfViews)
{
    const ChuteObservables a = ChuteObservables::fromTable(pivTable(1.0));
    const ChuteObservables b = ChuteObservables::fromTable(pivTable(3.0));
    const ChuteObservables m = ChuteObservables::mean({a, b});
    EXPECT_NEAR(m.u[4], 2.0*a.u[4], 1e-12);
    EXPECT_NEAR(m.surfaceVelocity, 0.5*(a.surfaceVelocity + b.surfaceVelocity), 1e-12);
    EXPECT_NEAR(m.flowHeight, a.flowHeight, 1e-12);

    ChuteObservables shorter = a;
    shorter.z.pop_back();
    shorter.u.pop_back();
    shorter.T.pop_back();
    const ChuteObservables padded = ChuteObservables::mean({shorter, a});
    ASSERT_EQ(padded.z.size(), 10u);
    EXPECT_NEAR(padded.u[8], a.u[8], 1e-12);
    EXPECT_TRUE(std::isnan(padded.u[9]));

    ChuteObservables shifted = a;
    for (double& z : shifted.z) z += 0.5*d;
    expectErrorMatching([&] { ChuteObservables::mean({a, shifted}); }, "different bins \\(bin 0");
}


TEST(ChuteObservables, CrossSlopeProfileBesideEachViewIsReadAveragedAndStacked)
{
    // two views, each with crossSlope.dat beside its profiles (granularProfiles -source dem:
    // the free surface's velocity by the distance from that view's wall)
    const std::filesystem::path dir = gf::test::testDir("discrepancy");
    const auto crossTable = [](double u0)
    {
        DatTable t({{"yWall", "m"}, {"yWallD43", ""}, {"volume", "m^3"}, {"u", "m/s"}});
        for (int k = 0; k < 4; ++k) t.addRow({(k + 0.5)*d, k + 0.5, 1e-9, u0 + 0.01*k});
        return t;
    };
    for (const auto& [view, u0] : {std::pair<std::string, double>{"SV1", 0.30}, {"SV2", 0.34}})
    {
        std::filesystem::create_directories(dir/view);
        pivTable(1.0).write(dir/view/"profiles.dat");
        crossTable(u0).write(dir/view/"crossSlope.dat");
    }
    const ChuteObservables a = ChuteObservables::fromFile(dir/"SV1/profiles.dat");
    const ChuteObservables b = ChuteObservables::fromFile(dir/"SV2/profiles.dat");
    ASSERT_EQ(a.crossY.size(), 4u);
    EXPECT_NEAR(a.crossY[3], 3.5*d, 1e-12);
    const ChuteObservables m = ChuteObservables::mean({a, b});
    ASSERT_EQ(m.crossU.size(), 4u);
    EXPECT_NEAR(m.crossU[2], 0.32 + 0.02, 1e-12);

    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "crossSlope"}, m);
    EXPECT_EQ(layout.block("crossSlope").size, 4u);
    EXPECT_TRUE(layout.block("crossSlope").profile);
    const Eigen::VectorXd v = layout.stack(m);
    EXPECT_NEAR(v(Eigen::Index(layout.block("crossSlope").begin + 1)), 0.33, 1e-12);
    const ChuteObservables back = layout.unstack(v);
    ASSERT_EQ(back.crossU.size(), 4u);
    EXPECT_NEAR(back.crossU[3], m.crossU[3], 1e-12);

    // a view without the file has no cross-slope profile, so neither has the mean;
    // a model without one (the continuum model) is an error naming the file
    std::filesystem::remove(dir/"SV2/crossSlope.dat");
    const ChuteObservables none = ChuteObservables::mean({a, ChuteObservables::fromFile(dir/"SV2/profiles.dat")});
    EXPECT_TRUE(none.crossY.empty());
    expectErrorMatching([&] { layout.stack(none); }, "crossSlope.*crossSlope\\.dat");
    expectErrorMatching([&] { ObservableLayout::forMeasured({"crossSlope"}, none); },
                        "crossSlope.*at least 2 bins");
    // a damaged table names itself
    gf::test::writeFile(dir/"SV2/crossSlope.dat", "# y [m] u [m/s]\n0.001 0.3\n");
    expectErrorMatching([&] { ChuteObservables::fromFile(dir/"SV2/profiles.dat"); }, "yWall");
}


TEST(NoiseModel, ModelNoiseScalesTheGapCovarianceAndItsSimulation)
{
    const ChuteObservables a = ChuteObservables::fromTable(pivTable(1.0));
    ChuteObservables b = a;
    for (std::size_t k = 0; k < b.u.size(); ++k) b.u[k] *= 1.0 + 0.02*((k % 3) - 1.0);
    b.flowHeight *= 1.01;
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "flowHeight"}, a);
    NoiseSettings plain;
    NoiseSettings withModel;
    withModel.modelNoise = 1.0;
    const ReplicateNoiseModel n0(layout, a, b, plain), n1(layout, a, b, withModel);
    const Eigen::MatrixXd c0 = n0.estimate().matrix, c1 = n1.estimate().matrix;
    EXPECT_NEAR((c1 - 2.0*c0).norm()/c0.norm(), 0.0, 1e-12);

    // the simulated noise of the gap has the gap's covariance: (1 + m) Σ
    std::mt19937_64 rng(3);
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(c1.rows(), c1.cols());
    const int samples = 4000;
    for (int s = 0; s < samples; ++s)
    {
        Eigen::VectorXd e;
        n1.simulate(rng, e);
        sum += e*e.transpose()/samples;
    }
    for (Eigen::Index i = 0; i < c1.rows(); ++i)
    {
        EXPECT_NEAR(sum(i, i)/c1(i, i), 1.0, 0.1) << "entry " << i;
    }
}


TEST(MissingEffectStudy, ProbeStepsOfTheStudy)
{
    ContinuumModel model(narrowChute());
    const ChuteObservables measured = model.run({});
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "flowHeight"}, measured);
    ChuteObservables other = measured;
    for (double& u : other.u) u *= 1.01;
    other.flowHeight *= 1.002;
    const ReplicateNoiseModel noise(layout, measured, other);

    StudySettings s;
    s.runBudget = 100;
    s.probeSteps = {{"cohesion", 0.01}};
    expectErrorMatching([&] { MissingEffectStudy(model, layout, measured, noise, {},
                                                 {"sidewallFriction"}, s); },
                        "probeSteps: 'cohesion' is neither a candidate nor a look-alike");
    s.probeSteps = {{"sidewallFriction", 0.0}};
    expectErrorMatching([&] { MissingEffectStudy(model, layout, measured, noise, {},
                                                 {"sidewallFriction"}, s); },
                        "must not be zero");

    // the report carries the probe used; without re-tuning a study of one candidate
    // needs baseline + a probe on each side of zero + 1 runs
    s.probeSteps = {{"sidewallFriction", 0.03}};
    s.calibrationEvaluations = 4;
    s.refineEvaluations = 0;
    MissingEffectStudy study(model, layout, measured, noise, {}, {"sidewallFriction"}, s);
    EXPECT_EQ(study.minimumRuns(), 1 + 2 + 1);
    const StudyReport r = study.run();
    ASSERT_FALSE(r.candidates.empty());
    EXPECT_DOUBLE_EQ(r.candidates.front().probeStep, 0.03);
}


namespace
{
//- A study of `truth` measured by two views of the model's flow that differ per bin by ±2 %
//  in u and ±tSpread in T (velocity, T and flow height compared)
StudyReport twoViewStudy
(
    ContinuumModel& model, const ParameterValues& truth, const std::vector<std::string>& candidates,
    const std::optional<std::vector<std::string>>& lookAlikes, double tSpread, int runBudget = 400
)
{
    const ChuteObservables measured = model.run(truth);
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "temperature", "flowHeight"}, measured);
    ChuteObservables other = measured;
    for (std::size_t k = 0; k < other.u.size(); ++k)
    {
        other.u[k] *= k % 2 ? 1.02 : 0.98;
        other.T[k] *= k % 2 ? 1.0 - tSpread : 1.0 + tSpread;
    }
    for (std::size_t k = 0; k < other.pointU.size(); ++k)
    {
        other.pointU[k] *= k % 2 ? 1.02 : 0.98;
        other.pointT[k] *= k % 2 ? 1.0 - tSpread : 1.0 + tSpread;
    }
    other.flowHeight *= 1.002;
    const ReplicateNoiseModel noise(layout, measured, other);
    StudySettings s;
    s.runBudget = runBudget;
    s.lookAlikes = lookAlikes;
    MissingEffectStudy study(model, layout, measured, noise, {}, candidates, s);
    return study.run();
}

//- The report's note that holds `start` ("" if none)
std::string noteWith(const StudyReport& r, const std::string& start)
{
    for (const std::string& n : r.boundNotes) if (n.find(start) != std::string::npos) return n;
    return std::string();
}
} // namespace


TEST(MissingEffectStudy, LookAlikeOutsideTheCandidatesMakesTheNameAmbiguous)
{
    // a lower restitution scales T as PIV averaging does; with PIV averaging a candidate and
    // restitution not, PIV averaging fits, and so does restitution in its place
    ContinuumModel model(narrowChute());
    const std::string restitution = "constant/muIProperties/restitution";
    const std::string piv = "constant/muIProperties/pivTemperatureLoss";
    auto studyOf = [&](const ParameterValues& truth, const std::optional<std::vector<std::string>>& lookAlikes,
                       int runBudget = 400)
    {
        return twoViewStudy(model, truth, {"sidewallFriction", "pivSpatialAveraging"}, lookAlikes, 0.06, runBudget);
    };
    const ParameterValues lower{{restitution, model.baseline(restitution) - 0.15}};
    const StudyReport seen = studyOf(lower, std::nullopt);
    EXPECT_EQ(seen.verdict.kind, "ambiguous") << seen.verdict.message;
    EXPECT_TRUE(seen.verdict.lookAlike);
    EXPECT_EQ(seen.verdict.effect, "pivSpatialAveraging");
    EXPECT_EQ(seen.verdict.alternative, "restitution");
    EXPECT_TEXT(seen.verdict.message, HasSubstr("outside the candidates restitution"));
    const auto note = noteWith;
    EXPECT_TEXT(note(seen, "restitution in place of pivSpatialAveraging"), HasSubstr("as good a fit"));
    // rolling resistance, not a candidate either, is checked too and cannot
    EXPECT_TEXT(note(seen, "rollingResistance in place of pivSpatialAveraging"), HasSubstr("a worse fit"));

    // none checked: PIV averaging is named, as before look-alikes were
    const StudyReport unchecked = studyOf(lower, std::vector<std::string>{});
    EXPECT_EQ(unchecked.verdict.kind, "named") << unchecked.verdict.message;
    EXPECT_EQ(unchecked.verdict.effect, "pivSpatialAveraging");
    EXPECT_FALSE(unchecked.verdict.lookAlike);

    // a budget that the study fits in but its check does not: the name stands, and says so
    const StudyReport short_ = studyOf(lower, std::nullopt, unchecked.runs + 3);
    EXPECT_EQ(short_.verdict.kind, "named") << short_.verdict.message;
    EXPECT_TEXT(short_.verdict.message, HasSubstr("not checked against the look-alikes outside the candidates"
                                                  " (dilatancy, pivNoiseFloor, restitution, rollingResistance): run budget"));

    // T halved: restitution, at most 0.6 lower (e = 0), lowers T by 36 % only: PIV averaging
    // is named, and the note says why restitution cannot replace it
    const StudyReport halved = studyOf({{piv, 0.5}}, std::nullopt);
    EXPECT_EQ(halved.verdict.kind, "named") << halved.verdict.message;
    EXPECT_EQ(halved.verdict.effect, "pivSpatialAveraging");
    EXPECT_TEXT(note(halved, "restitution in place of pivSpatialAveraging"), HasSubstr("on the bound of its range"));

    // a re-tuned entry is no look-alike (it is fitted already)
    {
        const ChuteObservables measured = model.run({{piv, 0.2}});
        const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "temperature"}, measured);
        ChuteObservables other = measured;
        for (std::size_t k = 0; k < other.pointT.size(); ++k) other.pointT[k] *= k % 2 ? 0.94 : 1.06;
        for (std::size_t k = 0; k < other.T.size(); ++k) other.T[k] *= k % 2 ? 0.94 : 1.06;
        const ReplicateNoiseModel noise(layout, measured, other);
        StudySettings s;
        s.runBudget = 400;
        const double e = model.baseline(restitution);
        MissingEffectStudy study(model, layout, measured, noise, {{restitution, 0.002, e - 0.01, e + 0.01}},
                                 {"pivSpatialAveraging"}, s);
        const StudyReport r = study.run();
        EXPECT_EQ(r.verdict.kind, "named") << r.verdict.message;
        EXPECT_NE(note(r, "rollingResistance in place of"), "") << "the look-alikes were not checked";
        EXPECT_EQ(note(r, "restitution in place of"), "") << r.verdict.message;
    }

    // a candidate cannot be a look-alike
    expectErrorMatching([&] { studyOf(lower, std::vector<std::string>{"pivSpatialAveraging"}); },
                        "lookAlikes: 'pivSpatialAveraging' is a candidate");
}


TEST(MissingEffectStudy, NoiseFloorTellsAnOffsetOfTFromRestitution)
{
    // PIV's noise adds the same T to every bin; a higher restitution scales T. With
    // restitution a candidate, an offset of T (outside the candidates) must not be named
    // restitution when the noise floor is checked as a look-alike, and a higher restitution
    // must still be named: the floor fits it worse (T is 3x smaller at the free surface)
    ContinuumModel model(narrowChute());
    const std::string restitution = "constant/muIProperties/restitution";
    const std::string floorKey = "constant/muIProperties/pivNoiseFloor";
    // T's replicates 30 % apart, the velocity's 4 %
    auto studyOf = [&](const ParameterValues& truth, const std::optional<std::vector<std::string>>& lookAlikes)
    {
        return twoViewStudy(model, truth, {"sidewallFriction", "restitution"}, lookAlikes, 0.15);
    };
    const auto note = noteWith;
    const ChuteObservables base = model.run({});
    const double maxT = *std::max_element(base.T.begin(), base.T.end());
    const double gd = 9.81*narrowChute().get("particleDiameter");

    const StudyReport raised = studyOf({{restitution, model.baseline(restitution) + 0.1}}, std::nullopt);
    EXPECT_EQ(raised.verdict.kind, "named") << raised.verdict.message;
    EXPECT_EQ(raised.verdict.effect, "restitution");
    EXPECT_TEXT(note(raised, "pivNoiseFloor in place of restitution"), HasSubstr("a worse fit"));
    // restitution changes T alone in this model: the name says so
    EXPECT_EQ(raised.verdict.changesAlone, "temperature");
    EXPECT_TEXT(raised.verdict.message, HasSubstr("named on temperature alone: restitution changes nothing else"));
    const StudyReport wall = studyOf({{"constant/muIProperties/wallFriction", 0.03}}, std::nullopt);
    EXPECT_EQ(wall.verdict.kind, "named") << wall.verdict.message;
    EXPECT_EQ(wall.verdict.changesAlone, "");
    EXPECT_EQ(wall.verdict.message.find("alone:"), std::string::npos) << wall.verdict.message;

    // an offset of a tenth and a quarter of the largest T: at this noise restitution leaves
    // structure in T ("partly"); never a plain name (the noisier blind sweeps, where the two
    // fit alike, are BlindRange.EffectsOutsideTheCatalogueAreNeverNamed's last class)
    for (double share : {0.1, 0.25})
    {
        const StudyReport seen = studyOf({{floorKey, share*maxT/gd}}, std::nullopt);
        EXPECT_NE(seen.verdict.kind, "named") << share << ": " << seen.verdict.message;
    }

    // the floor is a look-alike only: as a candidate it is refused, saying why and what to do
    const ChuteObservables measured = model.run({});
    const ObservableLayout layout = ObservableLayout::forMeasured({"velocity", "temperature"}, measured);
    ChuteObservables other = measured;
    for (std::size_t k = 0; k < other.T.size(); ++k) other.T[k] *= k % 2 ? 0.94 : 1.06;
    const ReplicateNoiseModel noise(layout, measured, other);
    expectErrorMatching([&] { MissingEffectStudy(model, layout, measured, noise, {}, {"restitution", "pivNoiseFloor"},
                                                 StudySettings()); },
                        "candidates: 'pivNoiseFloor' is a look-alike only .*still bed.*constant/muIProperties/pivNoiseFloor");
}


TEST(EffectAttribution, BackwardsLookAlikeIsUnexplained)
{
    // the gap is -3 g0: rollingResistance run backwards. The second signature leans the
    // other way, g1 = -g0 + 0.6 h (h orthogonal to g0, as long), so sidewallFriction fits
    // it with a positive size and explains 1/1.36 = 74 % of it: eligible, but it must not
    // be named, as the backwards look-alike fits clearly better
    // null distributions of the noise of two views that differ by ±2 per bin
    const TwoCandidates t = twoCandidates(12, -1.0, 0.6);
    const Eigen::MatrixXd& G = t.G;
    const GapStatistics stats = GapStatistics::compute(-3.0*G.col(0), t.none, t.S, G);
    const ObservableLayout& layout = t.noise.layout;
    const NullCalibration& null = t.noise.null;
    const auto& rolling = t.rolling;
    const auto& wall = t.wall;
    std::vector<CandidateScore> scores;
    const Verdict v = EffectAttribution(AttributionSettings())
        .decide(stats, null, {rolling.get(), wall.get()}, {"a", "b"}, layout, scores);
    ASSERT_EQ(scores.size(), 2u);
    EXPECT_FALSE(scores[0].signOk);
    EXPECT_TRUE(scores[1].eligible);
    EXPECT_NEAR(scores[1].deltaChi2/scores[0].deltaChi2, 1.0/1.36, 1e-9);
    EXPECT_EQ(v.kind, "unexplained") << v.message;
    EXPECT_TEXT(v.message, HasSubstr("rollingResistance with a size of the wrong sign"));
}


TEST(EffectAttribution, LaterStepKeepsTheFirstStepsFamily)
{
    // a forward selection's later step tests fewer candidates; α is still shared over the
    // first step's K (`family`), or a third effect fitted to what two fits left would pass a
    // test twice as lax as the first (cases/muIChute/blind on a 27° chute: side-wall friction
    // 0.0075 added after rolling resistance + restitution, p 0.0045 against α/1)
    const TwoCandidates t = twoCandidates(12, 1.0, 0.6);
    const double alpha = AttributionSettings().significance;
    const auto decide = [&](double scale, std::size_t family, std::vector<CandidateScore>& scores)
    {
        const GapStatistics stats = GapStatistics::compute(scale*t.G.col(0), t.none, t.S, t.G);
        return EffectAttribution(AttributionSettings()).decide(stats, t.noise.null, {t.rolling.get(), t.wall.get()},
                                                               {"a", "b"}, t.noise.layout, scores, {}, {}, family);
    };
    // the gap whose rolling-resistance p lies between α/6 and α/2 ...
    double scale = 0.0;
    std::vector<CandidateScore> scores;
    for (double s = 0.2; s < 20.0 && scale == 0.0; s *= 1.02)
    {
        decide(s, 0, scores);
        // ... and a lead over the other that names it at α/2
        const bool leads = scores[0].deltaChi2 - scores[1].deltaChi2 >= AttributionSettings().beatMargin;
        if (scores[0].pValue < 0.5*alpha && scores[0].pValue > alpha/6.0 && leads) scale = s;
    }
    ASSERT_GT(scale, 0.0) << "no gap with p between alpha/6 and alpha/2 and a lead of beatMargin";
    const Verdict two = decide(scale, 0, scores);
    EXPECT_EQ(two.kind, "named") << two.message;
    EXPECT_EQ(two.effect, "rollingResistance");
    std::vector<CandidateScore> six;
    const Verdict strict = decide(scale, 6, six);
    EXPECT_NE(strict.kind, "named") << strict.message;
    EXPECT_DOUBLE_EQ(six[0].pValue, scores[0].pValue);
    EXPECT_FALSE(six[0].significant);
    // a family no larger than the candidates given changes nothing
    std::vector<CandidateScore> same;
    EXPECT_EQ(decide(scale, 2, same).kind, "named");
    EXPECT_DOUBLE_EQ(same[0].detectableSize, scores[0].detectableSize);
}


TEST(EffectAttribution, NoisyModelNamesParallelLookAlikeWhenTheResidualsDifferBeyondTheirNoise)
{
    // two nearly parallel signatures (cosine 0.99): g1 = g0 + 0.14 h, h orthogonal to g0. The
    // gap is s g0. The rolling-resistance fit leaves nothing, the wall fit s²|g0|²(1 - cos²).
    // For a model with sampling noise of its own (runnerMustFit off) the cosine alone made
    // this "ambiguous"; with decisiveLead the lead names the better fit once it exceeds 3
    // standard deviations of the two residual χ² (each 2n + 4λ), and only then
    const TwoCandidates t = twoCandidates(12, 1.0, 0.14);
    const Eigen::MatrixXd& G = t.G;
    const Eigen::MatrixXd& none = t.none;
    const Eigen::MatrixXd& S = t.S;
    const ObservableLayout& layout = t.noise.layout;
    const NullCalibration& null = t.noise.null;
    const auto& rolling = t.rolling;
    const auto& wall = t.wall;

    const auto decide = [&](double scale, bool runnerMustFit, double decisiveLead)
    {
        const GapStatistics stats = GapStatistics::compute(scale*G.col(0), none, S, G);
        AttributionSettings settings;
        settings.runnerMustFit = runnerMustFit;
        settings.decisiveLead = decisiveLead;
        std::vector<CandidateScore> scores;
        return EffectAttribution(settings).decide(stats, null, {rolling.get(), wall.get()}, {"a", "b"},
                                                  layout, scores);
    };
    // a large gap: |s g0|² = 2.5e4, the wall fit leaves 2.5e4 (1 - 0.990²) ≈ 490, sd ≈ 44
    const Verdict large = decide(30.0, false, 3.0);
    EXPECT_EQ(large.kind, "named") << large.message;
    EXPECT_EQ(large.effect, "rollingResistance");
    EXPECT_GT(large.leadSigmas, 8.0);
    EXPECT_LT(large.leadSigmas, 14.0);
    EXPECT_TEXT(large.message, HasSubstr("standard deviations of the two fits' residual χ²"));
    EXPECT_EQ(decide(30.0, false, 0.0).kind, "ambiguous");     // the rule off: the cosine decides
    EXPECT_EQ(decide(30.0, true, 3.0).kind, "ambiguous");      // a deterministic model: unchanged
    // a gap 5x smaller: the lead (≈ 20) is within 3 standard deviations (≈ 11)
    const Verdict small = decide(6.0, false, 3.0);
    EXPECT_EQ(small.kind, "ambiguous") << small.message;
    EXPECT_GT(small.leadSigmas, 0.5);
    EXPECT_LT(small.leadSigmas, 3.0);
    EXPECT_TEXT(small.message, HasSubstr("3 needed"));
}


TEST(NoiseModel, TwoExperimentsAreIndependentBlocksEachOfItsOwnNoise)
{
    // the noise of a designed second experiment is estimated from its own views; the two
    // measurements are independent, so Σ is block diagonal
    const ChuteObservables a = ChuteObservables::fromTable(pivTable(1.0));
    ChuteObservables b = a;
    for (std::size_t k = 0; k < b.u.size(); ++k) b.u[k] *= 1.0 + 0.02*((k % 3) - 1.0);
    ChuteObservables c = a, e = a;
    for (std::size_t k = 0; k < e.u.size(); ++k) e.u[k] *= 1.0 + 0.2*((k % 2) - 0.5);
    const ObservableLayout la = ObservableLayout::forMeasured({"velocity"}, a);
    const ObservableLayout both = ObservableLayout::combine({"", "wide"}, {la, la});
    std::vector<std::unique_ptr<NoiseModel>> parts;
    parts.push_back(std::make_unique<ReplicateNoiseModel>(la, a, b, NoiseSettings()));
    parts.push_back(std::make_unique<ReplicateNoiseModel>(la, c, e, NoiseSettings()));
    const Eigen::MatrixXd first = parts[0]->estimate().matrix, second = parts[1]->estimate().matrix;
    const ExperimentsNoiseModel joint(both, std::move(parts));
    const NoiseCovariance cov = joint.estimate();
    const Eigen::Index n = Eigen::Index(la.size());
    EXPECT_NEAR((cov.matrix.topLeftCorner(n, n) - first).norm(), 0.0, 1e-15);
    EXPECT_NEAR((cov.matrix.bottomRightCorner(n, n) - second).norm(), 0.0, 1e-15);
    EXPECT_EQ(cov.matrix.topRightCorner(n, n).norm(), 0.0);
    EXPECT_GT(second.trace(), 2.0*first.trace());   // the second pair differs more
    std::mt19937_64 rng(5);
    Eigen::VectorXd noise;
    joint.simulate(rng, noise);
    EXPECT_EQ(noise.size(), 2*n);
}


namespace
{
//- A model whose velocity is its seed entry plus a parameter: which runs a wrapper makes
class SeedEcho : public Model
{
public:
    std::string kind() const override { return "demChuteFoam"; }
    double baseline(const std::string& key) const override
    {
        if (key == "system/controlDict/randomSeed") return 1001;
        if (key == "constant/granularProperties/wallFriction") return 0.05;
        throw Error("no entry " + key);
    }
    std::vector<ParameterValues> asked;

protected:
    ChuteObservables evaluate(const ParameterValues& values) override
    {
        asked.push_back(values);
        const auto seed = values.find("system/controlDict/randomSeed");
        ChuteObservables o;
        o.z = {0.001, 0.002};
        const double u = (seed == values.end() ? 1001.0 : seed->second) + values.at("constant/granularProperties/wallFriction");
        o.u = {u, u};
        o.T = {1.0, 1.0};
        o.flowHeight = 0.0025;
        return o;
    }
};
} // namespace


TEST(SeedAveragedModel, RunsEverySeedAndAveragesTheirObservables)
{
    SeedEcho inner;
    SeedAveragedModel seeds(inner, "system/controlDict/randomSeed", {1001, 1003});
    const ChuteObservables o = seeds.run({{"constant/granularProperties/wallFriction", 0.09}});
    ASSERT_EQ(inner.asked.size(), 2u);
    // the model case's own seed is not written: its runs are the runs made without seeds
    EXPECT_EQ(inner.asked[0].count("system/controlDict/randomSeed"), 0u);
    EXPECT_EQ(inner.asked[1].at("system/controlDict/randomSeed"), 1003.0);
    EXPECT_DOUBLE_EQ(o.u[0], 1002.09);
    EXPECT_EQ(seeds.runs(), 1);
    EXPECT_EQ(inner.runs(), 2);
    expectErrorMatching([&] { SeedAveragedModel(inner, "system/controlDict/randomSeed", {7, 7}); },
                                  "listed twice");
    expectErrorMatching([&] { SeedAveragedModel(inner, "system/controlDict/seed", {7}); },
                                  "no entry");
}

