/*---------------------------------------------------------------------------*\
Application
    findMissingEffect

Description
    Find where a model and a measurement disagree, name the missing effect,
    add it to the model and show the gap shrink (docs/findMissingEffect.md).
    The model is a case directory (muIChuteFoam, or the DEM chain of
    demChuteFoam, renderSideViews, pivFoam and granularProfiles), run as copies under
    <modelCase>/findMissingEffect/runs/NNN (resumable); the measured case
    provides replicate views (SV1, SV2) or time windows of its profiles.
    For an erodible bed, model kind bulkingModels: one erosion law of the
    model case's system/postProcessDict (bulking), evaluated in-process
    (gf::BulkingModel, no case copies), driven by the mean flow series of
    two measured views (trackBoundary's zones.dat of SV1 and SV2), compared
    by the boundary trace (erosion depth against time); its effect is
    debulking. Set-up errors (unknown effect or law, missing observable or
    column, budget too small) stop the study before any run.

Usage
    findMissingEffect -case cases/hidden/rolling -model cases/muIChute
    findMissingEffect -case cases/erodibleMeasured -model cases/erodibleModel

    Reads <modelCase>/system/findMissingEffectDict; writes
    postProcessing/findMissingEffect/report.md, report.json, profiles.dat
    (trace.dat for a boundary trace), scores.dat, plots.gp and (with
    gnuplot) velocity.png, temperature.png (boundaryTrace.png), scores.png
    in the measured case, and <modelCase>.with<Effect> when an effect is
    named (the calibrated size and re-tuned baseline written in).

    bulkingModels, in <modelCase>/system/findMissingEffectDict:
        model { kind bulkingModels; law fagentsBaloga2006; }
        measured { views ("postProcessing/trackBoundary/SV1/zones.dat"
                          "postProcessing/trackBoundary/SV2/zones.dat"); noiseModel replicates; }
        observables (boundaryTrace);
        candidates (debulking);
        retune { lambda { key system/postProcessDict/bulking/fagentsBaloga2006Coeffs/lambda;
                          step 0.01; min 0.1; max 20; } }
    (a synthetic pair of such cases: makeBulkingCase make DIR, in
    tests/validation/findMissingEffectBulking)
\*---------------------------------------------------------------------------*/
#include "BulkingCase.hpp"
#include "CaseModel.hpp"
#include "StudyReportWriter.hpp"

#include "caseTree/Application.hpp"
#include "caseTree/Gnuplot.hpp"
#include "discrepancy/BlockBootstrapNoiseModel.hpp"
#include "discrepancy/ContinuumModel.hpp"
#include "discrepancy/EffectRegistry.hpp"
#include "discrepancy/ReplicateNoiseModel.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>
#include <cstdlib>
#include <memory>

using namespace gf;

