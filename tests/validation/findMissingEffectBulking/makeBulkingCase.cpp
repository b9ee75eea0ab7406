/*---------------------------------------------------------------------------*\
Description
    Test helper for findMissingEffect with model kind bulkingModels: writes
    synthetic erodible-bed cases with a known hidden debulking term and
    checks the study's report against it.

      make ROOT [SEED]
          ROOT/model      the model case: system/postProcessDict (bulking:
                          fagentsBaloga2006, lambda 1.8 m^-1, no debulking) and
                          system/findMissingEffectDict (kind bulkingModels,
                          observables (boundaryTrace), candidates debulking,
                          rollingResistance, sidewallFriction; lambda re-tuned)
          ROOT/hidden     the measured case: postProcessing/trackBoundary/SV1
                          and SV2/zones.dat, dem/chuteGeometry; the truth is
                          the law with lambda 1.85 and debulkingRate 1.5 1/s
          ROOT/null       the same with debulkingRate 0
          SEED (default 11): noise of SV1 of hidden; SV2 SEED + 1, null SEED + 10, + 11
          ROOT/badColumn  as hidden, SV2 without the erosionDepth column
          ROOT/badTimes   as hidden, SV2 at other times
      check CASE debulking|none MODEL
          CASE/postProcessing/findMissingEffect/report.json: the verdict;
          for debulking the fitted rate within 20 % of the truth and the
          truth inside its interval, the structured gap fallen by >= 50 %, MODEL.withDebulking written with
          the fitted rate in [1/s]; rollingResistance listed as not
          expressible; trace.dat with one row per frame. Prints the numbers.

    The drive is the surging front of tests/unit/test_discrepancy_bulking.cpp
    (v_f = 0.6 m/s (1 - e^(-t/0.2 s)) (1 + 0.35 sin 2 pi t/0.6 s), h = 6 mm
    likewise, 40 Hz over 3 s), the same in both views. Each view's erosion
    depth gets its own noise (seed per view), 0.3 mm + 2 % of the depth,
    AR(1) with rho = 0.8 per frame. The hidden rate is about twice the
    detectable size the study reports on the null case (0.77 1/s, blind
    replicate test; this null case reports its own in report.json).

Usage
    makeBulkingCase make /tmp/b
    findMissingEffect -case /tmp/b/hidden -model /tmp/b/model
    makeBulkingCase check /tmp/b/hidden debulking /tmp/b/model
\*---------------------------------------------------------------------------*/
#include "../../unit/SurgingFront.hpp"
#include "caseDict/Dictionary.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/Format.hpp"
#include "discrepancy/BulkingModel.hpp"

#include <cmath>
#include <iostream>
#include <random>
#include <regex>
#include <sstream>

using namespace gf;

