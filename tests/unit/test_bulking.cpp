/*---------------------------------------------------------------------------*\
Description
    Known-answer tests of src/bulking: Bernard et al. 2014 (eqs 7-9) and
    Fagents & Baloga 2006 (eqs 10-12) against hand-computed rates; the
    run-time selection table (sorted names, unknown names listed, a law added
    by a user); integration of the bed level; the calibration of lambda, v_s
    and D to a maximum erosion depth generated with known values; the
    flow series read from a zones table; the bulkingModels stage on a
    hand-made case.
\*---------------------------------------------------------------------------*/
#include "bulking/BedLevelModel.hpp"
#include "bulking/Bernard2014.hpp"
#include "bulking/BulkingModels.hpp"
#include "bulking/ErosionLaw.hpp"
#include "bulking/FagentsBaloga2006.hpp"
#include "bulking/FlowSeries.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using namespace gf;

namespace
{
constexpr double d43 = 8.754e-4;   // m

Dictionary dict(const std::string& text)
{
    Dictionary d = Dictionary::parse(text, "test/postProcessDict");
    d.setD43(d43);
    return d;
}

// A flow front passing the column: v_f and h rise to a peak and decay
FlowSeries frontSeries()
{
    FlowSeries s;
    for (int i = 0; i <= 400; ++i)
    {
        const double t = 0.01*i;
        const double shape = (t/0.5)*std::exp(1.0 - t/0.5);
        s.time.push_back(t);
        s.velocity.push_back(0.8*shape);
        s.thickness.push_back(0.012*std::sqrt(shape));
    }
    s.initialBedLevel = 0.03;
    s.differentiate(0.0);
    return s;
}

// An erosion law a user adds: a constant rate while the flow moves
class ConstantRate : public ErosionLaw
{
public:
    ConstantRate(const Dictionary& coeffs, double) : rate_(coeffs.lookupOrDefault<double>("rate", 1e-3)) {}
    std::string type() const override { return "constantRate"; }
    double erosionRate(const FlowState& f) const override { return f.velocity > 0 ? rate_ : 0.0; }
    std::vector<std::string> parameterNames() const override { return {"rate"}; }
    double parameter(const std::string&) const override { return rate_; }
    void setParameter(const std::string&, double v) override { rate_ = v; }
    std::pair<double, double> parameterRange(const std::string&) const override { return {1e-6, 1.0}; }
    std::string parameterUnits(const std::string&) const override { return "m/s"; }
private:
    double rate_;
};

} // namespace


TEST(Bernard2014, handComputedRates)
{
    const Bernard2014 law(dict("entrainmentDistance 2e-4 [m];"), d43);
    // t_er = 0.5/2 + (8.754e-4 - 2e-4)/0.5 = 0.2513508 s; rate = d43/t_er
    EXPECT_NEAR(law.erosionRate({0.5, 2.0, 0.01}), 0.00348278183319886, 1e-15);
    // decelerating: t_er = -0.25 + 0.0013508 = -0.2486492 s: deposition
    EXPECT_NEAR(law.erosionRate({0.5, -2.0, 0.01}), -0.0035206226281846074, 1e-15);
    // no flow, no thickness, no acceleration: nothing happens
    EXPECT_EQ(law.erosionRate({0.0, 2.0, 0.01}), 0.0);
    EXPECT_EQ(law.erosionRate({0.5, 2.0, 0.0}), 0.0);
    EXPECT_EQ(law.erosionRate({0.5, 0.0, 0.01}), 0.0);
    // t_er -> 0 (a = -v^2/(d43 - D)): the rate is capped at v_f
    const double singular = -0.25/(d43 - 2e-4);
    EXPECT_NEAR(std::abs(law.erosionRate({0.5, singular*1.0001, 0.01})), 0.5, 1e-12);
    EXPECT_THROW(Bernard2014(dict("entrainmentDistance 1e-3 [m];"), d43), Error);   // D >= d43
    EXPECT_THROW(Bernard2014(dict(""), 0.0), Error);                                // no d43
}

