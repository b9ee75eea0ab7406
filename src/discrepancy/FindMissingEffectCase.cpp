/*---------------------------------------------------------------------------*\
Description
    The driver of findMissingEffect (FindMissingEffectCase.hpp).
\*---------------------------------------------------------------------------*/
#include "discrepancy/FindMissingEffectCase.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/Gnuplot.hpp"
#include "discrepancy/BulkingCase.hpp"
#include "discrepancy/CaseModel.hpp"
#include "discrepancy/ContinuumModel.hpp"
#include "discrepancy/SeedAveragedModel.hpp"
#include "discrepancy/StudyReportWriter.hpp"

#include <cctype>
#include <sstream>

namespace gf
{

namespace
{

std::string capitalised(std::string s)
{
    if (!s.empty()) s[0] = char(std::toupper(static_cast<unsigned char>(s[0])));
    return s;
}

} // namespace


FindMissingEffectCase::FindMissingEffectCase
(
    const fs::path& measuredCase, const fs::path& modelCase, std::string commandLine,
    const Log& log
)
:
    measuredCase_(measuredCase),
    modelDir_(modelCase),
    modelCase_(modelCase),
    commandLine_(std::move(commandLine)),
    log_(log)
{}


FindMissingEffectCase::~FindMissingEffectCase() = default;


Model& FindMissingEffectCase::model() const
{
    if (seeded_) return *seeded_;
    if (trace_) return bulkingCase_->model();
    if (continuum_) return *continuum_;
    return *caseModel_;
}


int FindMissingEffectCase::run()
{
    readDictionary();
    // one study per measured case at a time (its report folder)
    const StageLock lock(measuredCase_, "findMissingEffect", log_);
    makeModel();
    makeSeeded();
    MissingEffectStudy study = makeStudy();
    const StudyReport report = study.run();
    const ReportContext context = reportContext(report);
    writeReport(report, context);
    return 0;
}


void FindMissingEffectCase::readDictionary()
{
    dict_ = modelCase_.readDict("system/findMissingEffectDict");
    dict_.checkKeywords(missingEffectDict::keywords());
    mismatches_ = missingEffectDict::aPrioriMismatches(measuredCase_, modelCase_);
    for (const std::string& m : mismatches_)
    {
        log_.warning("the measured and the model case differ before any run: " + m);
    }
}


void FindMissingEffectCase::makeModel()
{
    const Dictionary& modelDict = this->modelDict();
    kind_ = modelDict.lookupChoice("kind", {"bulkingModels", "demChuteFoam", "muIChuteFoam"});
    trace_ = kind_ == "bulkingModels";
    observables_ = dict_.lookup<std::vector<std::string>>("observables");
    missingEffectDict::checkObservables(dict_, observables_, trace_);
    candidates_ = missingEffectDict::readCandidates(dict_);

    // measurement and its noise
    const Dictionary& measuredDict = this->measuredDict();
    noiseType_ = measuredDict.lookupChoiceOrDefault("noiseModel", {"blockBootstrap", "replicates"},
                                                    "replicates");
    const auto views = measuredDict.lookup<std::vector<std::string>>("views");
    if (trace_ && noiseType_ != "replicates")
    {
        throw measuredDict.error("measured/noiseModel: blockBootstrap resamples the time windows of a"
            " steady flow, and a boundary trace is one transient: give two views (the zones.dat of"
            " SV1 and SV2) and noiseModel replicates", "noiseModel");
    }
    if (noiseType_ == "replicates" && views.size() != 2)
    {
        const std::string why = trace_ ? ": the noise of a boundary trace is estimated from the"
                                         " difference of two views' zones.dat" : "";
        throw measuredDict.error("measured/views: noiseModel replicates needs exactly 2 views"
                                 " (SV1 SV2)" + why, "views");
    }
    // muIChuteFoam in-process (no case copy and no shell per run): the model case's
    // constant/muIProperties and system/controlDict, read once
    inProcess_ = kind_ == "muIChuteFoam" && modelDict.lookupOrDefault<bool>("inProcess", false);
    if (modelDict.found("inProcess") && kind_ != "muIChuteFoam")
    {
        throw modelDict.error("model/inProcess: only a muIChuteFoam model runs in-process (this one is "
                              + kind_ + ")", "inProcess");
    }
    if (trace_)
    {
        // in-process: gf::BulkingModel driven by the measured flow series, no case copies
        bulkingCase_ = std::make_unique<BulkingCase>(modelCase_, measuredCase_, modelDict, measuredDict);
        measured_ = bulkingCase_->views();
        log_.info("model bulkingModels: law " + bulkingCase_->law() + ", driven by the mean flow series"
                  " of " + std::to_string(views.size()) + " views ("
                  + std::to_string(measured_.front().traceTime.size()) + " times), evaluated in-process");
        return;
    }
    if (inProcess_)
    {
        const MuIProperties properties = MuIProperties::read(modelCase_.readDict("constant/muIProperties"));
        continuum_ = std::make_unique<ContinuumModel>(properties,
            MuINumerics::read(modelCase_.readDict("system/controlDict"), properties.particleDiameter));
        log_.info("model muIChuteFoam in-process (gf::ContinuumModel from "
                  + modelCase_.display(modelCase_.root() / "constant/muIProperties") + ")");
    }
    else
    {
        caseModel_ = std::make_unique<CaseModel>(modelDir_, kind_,
                        missingEffectDict::wordOrList(modelDict, "profiles"),
                        modelDict.lookupOrDefault<std::string>("velocity", "u"),
                        modelDict.lookupOrDefault<std::string>("temperature", "T"));
        caseModel_->log = [this](const std::string& line) { log_.info(line); };
    }
    measured_ = missingEffectDict::measuredViews(measuredDict, measuredCase_);
}


// a model with sampling noise of its own run once per seed at every trial (the mean of N
// chaotic samples: its variance, modelNoise, is N times smaller)
void FindMissingEffectCase::makeSeeded()
{
    const Dictionary& modelDict = this->modelDict();
    if (!modelDict.found("seeds"))
    {
        return;
    }
    if (!caseModel_)
    {
        throw modelDict.error("model/seeds: a " + kind_ + (inProcess_ ? " model in-process" : " model")
                              + " is deterministic; seeds are for a case-tree model with sampling"
                              " noise (the DEM chain)", "seeds");
    }
    const std::vector<double> seeds = missingEffectDict::readSeeds(modelDict);
    const std::string entry =
        modelDict.lookupOrDefault<std::string>("seedEntry", "system/controlDict/randomSeed");
    try
    {
        seeded_ = std::make_unique<SeedAveragedModel>(model(), entry, seeds);
    }
    catch (const Error& error)
    {
        throw modelDict.error("model/seeds: " + error.message() + " (seedEntry " + entry + ")", "seeds");
    }
    log_.info("model run once per seed at every trial: " + std::to_string(seeds.size())
              + " seeds of " + entry);
}


MissingEffectStudy FindMissingEffectCase::makeStudy()
{
    const Dictionary& measuredDict = this->measuredDict();
    noiseSettings_ = missingEffectDict::readNoiseSettings(dict_, measuredDict,
                                                          seeded_ ? seeded_->seeds() : 1);
    // the measured case, and the designed further experiments: each with its own bins and noise
    experiments_ = missingEffectDict::readExperiments(dict_, measuredCase_, modelCase_, model(),
                                                      inProcess_);
    if (trace_ && !experiments_.empty())
    {
        throw dict_.error("experiments: a bulkingModels study compares one boundary trace", "experiments");
    }
    std::vector<std::string> names = {""};
    std::vector<std::vector<ChuteObservables>> experimentViews = {measured_};
    std::string further;
    for (const missingEffectDict::Experiment& x : experiments_)
    {
        names.push_back(x.name);
        experimentViews.push_back(missingEffectDict::measuredViews(measuredDict, CaseTree(x.measured)));
        further += (further.empty() ? " and experiment " : ", ") + x.name + " ("
                 + measuredCase_.display(x.measured) + ")";
    }
    noise_ = missingEffectDict::measuredNoiseOf(dict_, measuredDict, observables_, names,
                                                experimentViews, noiseType_, noiseSettings_);
    retune_ = missingEffectDict::readRetune(dict_, model());
    settings_ = missingEffectDict::readStudySettings(dict_, observables_, noiseSettings_.modelNoise,
                                                     experiments_);
    settings_.lookAlikes = missingEffectDict::readLookAlikes(dict_, candidates_);
    MissingEffectStudy study(model(), noise_->layout, noise_->means, *noise_->noise, retune_,
                             candidates_, settings_);
    log_.info("comparing " + std::to_string(noise_->layout.size()) + " observable entries of "
              + measuredCase_.display(measuredCase_.root()) + further + " with " + modelDir_.string()
              + "; at least " + std::to_string(study.minimumRuns()) + " runs, budget "
              + std::to_string(settings_.runBudget));
    return study;
}


ReportContext FindMissingEffectCase::reportContext(const StudyReport& report) const
{
    ReportContext context;
    context.measuredCase = measuredCase_.root().string();
    context.modelCase = modelDir_.string();
    context.command = commandLine_;
    context.runBudget = settings_.runBudget;
    context.reusedRuns = caseModel_ ? caseModel_->reused() : 0;
    context.inProcess = trace_ || inProcess_;
    context.aPrioriMismatches = mismatches_;
    for (const missingEffectDict::Experiment& x : experiments_)
    {
        std::ostringstream line;
        line << x.name << ": measured " << measuredCase_.display(x.measured) << ", model case with";
        for (const std::string& shown : x.shown) line << " " << shown;
        context.experiments.push_back(line.str());
    }
    context.significance = settings_.attribution.significance;
    context.noiseModel = noiseType_;
    context.modelNoise = noiseSettings_.modelNoise;
    context.modelSeeds = seeded_ ? int(seeded_->seeds()) : 1;
    if (report.verdict.kind == "named")
    {
        context.calibratedCase = writeCalibrated(report);
    }
    return context;
}


std::string FindMissingEffectCase::writeCalibrated(const StudyReport& report) const
{
    std::string with;
    for (const SelectedEffect& e : report.effects) with += (with.empty() ? "" : "And") + capitalised(e.name);
    const fs::path calibrated = modelDir_.string() + ".with" + with;
    // written in a staging folder and renamed into place: studies of several measured cases
    // against one model, run at once, each leave a whole case (the last one's)
    const fs::path staging = temporaryPathFor(calibrated);
    fs::remove_all(staging);
    if (bulkingCase_)
    {
        const ParameterValues entries = bulkingCase_->caseEntries(report.calibratedBaseline);
        CaseModel::copyCase(modelDir_, staging, entries, bulkingCase_->units(entries));
    }
    else
    {
        CaseModel::copyCase(modelDir_, staging, report.calibratedBaseline);
    }
    std::error_code ec;
    for (int attempt = 0; attempt < 5; ++attempt)
    {
        fs::remove_all(calibrated, ec);
        fs::rename(staging, calibrated, ec);
        if (!ec) return calibrated.string();
    }
    fs::remove_all(staging);
    throw Error("cannot move the calibrated model case into place: " + ec.message()).at(calibrated.string());
}


void FindMissingEffectCase::writeReport(const StudyReport& report, const ReportContext& context) const
{
    const fs::path out = measuredCase_.postProcessing("findMissingEffect");
    StudyReportWriter(noise_->layout, report, context).write(out);
    const GnuplotRun plot = runGnuplot(out / "plots.gp");
    if (!plot.ok) log_.warning(plot.message);
    log_.info("verdict: " + report.verdict.message);
    log_.info("wrote " + measuredCase_.display(out / "report.md") + " and report.json ("
              + std::to_string(report.runs) + " runs, " + std::to_string(context.reusedRuns) + " reused)");
}

} // namespace gf