namespace
{

//- A word or a list of words: `profiles "a.dat";` or `profiles ("a.dat" "b.dat");`
std::vector<std::string> wordOrList(const Dictionary& dict, const std::string& key)
{
    const Entry& e = dict.lookupEntry(key);
    if (!e.tokens.empty() && e.tokens.front().kind == Token::Kind::punctuation)
    {
        return dict.lookup<std::vector<std::string>>(key);
    }
    return {dict.lookup<std::string>(key)};
}

//- observables: known names; boundaryTrace is the one observable of a bulkingModels model
void checkObservables(const Dictionary& dict, const std::vector<std::string>& observables, bool trace)
{
    const std::vector<std::string>& valid = ObservableLayout::validObservables();
    for (const std::string& o : observables)
    {
        if (std::find(valid.begin(), valid.end(), o) == valid.end())
        {
            std::string list;
            for (const std::string& v : valid) list += " " + v;
            throw dict.error("observables: unknown observable '" + o + "'; valid observables:" + list,
                             "observables");
        }
        if (trace && o != "boundaryTrace")
        {
            throw dict.error("observables: '" + o + "' is not one a bulkingModels model gives: it predicts"
                             " the boundary trace only (observables (boundaryTrace);)", "observables");
        }
        if (!trace && o == "boundaryTrace")
        {
            throw dict.error("observables: 'boundaryTrace' (the erosion depth of an erodible bed) needs"
                             " model kind bulkingModels", "observables");
        }
    }
}

//- Entries that both cases state (chute slope, grain size, density) and that differ by more
//  than 0.1 %: reported before any run (a file or entry either case lacks, or cannot be
//  read in these units, is skipped)
std::vector<std::string> aPrioriMismatches(const CaseTree& measured, const CaseTree& model)
{
    struct Item { const char* file; const char* key; const char* unit; double toShown; const char* shown; };
    static const Item items[] =
    {
        {"constant/chuteProperties", "slope", "rad", 180.0/3.14159265358979323846, "deg"},
        {"constant/muIProperties", "slope", "rad", 180.0/3.14159265358979323846, "deg"},
        {"constant/muIProperties", "particleDiameter", "m", 1e6, "um"},
        {"constant/muIProperties", "density", "kg/m^3", 1.0, "kg/m^3"},
        {"constant/granularProperties", "density", "kg/m^3", 1.0, "kg/m^3"},
    };
    std::vector<std::string> found;
    for (const Item& item : items)
    {
        if (!fs::exists(measured.root() / item.file) || !fs::exists(model.root() / item.file)) continue;
        try
        {
            const Dictionary a = measured.readDict(item.file), b = model.readDict(item.file);
            if (!a.found(item.key) || !b.found(item.key)) continue;
            const double x = a.lookup<double>(item.key, item.unit), y = b.lookup<double>(item.key, item.unit);
            if (std::abs(x - y) <= 1e-3*std::max(std::abs(x), std::abs(y))) continue;
            std::ostringstream m;
            m << item.file << "/" << item.key << ": measured " << x*item.toShown << " " << item.shown
              << ", model " << y*item.toShown << " " << item.shown;
            found.push_back(m.str());
        }
        catch (const Error&)
        {
            continue;   // not comparable here (e.g. a size in d43 without a d43)
        }
    }
    return found;
}

std::string capitalised(std::string s)
{
    if (!s.empty()) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
    return s;
}

} // namespace