namespace
{

constexpr double pi = 3.14159265358979323846;
constexpr double d43 = 8.754e-4;              // m, the paper's sand
constexpr double initialBedLevel = 0.03;      // m
constexpr double smoothingTime = 0.06;        // s: the neighbours of each 40 Hz frame
constexpr double modelLambda = 1.8;           // m^-1, paper Fig 10a
constexpr double truthLambda = 1.85;          // m^-1: the model case is slightly mis-tuned
constexpr double hiddenRate = 1.5;            // 1/s, about 2x the detectable size
constexpr double fitTolerance = 0.2;          // relative
const std::string law = "fagentsBaloga2006";

struct NoiseShape
{
    double absolute = 3e-4;    // m, a third of d43
    double relative = 0.02;
    double rho = 0.8;          // per frame: a boundary detection error persists
};

std::string foamFile(const std::string& object, const std::string& body)
{
    return "FoamFile { version 2.0; format ascii; class dictionary; object " + object + "; }\n\n" + body;
}

// The surging front of tests/unit/SurgingFront.hpp
FlowSeries drive()
{
    return test::surgingFront(initialBedLevel, smoothingTime);
}

Dictionary bulking(double lambda)
{
    Dictionary d = Dictionary::parse(law + "Coeffs { lambda " + formatNumber(lambda, 17) + " [m^-1]; }",
                                     "makeBulkingCase/postProcessDict");
    d.setD43(d43);
    return d;
}

//- zones.dat as trackBoundary writes it, the erosion depth with AR(1) noise
DatTable zones(const FlowSeries& flow, const std::vector<double>& erosion, unsigned seed, bool withErosion,
               double timeShift)
{
    std::vector<DatColumn> columns{{"time", "s"}, {"substrateTop", "m"}, {"bufferTop", "m"}, {"flowTop", "m"},
                                   {"maxVelocityHeight", "m"}, {"erosionDepth", "m"}, {"flowThickness", "m"},
                                   {"flowVelocity", "m/s"}, {"maxVelocity", "m/s"}, {"bufferR2", ""},
                                   {"hasBuffer", ""}, {"hasFlow", ""}};
    if (!withErosion) columns.erase(columns.begin() + 5);
    DatTable t(columns);
    t.addComment("initialBedLevel " + formatNumber(initialBedLevel, 9) + " [m]");
    t.addComment("synthetic (makeBulkingCase): heights from the flume base; erosionDepth = initialBedLevel"
                 " - substrateTop; flowThickness = flowTop - substrateTop");
    const NoiseShape shape;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    double ar = normal(rng);
    const double nan = std::nan("");
    for (std::size_t i = 0; i < flow.size(); ++i)
    {
        if (i > 0) ar = shape.rho*ar + std::sqrt(1.0 - shape.rho*shape.rho)*normal(rng);
        const double e = erosion[i] + (shape.absolute + shape.relative*std::abs(erosion[i]))*ar;
        const double top = initialBedLevel - e, h = flow.thickness[i], v = flow.velocity[i];
        const bool flowing = h > 0.0 && v > 0.0;
        std::vector<double> row{flow.time[i] + (i > 0 ? timeShift : 0.0), top, top + 0.3*h,
                                flowing ? top + h : nan, top + 0.8*h, e, h, v, 1.3*v,
                                flowing ? 0.95 : nan, flowing ? 1.0 : 0.0, flowing ? 1.0 : 0.0};
        if (!withErosion) row.erase(row.begin() + 5);
        t.addRow(row);
    }
    return t;
}

void writeMeasured(const fs::path& dir, double rate, unsigned seed, bool withErosion = true,
                   double timeShift = 0.0)
{
    const FlowSeries flow = drive();
    BulkingModel truth(flow, law, bulking(truthLambda), d43);
    const std::vector<double> erosion = truth.run({{BulkingModel::debulkingKey(), rate}}).erosionDepth;
    fs::remove_all(dir);
    zones(flow, erosion, seed, true, 0.0).write(dir / "postProcessing/trackBoundary/SV1/zones.dat");
    zones(flow, erosion, seed + 1, withErosion, timeShift).write(dir / "postProcessing/trackBoundary/SV2/zones.dat");
    atomicWriteText(dir / "dem/chuteGeometry", foamFile("chuteGeometry",
        "flowD43 " + formatNumber(d43, 9) + " [m];\ndensity 2650 [kg/m^3];\n"));
}

void writeModel(const fs::path& dir)
{
    fs::remove_all(dir);
    atomicWriteText(dir / "system/postProcessDict", foamFile("postProcessDict",
        "bulking\n{\n"
        "    models          (" + law + ");\n"
        "    smoothingTime   " + formatNumber(smoothingTime, 9) + " [s];\n"
        "    " + law + "Coeffs\n    {\n"
        "        fit         lambda;\n"
        "        lambda      " + formatNumber(modelLambda, 9) + " [m^-1];\n"
        "    }\n}\n"));
    atomicWriteText(dir / "system/findMissingEffectDict", foamFile("findMissingEffectDict",
        "model { kind bulkingModels; law " + law + "; }\n"
        "measured\n{\n"
        "    views (\"postProcessing/trackBoundary/SV1/zones.dat\" \"postProcessing/trackBoundary/SV2/zones.dat\");\n"
        "    noiseModel replicates;\n}\n"
        "observables (boundaryTrace);\n"
        "candidates (debulking rollingResistance sidewallFriction);\n"
        "retune\n{\n"
        "    lambda { key system/postProcessDict/bulking/" + law + "Coeffs/lambda; step 0.01; min 0.1; max 20; }\n"
        "}\n"
        "runBudget 400;\nsignificance 0.01;\nnullSamples 200;\nseed 1;\n"));
}

double jsonNumber(const std::string& json, const std::string& pattern)
{
    std::smatch m;
    if (!std::regex_search(json, m, std::regex(pattern + R"re(\s*([-+0-9.eE]+|null))re")))
    {
        throw std::runtime_error("report.json: no match for " + pattern);
    }
    return m[1] == "null" ? std::nan("") : std::stod(m[1]);
}

int check(const fs::path& measured, const std::string& expected, const fs::path& model)
{
    const std::string json = readTextFile(measured / "postProcessing/findMissingEffect/report.json");
    std::smatch m;
    std::regex_search(json, m, std::regex(R"re("verdict": \{"kind": "([a-z]+)", "effect": "([A-Za-z]*)")re"));
    const std::string kind = m[1], effect = m[2];
    int failures = 0;
    auto expect = [&failures](bool ok, const std::string& what)
    {
        std::cout << (ok ? "ok      " : "FAILED  ") << what << "\n";
        if (!ok) ++failures;
    };
    const double before = jsonNumber(json, R"("structuredGap": \{"before":)");
    const double after = jsonNumber(json, R"("structuredGap": \{"before": [-+0-9.eE]+, "after":)");
    const double detectable = jsonNumber(json, R"("name": "debulking".*?"detectableSize":)");
    std::cout << "verdict " << kind << " " << effect << "; structured gap " << before << " -> " << after
              << "; detectable debulkingRate " << detectable << " 1/s\n";
    expect(std::regex_search(json, std::regex(R"re("name": "rollingResistance", "expressible": false)re")),
           "rollingResistance reported as not expressible");
    const fs::path trace = measured / "postProcessing/findMissingEffect/trace.dat";
    expect(fs::exists(trace) && DatTable::read(trace).rows() == 121, "trace.dat has the 121 frames");
    expect(readTextFile(measured / "postProcessing/findMissingEffect/plots.gp").find("boundaryTrace.png")
           != std::string::npos, "plots.gp draws boundaryTrace.png");
    if (expected == "none")
    {
        expect(kind == "none", "verdict none");
        return failures ? 1 : 0;
    }
    expect(kind == "named" && effect == expected, "verdict names " + expected);
    const double size = jsonNumber(json, R"("fit": \{"key": "[^"]*", "size":)");
    const double lower = jsonNumber(json, R"("fit": \{"key": "[^"]*", "size": [-+0-9.eE]+, "lower":)");
    const double upper = jsonNumber(json, R"("upper":)");
    std::cout << "fitted debulkingRate " << size << " 1/s (" << lower << " ... " << upper << "), truth "
              << hiddenRate << " 1/s\n";
    expect(std::abs(size - hiddenRate) <= fitTolerance*hiddenRate, "fitted rate within 20 % of the truth");
    expect(lower <= hiddenRate && hiddenRate <= upper, "the truth inside the reported interval");
    expect(after <= 0.5*before, "structured gap fell by >= 50 %");
    const fs::path calibrated = model.string() + ".withDebulking";
    const Dictionary bulkingDict = Dictionary::read((calibrated / "system/postProcessDict").string()).subDict("bulking");
    const double written = bulkingDict.lookup<double>("debulkingRate", "1/s");
    const double lambda = bulkingDict.subDict(law + "Coeffs").lookup<double>("lambda", "m^-1");
    std::cout << calibrated.string() << ": debulkingRate " << written << " [1/s], lambda " << lambda << " [m^-1]\n";
    expect(std::abs(written - size) <= 1e-6*size, "the calibrated case carries the fitted rate");
    expect(std::abs(lambda - truthLambda) <= 0.1*truthLambda, "and a re-tuned lambda near the truth's");
    return failures ? 1 : 0;
}

} // namespace


int main(int argc, char** argv)
{
    try
    {
        const std::string mode = argc > 1 ? argv[1] : "";
        if (mode == "make" && (argc == 3 || argc == 4))
        {
            const fs::path root = argv[2];
            const unsigned seed = argc == 4 ? unsigned(std::stoul(argv[3])) : 11;
            writeModel(root / "model");
            fs::remove_all(root / "model.withDebulking");
            writeMeasured(root / "hidden", hiddenRate, seed);
            writeMeasured(root / "null", 0.0, seed + 10);
            writeMeasured(root / "badColumn", hiddenRate, seed, false);
            writeMeasured(root / "badTimes", hiddenRate, seed, true, 0.001);
            std::cout << "wrote " << root.string() << ": model, hidden (debulkingRate " << hiddenRate
                      << " 1/s), null, badColumn, badTimes\n";
            return 0;
        }
        if (mode == "check" && argc == 5) return check(argv[2], argv[3], argv[4]);
        std::cerr << "Usage: makeBulkingCase make ROOT [SEED] | check CASE debulking|none MODEL\n";
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << "makeBulkingCase: " << e.what() << "\n";
        return 1;
    }
}