TEST(FagentsBaloga2006, handComputedRatesWithThePapersDensities)
{
    const FagentsBaloga2006 law(dict(""), d43);
    EXPECT_DOUBLE_EQ(law.parameter("lambda"), 1.8);
    EXPECT_DOUBLE_EQ(law.parameter("vs"), 0.004);
    const FlowState flow{0.5, 0.0, 0.01};
    // B = 1.8*0.5*0.01*(1600.43-1475.49)/(1600.43-1500.48); D = -0.004*(1475.49-1.23)/(2500-1.23)
    EXPECT_NEAR(law.bulking(flow), 0.01125022511255628, 1e-16);
    EXPECT_NEAR(law.debulking(), -0.002359977108737499, 1e-16);
    EXPECT_NEAR(law.erosionRate(flow), 0.00444512400190939, 1e-16);   // eps = 0.5
    EXPECT_EQ(law.erosionRate({0.0, 0.0, 0.01}), 0.0);
    EXPECT_EQ(law.erosionRate({0.5, 0.0, 0.0}), 0.0);

    // densities and eps from the dictionary
    const FagentsBaloga2006 custom(dict("lambda 1 [m^-1]; vs 0.01 [m/s]; fermi 1;"
                                        "densities { rho 1400 [kg/m^3]; rhoMax 1600 [kg/m^3]; rho0 1500 [kg/m^3]; }"), d43);
    EXPECT_NEAR(custom.erosionRate(flow), 1.0*0.5*0.01*200.0/100.0, 1e-16);
    const FagentsBaloga2006 settling(dict("fermi 0; vs 0.01 [m/s]; rhoS 2650 [kg/m^3]; rhoAir 0 [kg/m^3];"), d43);
    EXPECT_NEAR(settling.erosionRate(flow), -0.01*1475.49/2650.0, 1e-16);

    EXPECT_THROW(FagentsBaloga2006(dict("fermi 1.5;"), d43), Error);
    EXPECT_THROW(FagentsBaloga2006(dict("rhoMax 1400 [kg/m^3];"), d43), Error);
    EXPECT_THROW(FagentsBaloga2006(dict("lambda 1.8 [m/s];"), d43), Error);   // wrong dimension
}

TEST(ErosionLaw, selectionTableIsSortedAndUnknownNamesListTheValidOnes)
{
    const std::vector<std::string> names = ErosionLaw::names();
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
    EXPECT_NE(std::find(names.begin(), names.end(), "bernard2014"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "fagentsBaloga2006"), names.end());
    EXPECT_EQ(ErosionLaw::New("bernard2014", dict(""), d43)->type(), "bernard2014");
    try
    {
        ErosionLaw::New("bernard2016", dict(""), d43);
        FAIL() << "no error for an unknown erosion law";
    }
    catch (const Error& e)
    {
        std::string valid;
        for (const std::string& n : ErosionLaw::names()) valid += (valid.empty() ? "" : " ") + n;
        EXPECT_NE(std::string(e.what()).find("unknown erosion law 'bernard2016'; valid laws: " + valid),
                  std::string::npos) << e.what();
    }
}

TEST(ErosionLaw, aUserRegisteredLawIsSelectableByName)
{
    static ErosionLaw::Registrar<ConstantRate> registerConstantRate("constantRate");
    const auto law = ErosionLaw::New("constantRate", dict("rate 2e-3;"), d43);
    EXPECT_EQ(law->type(), "constantRate");
    EXPECT_DOUBLE_EQ(law->erosionRate({1.0, 0.0, 0.01}), 2e-3);
    const std::vector<std::string> names = ErosionLaw::names();
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
    EXPECT_NE(std::find(names.begin(), names.end(), "constantRate"), names.end());
}

TEST(BedLevelModel, integratesTheRateOverTime)
{
    FlowSeries s;
    s.time = {0.0, 0.1, 0.3, 0.6, 1.0};
    s.velocity = {0.5, 0.5, 0.5, 0.5, 0.5};
    s.thickness = {0.01, 0.01, 0.01, 0.01, 0.01};
    s.initialBedLevel = 0.02;
    s.differentiate(0.0);
    const FagentsBaloga2006 law(dict(""), d43);
    const BedLevelPrediction p = predictBedLevel(law, s);
    EXPECT_NEAR(p.erosionDepth.back(), 0.00444512400190939*1.0, 1e-15);
    EXPECT_NEAR(p.erosionDepth[2], 0.00444512400190939*0.3, 1e-15);
    EXPECT_NEAR(p.bedLevel.back(), 0.02 - 0.00444512400190939, 1e-15);
    EXPECT_NEAR(p.maxErosionDepth, 0.00444512400190939, 1e-15);

    s.observedErosion = {0.0, 0.0, 0.0, 0.0, 0.0};
    const BedLevelErrors e = predictionErrors(p, s);
    double sum = 0;
    for (double d : p.erosionDepth) sum += d*d;
    EXPECT_NEAR(e.rms, std::sqrt(sum/5), 1e-15);
    EXPECT_NEAR(e.maxDepthError, 0.00444512400190939, 1e-15);
}

