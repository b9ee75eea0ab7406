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
    Set-up errors (unknown effect, missing observable, budget too small) stop
    the study before any run.

Usage
    findMissingEffect -case cases/hidden/rolling -model cases/muIChute

    Reads <modelCase>/system/findMissingEffectDict; writes
    postProcessing/findMissingEffect/report.md, report.json, profiles.dat,
    scores.dat, plots.gp and (with gnuplot) velocity.png, temperature.png,
    scores.png in the measured case, and <modelCase>.with<Effect> when an effect is named.
\*---------------------------------------------------------------------------*/
#include "CaseModel.hpp"
#include "StudyReportWriter.hpp"

#include "caseTree/Application.hpp"
#include "caseTree/Gnuplot.hpp"
#include "discrepancy/BlockBootstrapNoiseModel.hpp"
#include "discrepancy/EffectRegistry.hpp"
#include "discrepancy/ReplicateNoiseModel.hpp"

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
                 " calibrate it and report the gap before and after.");
    spec.addOption("model", "DIR", "the model case (holds system/findMissingEffectDict)");
    spec.addDictionary("<model>/system/findMissingEffectDict");
    spec.addExample("findMissingEffect -case cases/hidden/rolling -model cases/muIChute");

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

        // model
        const Dictionary& modelDict = dict.subDict("model");
        const std::string kind = modelDict.lookupChoice("kind", {"demChuteFoam", "muIChuteFoam"});
        CaseModel model(modelDir, kind, wordOrList(modelDict, "profiles"),
                        modelDict.lookupOrDefault<std::string>("velocity", "u"),
                        modelDict.lookupOrDefault<std::string>("temperature", "T"));
        model.log = [&log](const std::string& line) { log.info(line); };

        // measurement and its noise
        const Dictionary& measuredDict = dict.subDict("measured");
        const std::string noiseType =
            measuredDict.lookupChoiceOrDefault("noiseModel", {"blockBootstrap", "replicates"}, "replicates");
        const auto views = measuredDict.lookup<std::vector<std::string>>("views");
        const std::string uColumn = measuredDict.lookupOrDefault<std::string>("velocity", "u");
        const std::string TColumn = measuredDict.lookupOrDefault<std::string>("temperature", "T");
        std::vector<ChuteObservables> measured;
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
        if (noiseType == "replicates" && measured.size() != 2)
        {
            throw measuredDict.error("noiseModel replicates needs exactly 2 views (SV1 SV2)", "views");
        }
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
        const auto observables = dict.lookup<std::vector<std::string>>("observables");
        const double binHeight = mean.z.size() > 1 ? mean.z[1] - mean.z[0] : 2.0*mean.z[0];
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
            retune.push_back(p);
        }

        StudySettings settings;
        settings.runBudget = dict.lookup<int>("runBudget");
        settings.attribution.significance = dict.lookupOrDefault<double>("significance", 0.01);
        settings.attribution.shareThreshold = dict.lookupOrDefault<double>("shareThreshold", 0.5);
        settings.attribution.beatMargin = dict.lookupOrDefault<double>("beatMargin", 4.0);
        settings.attribution.ambiguityCosine = dict.lookupOrDefault<double>("ambiguityCosine", 0.95);
        settings.attribution.detectionMargin = dict.lookupOrDefault<double>("detectionMargin", 2.5);
        settings.nullSamples = dict.lookupOrDefault<int>("nullSamples", 300);
        settings.seed = unsigned(dict.lookupOrDefault<int>("seed", 1));
        settings.secantProbes = dict.lookupOrDefault<bool>("secantProbes", settings.secantProbes);
        settings.calibrationEvaluations =
            dict.lookupOrDefault<int>("calibrationEvaluations", settings.calibrationEvaluations);
        settings.refineEvaluations = dict.lookupOrDefault<int>("refineEvaluations", settings.refineEvaluations);
        if (settings.calibrationEvaluations < 3)
        {
            throw dict.error("calibrationEvaluations must be at least 3", "calibrationEvaluations");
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
        context.reusedRuns = model.reused();
        context.significance = settings.attribution.significance;
        context.noiseModel = noiseType;
        context.modelNoise = noiseSettings.modelNoise;
        if (report.verdict.kind == "named")
        {
            const fs::path calibrated = modelDir.string() + ".with" + capitalised(report.verdict.effect);
            fs::remove_all(calibrated);
            CaseModel::copyCase(modelDir, calibrated, report.calibratedBaseline);
            context.calibratedCase = calibrated.string();
        }
        const fs::path out = measuredCase.postProcessing("findMissingEffect");
        StudyReportWriter(layout, report, context).write(out);
        const GnuplotRun plot = runGnuplot(out / "plots.gp");
        if (!plot.ok) log.warning(plot.message);
        log.info("verdict: " + report.verdict.message);
        log.info("wrote " + measuredCase.display(out / "report.md") + " and report.json ("
                 + std::to_string(report.runs) + " runs, " + std::to_string(model.reused()) + " reused)");
        return 0;
    });
}