int main(int argc, char** argv)
{
    ArgSpec spec("findMissingEffect",
                 "Find where model and measurement disagree, name the missing effect,"
                 " calibrate it and report the gap before and after (profiles, or the boundary"
                 " trace of an erodible bed with model kind bulkingModels).");
    spec.addOption("model", "DIR", "the model case (holds system/findMissingEffectDict)");
    spec.addDictionary("<model>/system/findMissingEffectDict");
    spec.addExample("findMissingEffect -case cases/hidden/rolling -model cases/muIChute");
    spec.addExample("findMissingEffect -case cases/hidden/rolling -model cases/muIChute"
                    "   (model { kind muIChuteFoam; inProcess yes; } heldOut (holdup solidFraction);"
                    " maxEffects 3; -- joint fits, several effects, held-out checks)");
    spec.addExample("findMissingEffect -case erodibleMeasured -model erodibleModel"
                    "   (model { kind bulkingModels; }, observables (boundaryTrace);)");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        if (!args.found("model"))
        {
            throw Error("findMissingEffect needs -model <modelCase>");
        }
        const CaseTree measuredCase(args.caseDir());
        const fs::path modelDir = args.option("model");
        const CaseTree modelCase(modelDir);
        const Dictionary dict = modelCase.readDict("system/findMissingEffectDict");
        const std::vector<std::string> mismatches = aPrioriMismatches(measuredCase, modelCase);
        for (const std::string& m : mismatches)
        {
            log.warning("the measured and the model case differ before any run: " + m);
        }

        // model
        const Dictionary& modelDict = dict.subDict("model");
        const std::string kind =
            modelDict.lookupChoice("kind", {"bulkingModels", "demChuteFoam", "muIChuteFoam"});
        const bool trace = kind == "bulkingModels";
        const auto observables = dict.lookup<std::vector<std::string>>("observables");
        checkObservables(dict, observables, trace);

        // measurement and its noise
        const Dictionary& measuredDict = dict.subDict("measured");
        const std::string noiseType =
            measuredDict.lookupChoiceOrDefault("noiseModel", {"blockBootstrap", "replicates"}, "replicates");
        const auto views = measuredDict.lookup<std::vector<std::string>>("views");
        if (trace && noiseType != "replicates")
        {
            throw measuredDict.error("measured/noiseModel: blockBootstrap resamples the time windows of a"
                " steady flow, and a boundary trace is one transient: give two views (the zones.dat of"
                " SV1 and SV2) and noiseModel replicates", "noiseModel");
        }
        if (noiseType == "replicates" && views.size() != 2)
        {
            const std::string why = trace ? ": the noise of a boundary trace is estimated from the"
                                            " difference of two views' zones.dat" : "";
            throw measuredDict.error("measured/views: noiseModel replicates needs exactly 2 views"
                                     " (SV1 SV2)" + why, "views");
        }
        std::unique_ptr<CaseModel> caseModel;
        std::unique_ptr<BulkingCase> bulkingCase;
        std::unique_ptr<ContinuumModel> continuum;
        // muIChuteFoam in-process (no case copy and no shell per run): the model case's
        // constant/muIProperties and system/controlDict, read once
        const bool inProcess = kind == "muIChuteFoam" && modelDict.lookupOrDefault<bool>("inProcess", false);
        if (modelDict.found("inProcess") && kind != "muIChuteFoam")
        {
            throw modelDict.error("model/inProcess: only a muIChuteFoam model runs in-process (this one is "
                                  + kind + ")", "inProcess");
        }
        std::vector<ChuteObservables> measured;
        if (trace)
        {
            // in-process: gf::BulkingModel driven by the measured flow series, no case copies
            bulkingCase = std::make_unique<BulkingCase>(modelCase, measuredCase, modelDict, measuredDict);
            measured = bulkingCase->views();
            log.info("model bulkingModels: law " + bulkingCase->law() + ", driven by the mean flow series"
                     " of " + std::to_string(views.size()) + " views ("
                     + std::to_string(measured.front().traceTime.size()) + " times), evaluated in-process");
        }
        else
        {
            if (inProcess)
            {
                const MuIProperties properties = MuIProperties::read(modelCase.readDict("constant/muIProperties"));
                continuum = std::make_unique<ContinuumModel>(properties,
                    MuINumerics::read(modelCase.readDict("system/controlDict"), properties.particleDiameter));
                log.info("model muIChuteFoam in-process (gf::ContinuumModel from "
                         + modelCase.display(modelCase.root() / "constant/muIProperties") + ")");
            }
            else
            {
                caseModel = std::make_unique<CaseModel>(modelDir, kind, wordOrList(modelDict, "profiles"),
                                modelDict.lookupOrDefault<std::string>("velocity", "u"),
                                modelDict.lookupOrDefault<std::string>("temperature", "T"));
                caseModel->log = [&log](const std::string& line) { log.info(line); };
            }
            const std::string uColumn = measuredDict.lookupOrDefault<std::string>("velocity", "u");
            const std::string TColumn = measuredDict.lookupOrDefault<std::string>("temperature", "T");
            for (const std::string& v : views)
            {
                const fs::path path = measuredCase.root() / v;
                if (!fs::exists(path))
                {
                    throw measuredDict.error("measured profile " + measuredCase.display(path)
                                             + " does not exist", "views");
                }
                measured.push_back(ChuteObservables::fromTable(DatTable::read(path), uColumn, TColumn));
            }
        }
        Model& model = trace ? static_cast<Model&>(bulkingCase->model())
                     : continuum ? static_cast<Model&>(*continuum) : static_cast<Model&>(*caseModel);

        NoiseSettings noiseSettings;
        noiseSettings.halfWindow = measuredDict.lookupOrDefault<int>("halfWindow", noiseSettings.halfWindow);
        noiseSettings.profileFloor =
            measuredDict.lookupOrDefault<double>("profileFloor", noiseSettings.profileFloor);
        // a model with its own sampling noise (the DEM chain): its variance, as a
        // multiple of the measured mean's, is added to the noise of the gap
        noiseSettings.modelNoise = dict.lookupOrDefault<double>("modelNoise", 0.0);
        if (noiseSettings.modelNoise < 0.0)
        {
            throw dict.error("modelNoise must be >= 0", "modelNoise");
        }
        noiseSettings.resolutionWeight =
            measuredDict.lookupOrDefault<double>("resolutionWeight", noiseSettings.resolutionWeight);
        const Dictionary resolution = measuredDict.subOrEmptyDict("resolution");
        noiseSettings.scalarResolution["flowHeight"] =
            resolution.lookupOrDefault<double>("flowHeight", noiseSettings.scalarResolution["flowHeight"]);
        noiseSettings.scalarResolution["surfaceVelocity"] = resolution.lookupOrDefault<double>(
            "surfaceVelocity", noiseSettings.scalarResolution["surfaceVelocity"]);

        const ChuteObservables mean = ChuteObservables::mean(measured);
        const double binHeight = mean.z.size() > 1 ? mean.z[1] - mean.z[0] : mean.z.empty() ? 0.0 : 2.0*mean.z[0];
        const ObservableLayout layout = ObservableLayout::forMeasured(
            observables, mean, dict.lookupOrDefault<double>("surfaceMargin", 1.5)*binHeight);
        std::unique_ptr<NoiseModel> noise;
        if (noiseType == "replicates")
        {
            noise = std::make_unique<ReplicateNoiseModel>(layout, measured[0], measured[1], noiseSettings);
        }
        else
        {
            noise = std::make_unique<BlockBootstrapNoiseModel>(layout, measured,
                measuredDict.lookupOrDefault<int>("blockLength", 2), 200, 1, noiseSettings);
        }

        // baseline parameters to re-tune
        std::vector<RetuneParameter> retune;
        const Dictionary retuneDict = dict.subOrEmptyDict("retune");
        for (const Entry& e : retuneDict.entries())
        {
            if (!e.isDict()) continue;
            RetuneParameter p;
            p.key = e.dict->lookup<std::string>("key");
            p.step = e.dict->lookup<double>("step");
            p.minimum = e.dict->lookupOrDefault<double>("min", -HUGE_VAL);
            p.maximum = e.dict->lookupOrDefault<double>("max", HUGE_VAL);
            try
            {
                model.baseline(p.key);
            }
            catch (const Error& error)
            {
                throw e.dict->error("retune/" + e.keyword + "/key: " + error.message(), "key");
            }
            retune.push_back(p);
        }

        StudySettings settings;
        settings.runBudget = dict.lookup<int>("runBudget");
        settings.attribution.significance = dict.lookupOrDefault<double>("significance", 0.01);
        settings.attribution.shareThreshold = dict.lookupOrDefault<double>("shareThreshold", 0.5);
        settings.attribution.beatMargin = dict.lookupOrDefault<double>("beatMargin", 4.0);
        settings.attribution.ambiguityCosine = dict.lookupOrDefault<double>("ambiguityCosine", 0.95);
        settings.attribution.detectionMargin = dict.lookupOrDefault<double>("detectionMargin", 2.5);
        // a model with sampling noise of its own: one run per trial size, so a look-alike is
        // judged by the shape of its signature, not by the χ² its one run happened to reach
        settings.attribution.runnerMustFit = noiseSettings.modelNoise == 0.0;
        settings.nullSamples = dict.lookupOrDefault<int>("nullSamples", 300);
        settings.seed = unsigned(dict.lookupOrDefault<int>("seed", 1));
        settings.bracketSteps = dict.lookupOrDefault<int>("bracketSteps", settings.bracketSteps);
        settings.calibrationEvaluations =
            dict.lookupOrDefault<int>("calibrationEvaluations", settings.calibrationEvaluations);
        settings.refineEvaluations = dict.lookupOrDefault<int>("refineEvaluations", settings.refineEvaluations);
        settings.maxEffects = dict.lookupOrDefault<int>("maxEffects", settings.maxEffects);
        settings.refitIterations = dict.lookupOrDefault<int>("refitIterations", settings.refitIterations);
        settings.candidateRetuneIterations =
            dict.lookupOrDefault<int>("candidateRetuneIterations", settings.candidateRetuneIterations);
        for (const auto& [key, value, least] : {std::tuple<const char*, int, int>
                 {"bracketSteps", settings.bracketSteps, 0},
                 {"calibrationEvaluations", settings.calibrationEvaluations, 0},
                 {"refineEvaluations", settings.refineEvaluations, 0},
                 {"maxEffects", settings.maxEffects, 1},
                 {"refitIterations", settings.refitIterations, 0},
                 {"candidateRetuneIterations", settings.candidateRetuneIterations, 0}})
        {
            if (value < least)
            {
                throw dict.error(std::string(key) + " must be at least " + std::to_string(least)
                                 + " (got " + std::to_string(value) + ")", key);
            }
        }
        if (dict.found("secantProbes"))
        {
            throw dict.error("secantProbes is gone: every candidate's size is now found by a"
                             " bracketing search (bracketSteps, refineEvaluations)", "secantProbes");
        }
        if (dict.found("heldOut"))
        {
            settings.heldOut = dict.lookup<std::vector<std::string>>("heldOut");
            for (const std::string& h : settings.heldOut)
            {
                if (std::find(observables.begin(), observables.end(), h) == observables.end())
                {
                    throw dict.error("heldOut: '" + h + "' is not in observables; a held-out"
                                     " observable must be compared too", "heldOut");
                }
            }
        }
        const Dictionary probeSteps = dict.subOrEmptyDict("probeSteps");
        for (const Entry& e : probeSteps.entries())
        {
            settings.probeSteps[e.keyword] = probeSteps.lookup<double>(e.keyword);
        }

        const auto candidates = dict.lookup<std::vector<std::string>>("candidates");
        MissingEffectStudy study(model, layout, mean, *noise, retune, candidates, settings);
        log.info("comparing " + std::to_string(layout.size()) + " observable entries of "
                 + measuredCase.display(measuredCase.root()) + " with " + modelDir.string()
                 + "; at least " + std::to_string(study.minimumRuns()) + " runs, budget "
                 + std::to_string(settings.runBudget));
        const StudyReport report = study.run();

        ReportContext context;
        context.measuredCase = args.caseDir();
        context.modelCase = modelDir.string();
        context.command = args.commandLine();
        context.runBudget = settings.runBudget;
        context.reusedRuns = caseModel ? caseModel->reused() : 0;
        context.inProcess = trace || inProcess;
        context.aPrioriMismatches = mismatches;
        context.significance = settings.attribution.significance;
        context.noiseModel = noiseType;
        context.modelNoise = noiseSettings.modelNoise;
        if (report.verdict.kind == "named")
        {
            std::string with;
            for (const SelectedEffect& e : report.effects) with += (with.empty() ? "" : "And") + capitalised(e.name);
            const fs::path calibrated = modelDir.string() + ".with" + with;
            fs::remove_all(calibrated);
            if (bulkingCase)
            {
                const ParameterValues entries = bulkingCase->caseEntries(report.calibratedBaseline);
                CaseModel::copyCase(modelDir, calibrated, entries, bulkingCase->units(entries));
            }
            else
            {
                CaseModel::copyCase(modelDir, calibrated, report.calibratedBaseline);
            }
            context.calibratedCase = calibrated.string();
        }
        const fs::path out = measuredCase.postProcessing("findMissingEffect");
        StudyReportWriter(layout, report, context).write(out);
        const GnuplotRun plot = runGnuplot(out / "plots.gp");
        if (!plot.ok) log.warning(plot.message);
        log.info("verdict: " + report.verdict.message);
        log.info("wrote " + measuredCase.display(out / "report.md") + " and report.json ("
                 + std::to_string(report.runs) + " runs, " + std::to_string(context.reusedRuns) + " reused)");
        return 0;
    });
}