TEST(BedLevelModel, calibrationReproducesTheMaximumDepthItWasGeneratedFrom)
{
    const FlowSeries s = frontSeries();
    // lambda, with v_s given
    {
        FagentsBaloga2006 truth(dict("lambda 1.3 [m^-1]; vs 0.004 [m/s];"), d43);
        const double target = predictBedLevel(truth, s).maxErosionDepth;
        ASSERT_GT(target, 1e-3);
        FagentsBaloga2006 law(dict("vs 0.004 [m/s];"), d43);   // starts from the paper's 1.8
        const ErosionCalibration c = calibrateToMaxDepth(law, s, "lambda", target);
        EXPECT_TRUE(c.converged);
        EXPECT_NEAR(c.value, 1.3, 1.3e-7);
        EXPECT_NEAR(c.maxDepth, target, 1e-10);
        EXPECT_DOUBLE_EQ(law.parameter("lambda"), c.value);
    }
    // v_s, with lambda given
    {
        FagentsBaloga2006 truth(dict("lambda 0.95 [m^-1]; vs 0.008 [m/s];"), d43);
        const double target = predictBedLevel(truth, s).maxErosionDepth;
        FagentsBaloga2006 law(dict("lambda 0.95 [m^-1];"), d43);
        const ErosionCalibration c = calibrateToMaxDepth(law, s, "vs", target);
        EXPECT_TRUE(c.converged);
        EXPECT_NEAR(c.value, 0.008, 0.008*1e-6);
        EXPECT_NEAR(c.maxDepth, target, 1e-10);
    }
    // Bernard's D
    {
        Bernard2014 truth(dict("entrainmentDistance 3e-4 [m];"), d43);
        const double target = predictBedLevel(truth, s).maxErosionDepth;
        ASSERT_GT(target, 0.0);
        Bernard2014 law(dict(""), d43);
        const ErosionCalibration c = calibrateToMaxDepth(law, s, "entrainmentDistance", target);
        EXPECT_TRUE(c.converged);
        EXPECT_NEAR(c.value, 3e-4, 1e-9);
        EXPECT_NEAR(c.maxDepth, target, 1e-10);
    }
    // a depth out of reach: not converged, the closest value kept
    {
        Bernard2014 law(dict(""), d43);
        const ErosionCalibration c = calibrateToMaxDepth(law, s, "entrainmentDistance", 10.0);
        EXPECT_FALSE(c.converged);
        EXPECT_NEAR(c.value, 0.999*d43, 1e-12);
    }
}

TEST(FlowSeries, accelerationAndZonesTable)
{
    FlowSeries s;
    s.time = {0, 0.1, 0.2, 0.4};
    s.velocity = {0.1, 0.3, 0.5, 0.9};
    s.thickness = {0.01, 0.01, 0.01, 0.01};
    s.differentiate(0.0);
    for (double a : s.acceleration) EXPECT_NEAR(a, 2.0, 1e-12);
    s.time = {0, 0.1, 0.1, 0.4};
    EXPECT_THROW(s.differentiate(0.0), Error);

    DatTable zones({{"time", "s"}, {"erosionDepth", "m"}, {"flowThickness", "m"}, {"flowVelocity", "m/s"},
                    {"hasFlow", ""}});
    zones.addComment("initialBedLevel 0.014 [m]");
    zones.addRow({0.0, 0.0, 0.0, 0.0, 0.0});
    zones.addRow({0.1, 0.001, 0.005, std::nan(""), 1.0});
    zones.addRow({0.2, 0.002, 0.006, 0.4, 1.0});
    const FlowSeries z = FlowSeries::fromZones(zones, 0.0);
    EXPECT_DOUBLE_EQ(z.initialBedLevel, 0.014);
    EXPECT_EQ(z.velocity[1], 0.0);     // nan velocity: no flow
    EXPECT_EQ(z.thickness[1], 0.0);
    EXPECT_DOUBLE_EQ(z.velocity[2], 0.4);
    EXPECT_DOUBLE_EQ(z.maxObservedErosion(), 0.002);

    DatTable noBed({{"time", "s"}, {"erosionDepth", "m"}, {"flowThickness", "m"}, {"flowVelocity", "m/s"}});
    noBed.addRow({0.0, 0.0, 0.0, 0.0});
    noBed.addRow({0.1, 0.0, 0.0, 0.0});
    EXPECT_THROW(FlowSeries::fromZones(noBed, 0.0), Error);
}

