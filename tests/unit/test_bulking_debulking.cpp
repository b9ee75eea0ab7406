/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of gf::DebulkingTerm (src/bulking/DebulkingTerm.hpp):
    the implicit trapezoidal bed-level step against a hand-computed series,
    absence at k = 0, the exponential refill of a stopped flow, reading
    debulkingRate (units, the law's coefficients winning) and its errors,
    the bulkingModels stage on a hand-made case with the term on.
\*---------------------------------------------------------------------------*/
#include "bulking/BedLevelModel.hpp"
#include "bulking/BulkingModels.hpp"
#include "bulking/DebulkingTerm.hpp"
#include "bulking/FagentsBaloga2006.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace gf;
using gf::test::HasSubstr;

namespace
{
constexpr double d43 = 8.754e-4;   // m

// 2 mm/s of erosion whenever there is flow
class ConstantErosion : public ErosionLaw
{
public:
    std::string type() const override { return "constantErosion"; }
    double erosionRate(const FlowState& f) const override
    {
        return f.velocity > 0.0 && f.thickness > 0.0 ? 2e-3 : 0.0;
    }
    std::vector<std::string> parameterNames() const override { return {"rate"}; }
    double parameter(const std::string&) const override { return 2e-3; }
    void setParameter(const std::string&, double) override {}
    std::pair<double, double> parameterRange(const std::string&) const override { return {0, 1}; }
    std::string parameterUnits(const std::string&) const override { return "m/s"; }
};

// dt 0.1 s: accelerating, accelerating, slowing, slowing, stopped
FlowSeries surge()
{
    FlowSeries s;
    s.time = {0.0, 0.1, 0.2, 0.3, 0.4};
    s.velocity = {0.5, 0.5, 0.5, 0.5, 0.0};
    s.thickness = {0.01, 0.01, 0.01, 0.01, 0.0};
    s.acceleration = {1.0, 1.0, -1.0, -1.0, 0.0};
    s.initialBedLevel = 0.02;
    return s;
}

Dictionary dict(const std::string& text)
{
    Dictionary d = Dictionary::parse(text, "test/postProcessDict");
    d.setD43(d43);
    return d;
}
} // namespace


TEST(DebulkingTerm, handComputedImplicitTrapezoidalSteps)
{
    // k = 5 1/s, dt k/2 = 0.25, E dt/2 = 1e-4 m per half step:
    // e1 = 0 + 2e-4 (nothing bulked yet: no relaxation)         = 2.0e-4
    // e2 = (2e-4 + 2e-4 - 0)/(1 + 0.25)                          = 3.2e-4
    // e3 = (3.2e-4 + 2e-4 - 0.25*3.2e-4)/1.25                    = 3.52e-4
    // e4 = (3.52e-4 + 1e-4 - 0.25*3.52e-4)/1.25  (flow stopped)  = 2.912e-4
    const ConstantErosion law;
    const BedLevelPrediction p = predictBedLevel(law, surge(), DebulkingTerm(5.0));
    ASSERT_EQ(p.erosionDepth.size(), 5u);
    EXPECT_NEAR(p.erosionDepth[0], 0.0, 1e-18);
    EXPECT_NEAR(p.erosionDepth[1], 2.0e-4, 1e-16);
    EXPECT_NEAR(p.erosionDepth[2], 3.2e-4, 1e-16);
    EXPECT_NEAR(p.erosionDepth[3], 3.52e-4, 1e-16);
    EXPECT_NEAR(p.erosionDepth[4], 2.912e-4, 1e-16);
    EXPECT_NEAR(p.maxErosionDepth, 3.52e-4, 1e-16);
    EXPECT_NEAR(p.bedLevel[4], 0.02 - 2.912e-4, 1e-16);
}


TEST(DebulkingTerm, absentAtZeroAndWhileTheFlowAccelerates)
{
    const ConstantErosion law;
    const FlowSeries s = surge();
    const BedLevelPrediction none = predictBedLevel(law, s);
    const BedLevelPrediction zero = predictBedLevel(law, s, DebulkingTerm(0.0));
    EXPECT_NEAR(none.erosionDepth[4], 7e-4, 1e-16);   // 3 full steps of 2e-4 and a half
    for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(zero.erosionDepth[i], none.erosionDepth[i]);

    EXPECT_TRUE(DebulkingTerm().absent());
    const DebulkingTerm d(5.0);
    EXPECT_EQ(d.relaxation({0.5, 1.0, 0.01}), 0.0);    // accelerating: erosion only
    EXPECT_EQ(d.relaxation({0.5, 0.0, 0.01}), 0.0);    // steady
    EXPECT_EQ(d.relaxation({0.5, -0.1, 0.01}), 5.0);   // slowing
    EXPECT_EQ(d.relaxation({0.0, 0.0, 0.0}), 5.0);     // stopped
}


TEST(DebulkingTerm, aStoppedFlowRefillsTheBedExponentiallyAndNeverAboveItsLevel)
{
    // after the flow stops, e_n = e_0 ((1 - k dt/2)/(1 + k dt/2))^n, -> 0, never < 0
    const ConstantErosion law;
    FlowSeries s;
    for (int i = 0; i <= 40; ++i)
    {
        const bool flow = i <= 10;
        s.time.push_back(0.05*i);
        s.velocity.push_back(flow ? 0.5 : 0.0);
        s.thickness.push_back(flow ? 0.01 : 0.0);
        s.acceleration.push_back(0.0);
    }
    const double k = 30.0;   // k dt = 1.5: the implicit step is stable beyond k dt = 2 too
    const BedLevelPrediction p = predictBedLevel(law, s, DebulkingTerm(k));
    // the step into the stop: flowing (k 0, E 2e-3) to stopped (k 30, E 0)
    const double e11 = (1e-3 + 0.025*2e-3)/1.75;
    EXPECT_NEAR(p.erosionDepth[10], 1e-3, 1e-16);
    EXPECT_NEAR(p.erosionDepth[11], e11, 1e-16);
    const double factor = (1.0 - 0.75)/(1.0 + 0.75);
    EXPECT_NEAR(p.erosionDepth[15], e11*std::pow(factor, 4), 1e-16);
    for (double e : p.erosionDepth) EXPECT_GE(e, 0.0);
}


TEST(DebulkingTerm, readFromTheBulkingDictionaryWithUnitsLawCoeffsWin)
{
    const Dictionary bulking = dict("debulkingRate 120 [1/min]; lawCoeffs { debulkingRate 3 [1/s]; }");
    EXPECT_NEAR(DebulkingTerm::read(bulking, dict("")).rate(), 2.0, 1e-12);
    EXPECT_NEAR(DebulkingTerm::read(bulking, bulking.subDict("lawCoeffs")).rate(), 3.0, 1e-12);
    EXPECT_TRUE(DebulkingTerm::read(dict(""), dict("")).absent());
    EXPECT_GF_ERROR(DebulkingTerm::read(dict("debulkingRate -1 [1/s];"), dict("")),
                    HasSubstr("'debulkingRate' = -1 1/s is outside [0, 1e+06] 1/s"));
    EXPECT_GF_ERROR(DebulkingTerm(std::nan("")), HasSubstr("must be >= 0"));
}


TEST(DebulkingTerm, calibrationWithTheTermStillReachesTheObservedMaximumDepth)
{
    FlowSeries s;
    for (int i = 0; i <= 200; ++i)
    {
        const double t = 0.01*i;
        s.time.push_back(t);
        s.velocity.push_back(0.5 + 0.3*std::sin(2*3.14159265358979*t));
        s.thickness.push_back(0.01);
    }
    s.differentiate(0.0);
    FagentsBaloga2006 law(dict("lambda 1.8 [m^-1];"), d43);
    const DebulkingTerm d(4.0);
    const double target = predictBedLevel(law, s, d).maxErosionDepth;
    law.setParameter("lambda", 0.5);
    const ErosionCalibration c = calibrateToMaxDepth(law, s, "lambda", target, d);
    EXPECT_TRUE(c.converged);
    EXPECT_NEAR(c.value, 1.8, 1e-6);
    // without the term the same depth needs a smaller lambda
    FagentsBaloga2006 plain(dict(""), d43);
    EXPECT_LT(calibrateToMaxDepth(plain, s, "lambda", target).value, 1.7);
}


TEST(DebulkingTerm, caseStageCalibratesWithTheTermAndRecordsIt)
{
    const fs::path dir = fs::path(GF_TEST_TMP) / "bulkingDebulkingCase";
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "postProcessing" / "trackBoundary");
    atomicWriteText(dir / "system" / "postProcessDict",
        "bulking\n{\n    models (fagentsBaloga2006);\n    smoothingTime 0 [s];\n    d43 8.754e-4 [m];\n"
        "    debulkingRate 2 [1/s];\n    fagentsBaloga2006Coeffs { fit lambda; }\n}\n");
    // "observed" boundary: lambda 1.1 with the term at 2 1/s, surging flow
    FlowSeries s;
    for (int i = 0; i <= 120; ++i)
    {
        const double t = i/40.0;
        s.time.push_back(t);
        s.velocity.push_back(0.6*(1.0 + 0.35*std::sin(2*3.14159265358979*t/0.6)));
        s.thickness.push_back(0.006);
    }
    const fs::path zonesFile = dir / "postProcessing" / "trackBoundary" / "zones.dat";
    auto writeZones = [&](const FlowSeries& f, const std::vector<double>& erosion)
    {
        DatTable zones({{"time", "s"}, {"substrateTop", "m"}, {"erosionDepth", "m"}, {"flowThickness", "m"},
                        {"flowVelocity", "m/s"}, {"hasFlow", ""}});
        zones.addComment("initialBedLevel 0.03 [m]");
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            zones.addRow({f.time[i], 0.03 - erosion[i], erosion[i], f.thickness[i], f.velocity[i], 1.0});
        }
        zones.write(zonesFile);
    };
    // the truth is driven by the series as the stage reads it back: the switch s follows the
    // sign of dv_f/dt, which rounding in the table can flip at the peaks of v_f
    writeZones(s, std::vector<double>(s.size(), 0.0));
    const FlowSeries read = FlowSeries::fromZones(DatTable::read(zonesFile), 0.0);
    FagentsBaloga2006 truth(dict("lambda 1.1 [m^-1];"), d43);
    const BedLevelPrediction observed = predictBedLevel(truth, read, DebulkingTerm(2.0));
    writeZones(read, observed.erosionDepth);

    const CaseTree tree(dir);
    const std::vector<BulkingModels::Result> results = BulkingModels(tree).run();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_DOUBLE_EQ(results[0].debulking.rate(), 2.0);
    EXPECT_NEAR(results[0].law->parameter("lambda"), 1.1, 1e-6);
    EXPECT_LT(results[0].errors.rms, 1e-8);
    const std::string bed = readTextFile(dir / "postProcessing" / "bulkingModels" / "bedLevel.dat");
    EXPECT_NE(bed.find("# fagentsBaloga2006 debulkingRate 2 [1/s]"), std::string::npos) << bed.substr(0, 400);
}