TEST(BulkingModels, caseStageCalibratesPredictsAndWrites)
{
    const fs::path dir = fs::path(GF_TEST_TMP) / "bulkingModelsCase";
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "dem");
    fs::create_directories(dir / "postProcessing" / "trackBoundary");
    atomicWriteText(dir / "dem" / "chuteGeometry", "flowD43 8.754e-4 [m];\n");
    atomicWriteText(dir / "system" / "postProcessDict",
        "bulking\n{\n    models (fagentsBaloga2006 bernard2014);\n    smoothingTime 0 [s];\n"
        "    fagentsBaloga2006Coeffs { fit lambda; vs 0.004 [m/s]; }\n}\n");
    // "observed" boundary generated by Fagents & Baloga with lambda = 1.1
    FlowSeries s = frontSeries();
    FagentsBaloga2006 truth(dict("lambda 1.1 [m^-1];"), d43);
    const BedLevelPrediction observed = predictBedLevel(truth, s);
    DatTable zones({{"time", "s"}, {"substrateTop", "m"}, {"erosionDepth", "m"}, {"flowThickness", "m"},
                    {"flowVelocity", "m/s"}, {"hasFlow", ""}});
    zones.addComment("initialBedLevel 0.03 [m]");
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        zones.addRow({s.time[i], 0.03 - observed.erosionDepth[i], observed.erosionDepth[i], s.thickness[i],
                      s.velocity[i], s.velocity[i] > 0 ? 1.0 : 0.0});
    }
    zones.write(dir / "postProcessing" / "trackBoundary" / "zones.dat");

    CaseTree tree(dir);
    const BulkingModels stage(tree);
    const std::vector<BulkingModels::Result> results = stage.run();
    ASSERT_EQ(results.size(), 2u);
    EXPECT_EQ(results[0].name, "fagentsBaloga2006");
    ASSERT_TRUE(results[0].calibration);
    EXPECT_NEAR(results[0].law->parameter("lambda"), 1.1, 1e-6);
    EXPECT_LT(results[0].errors.rms, 1e-8);
    EXPECT_NEAR(results[0].errors.maxDepthError, 0.0, 1e-9);
    ASSERT_TRUE(results[1].calibration);
    EXPECT_EQ(results[1].calibration->parameter, "entrainmentDistance");

    const DatTable bed = DatTable::read(dir / "postProcessing" / "bulkingModels" / "bedLevel.dat");
    EXPECT_EQ(bed.rows(), s.size());
    EXPECT_TRUE(bed.hasColumn("fagentsBaloga2006BedLevel"));
    EXPECT_TRUE(bed.hasColumn("bernard2014BedLevel"));
    EXPECT_NEAR(bed.column("observedBedLevel")[200], 0.03 - observed.erosionDepth[200], 1e-9);
    const std::string errors = readTextFile(dir / "postProcessing" / "bulkingModels" / "errors.dat");
    EXPECT_TRUE(std::regex_search(errors, std::regex("\nfagentsBaloga2006 lambda 1\\.1\\d* m\\^-1 1 1 ")))
        << errors;
    const std::string script = readTextFile(dir / "postProcessing" / "bulkingModels" / "bulkingModels.gp");
    EXPECT_NE(script.find("lc rgb 'blue'"), std::string::npos);
    EXPECT_NE(script.find("dt 3"), std::string::npos);

    // an unknown law in `models` names the dictionary and lists the valid laws
    atomicWriteText(dir / "system" / "postProcessDict", "bulking { models (fagentsBaloga2006 bulldozer); }\n");
    try
    {
        BulkingModels again(tree);
        FAIL() << "no error for an unknown law";
    }
    catch (const Error& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("postProcessDict"), std::string::npos) << what;
        EXPECT_NE(what.find("unknown erosion law 'bulldozer'; valid laws: bernard2014"), std::string::npos) << what;
    }
}
