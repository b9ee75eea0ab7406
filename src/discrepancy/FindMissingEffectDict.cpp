/*---------------------------------------------------------------------------*\
Description
    The readers of system/findMissingEffectDict (FindMissingEffectDict.hpp).
\*---------------------------------------------------------------------------*/
#include "discrepancy/FindMissingEffectDict.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/CaseVariant.hpp"
#include "caseTree/Format.hpp"
#include "discrepancy/BlockBootstrapNoiseModel.hpp"
#include "discrepancy/ContinuumModel.hpp"
#include "discrepancy/EffectRegistry.hpp"
#include "discrepancy/ReplicateNoiseModel.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <tuple>

namespace gf
{
namespace missingEffectDict
{

namespace
{

// The bounds of the documented ranges of findMissingEffectDict (docs/dictionaries.md): beyond
// any study on this machine (a million runs or samples, ten thousand bins or steps), a finite
// number of any size for the entries in the units of a model's parameter
constexpr int mostRuns = 1000000;
constexpr int mostSamples = 1000000;
constexpr int mostSteps = 10000;
constexpr int mostBins = 10000;
constexpr int mostDoublings = 60;            // a probe doubled 60 times is 1e18 times itself
constexpr double largestMultiple = 1e6;
constexpr double largestValue = 1e300;
constexpr double largestSeed = 1e9;          // within an int
constexpr double largestRandomSeed = 9.2e18; // below 2^63, as controlDict randomSeed

} // namespace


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

//- A list of effect names under `keyword`: each of the catalogue, each once (an error
//  names the dictionary's file and line)
std::vector<std::string> readEffectNames(const Dictionary& dict, const std::string& keyword)
{
    const auto names = dict.lookup<std::vector<std::string>>(keyword);
    for (std::size_t c = 0; c < names.size(); ++c)
    {
        try
        {
            EffectRegistry::instance().create(names[c]);   // its error lists the valid names
        }
        catch (const Error& error)
        {
            throw dict.error(keyword + ": " + error.message(), keyword);
        }
        if (std::find(names.begin(), names.begin() + std::ptrdiff_t(c), names[c])
            != names.begin() + std::ptrdiff_t(c))
        {
            throw dict.error(keyword + ": '" + names[c] + "' is listed twice", keyword);
        }
    }
    return names;
}

std::vector<std::string> readCandidates(const Dictionary& dict)
{
    const std::vector<std::string> names = readEffectNames(dict, "candidates");
    for (const std::string& name : names)
    {
        const auto e = EffectRegistry::instance().create(name);
        if (e->lookAlikeOnly())
        {
            throw dict.error("candidates: '" + name + "' is " + e->lookAlikeOnlyReason(), "candidates");
        }
    }
    return names;
}

std::optional<std::vector<std::string>> readLookAlikes(const Dictionary& dict,
                                                       const std::vector<std::string>& candidates)
{
    if (!dict.found("lookAlikes")) return std::nullopt;
    const std::vector<std::string> names = readEffectNames(dict, "lookAlikes");
    for (const std::string& name : names)
    {
        if (std::find(candidates.begin(), candidates.end(), name) != candidates.end())
        {
            throw dict.error("lookAlikes: '" + name + "' is a candidate; a look-alike is an"
                             " effect outside the candidates", "lookAlikes");
        }
    }
    return names;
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

//- The profiles of the measured views (measured/views, relative to the measured case)
std::vector<ChuteObservables> measuredViews(const Dictionary& measuredDict, const CaseTree& measuredCase)
{
    const std::string uColumn = measuredDict.lookupOrDefault<std::string>("velocity", "u");
    const std::string TColumn = measuredDict.lookupOrDefault<std::string>("temperature", "T");
    std::vector<ChuteObservables> views;
    std::string files;
    for (const std::string& v : measuredDict.lookup<std::vector<std::string>>("views"))
    {
        const fs::path path = measuredCase.root() / v;
        if (!fs::exists(path))
        {
            throw measuredDict.error("measured profile " + measuredCase.display(path)
                                     + " does not exist", "views");
        }
        views.push_back(ChuteObservables::fromFile(path, uColumn, TColumn));
        files += (files.empty() ? "" : ", ") + measuredCase.display(path);
    }
    try
    {
        ChuteObservables::requireSameBins(views);
    }
    catch (const Error& error)
    {
        throw measuredDict.error("views: " + error.message() + " (" + files + ")", "views");
    }
    return views;
}

namespace
{

//- The number a model takes for an experiment's entry `e` (of dictionary `key`): a case-tree
//  model writes the number in the unit the model case writes the entry in (a value in another
//  unit is an error); the in-process continuum model reads constant/muIProperties with the
//  entry set, so any unit it accepts is converted (d43 included)
double experimentValue(const Dictionary& set, const Entry& e, const CaseTree& modelCase, bool inProcess)
{
    const std::string& key = e.keyword;
    const Quantity q = set.lookupQuantity(key);   // a number, with its unit where it has one
    const std::size_t slash = key.find('/', key.find('/') + 1);
    if (slash == std::string::npos)
    {
        throw set.error("experiments: '" + key + "' is not a dictionary path such as"
                        " constant/chuteProperties/sizes/small/width", key);
    }
    const fs::path file = modelCase.root() / key.substr(0, slash);
    const std::string entry = key.substr(slash + 1);
    if (inProcess)
    {
        const std::string edited = setEntryInText(readTextFile(file), file.string(), entry, e.valueText());
        return MuIProperties::read(Dictionary::parse(edited, file.string())).get(ContinuumModel::keyword(key));
    }
    const std::string unit = q.hasUnit ? q.unit.text : "";
    const std::string written = CaseVariant::writtenUnit(file, entry);
    if (!unit.empty() && unit != written)
    {
        throw set.error("experiments: '" + key + "' is given in [" + unit + "], the model case writes it in "
                        + (written.empty() ? std::string("no unit") : "[" + written + "]")
                        + ": give it in that unit", key);
    }
    return q.value;
}

} // namespace


std::vector<Experiment> readExperiments(const Dictionary& dict, const CaseTree& measuredCase,
                                        const CaseTree& modelCase, const Model& model, bool inProcess)
{
    std::vector<Experiment> experiments;
    const Dictionary all = dict.subOrEmptyDict("experiments");
    for (const Entry& e : all.entries())
    {
        if (!e.isDict())
        {
            throw all.error("experiments/" + e.keyword + ": a dictionary { measured DIR; set { ENTRY"
                            " VALUE; } } is expected", e.keyword);
        }
        Experiment x;
        x.name = e.keyword;
        x.measured = measuredCase.root() / e.dict->lookup<std::string>("measured");
        if (!fs::is_directory(x.measured))
        {
            throw e.dict->error("experiments/" + x.name + "/measured: " + measuredCase.display(x.measured)
                                + " is not a directory (relative to the measured case "
                                + measuredCase.display(measuredCase.root()) + ")", "measured");
        }
        const Dictionary& set = e.dict->subDict("set");
        for (const Entry& s : set.entries())
        {
            try
            {
                model.baseline(s.keyword);
                x.set[s.keyword] = experimentValue(set, s, modelCase, inProcess);
            }
            catch (const Error& error)
            {
                if (error.message().rfind("experiments:", 0) == 0) throw;
                throw set.error("experiments/" + x.name + "/set/" + s.keyword + ": " + error.message(),
                                s.keyword);
            }
            x.shown.push_back("`" + s.keyword + " " + s.valueText() + "`");
        }
        if (x.set.empty())
        {
            throw e.dict->error("experiments/" + x.name + "/set: no entry; an experiment differs from"
                                " the model case in at least one (e.g. the chute width)", "set");
        }
        experiments.push_back(std::move(x));
    }
    return experiments;
}

//- The noise estimate's settings (measured/halfWindow, profileFloor, resolution, ...; modelNoise
//  divided by the seeds each trial averages), each number within its documented range at its
//  line (docs/dictionaries.md)
NoiseSettings readNoiseSettings(const Dictionary& dict, const Dictionary& measuredDict, std::size_t seeds)
{
    NoiseSettings noiseSettings;
    noiseSettings.halfWindow = measuredDict.lookupOrDefault<int>("halfWindow", noiseSettings.halfWindow);
    measuredDict.requireRange("halfWindow", noiseSettings.halfWindow, 0, mostBins, true);
    noiseSettings.profileFloor = measuredDict.requireRange("profileFloor",
        measuredDict.lookupOrDefault<double>("profileFloor", noiseSettings.profileFloor), 0, 1, true);
    noiseSettings.correlationBiasDraws = measuredDict.lookupOrDefault<int>("correlationBiasDraws",
                                                                          noiseSettings.correlationBiasDraws);
    measuredDict.requireRange("correlationBiasDraws", noiseSettings.correlationBiasDraws, 0, mostSamples, true);
    // a model with its own sampling noise (the DEM chain): its variance, as a
    // multiple of the measured mean's, is added to the noise of the gap
    noiseSettings.modelNoise = dict.requireRange("modelNoise", dict.lookupOrDefault<double>("modelNoise", 0.0),
                                                 0, largestMultiple, true);
    noiseSettings.modelNoise /= double(seeds);
    noiseSettings.resolutionWeight = measuredDict.requireRange("resolutionWeight",
        measuredDict.lookupOrDefault<double>("resolutionWeight", noiseSettings.resolutionWeight), 0,
        largestMultiple, true);
    const Dictionary resolution = measuredDict.subOrEmptyDict("resolution");
    for (const char* scalar : {"flowHeight", "surfaceVelocity", "holdup"})
    {
        noiseSettings.scalarResolution[scalar] = resolution.requireRange(scalar,
            resolution.lookupOrDefault<double>(scalar, noiseSettings.scalarResolution[scalar]), 0, 1, false);
    }
    return noiseSettings;
}


MeasuredNoise measuredNoiseOf
(
    const Dictionary& dict, const Dictionary& measuredDict, const std::vector<std::string>& observables,
    const std::vector<std::string>& names, const std::vector<std::vector<ChuteObservables>>& experimentViews,
    const std::string& noiseType, const NoiseSettings& noiseSettings
)
{
    const double surfaceMargin = dict.requireRange("surfaceMargin",
        dict.lookupOrDefault<double>("surfaceMargin", 1.5), 0, mostBins, true);
    const int blockLength = measuredDict.lookupOrDefault<int>("blockLength", 2);
    measuredDict.requireRange("blockLength", blockLength, 1, mostBins, true);
    std::vector<ObservableLayout> parts;
    std::vector<std::unique_ptr<NoiseModel>> noises;
    std::vector<ChuteObservables> means;
    for (const std::vector<ChuteObservables>& v : experimentViews)
    {
        const ChuteObservables mean = ChuteObservables::mean(v);
        const double binHeight = mean.z.size() > 1 ? mean.z[1] - mean.z[0] : mean.z.empty() ? 0.0 : 2.0*mean.z[0];
        parts.push_back(ObservableLayout::forMeasured(observables, mean, surfaceMargin*binHeight));
        if (noiseType == "replicates")
        {
            noises.push_back(std::make_unique<ReplicateNoiseModel>(parts.back(), v[0], v[1], noiseSettings));
        }
        else
        {
            noises.push_back(std::make_unique<BlockBootstrapNoiseModel>(parts.back(), v,
                blockLength, 200, 1, noiseSettings));
        }
        means.push_back(mean);
    }
    MeasuredNoise m{ObservableLayout::combine(names, parts), nullptr, means};
    m.noise = experimentViews.size() == 1 ? std::move(noises.front())
        : std::make_unique<ExperimentsNoiseModel>(m.layout, std::move(noises));
    return m;
}


//- The baseline parameters to re-tune (retune { name { key ..; step ..; min ..; max ..; } }),
//  each key one the model has
std::vector<RetuneParameter> readRetune(const Dictionary& dict, Model& model)
{
    std::vector<RetuneParameter> retune;
    const Dictionary retuneDict = dict.subOrEmptyDict("retune");
    for (const Entry& e : retuneDict.entries())
    {
        if (!e.isDict()) continue;
        RetuneParameter p;
        p.key = e.dict->lookup<std::string>("key");
        p.step = e.dict->requireRange("step", e.dict->lookup<double>("step"), 0, largestValue);
        // unbounded when not given; given, a finite bound
        p.minimum = -HUGE_VAL;
        p.maximum = HUGE_VAL;
        if (e.dict->found("min"))
        {
            p.minimum = e.dict->requireRange("min", e.dict->lookup<double>("min"), -largestValue, largestValue,
                                             true);
        }
        if (e.dict->found("max"))
        {
            p.maximum = e.dict->requireRange("max", e.dict->lookup<double>("max"), p.minimum, largestValue);
        }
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
    return retune;
}


//- The study's settings (runBudget, the attribution's thresholds, the search's steps,
//  heldOut, probeSteps, the experiments' settings), each within its documented range
StudySettings readStudySettings(const Dictionary& dict, const std::vector<std::string>& observables,
                                double modelNoise, const std::vector<Experiment>& experiments)
{
    StudySettings settings;
    settings.runBudget = dict.lookup<int>("runBudget");
    settings.attribution.significance = dict.lookupOrDefault<double>("significance", 0.01);
    settings.attribution.shareThreshold = dict.lookupOrDefault<double>("shareThreshold", 0.5);
    settings.attribution.beatMargin = dict.lookupOrDefault<double>("beatMargin", 4.0);
    settings.attribution.ambiguityCosine = dict.lookupOrDefault<double>("ambiguityCosine", 0.95);
    settings.attribution.detectionMargin = dict.lookupOrDefault<double>("detectionMargin", 2.5);
    settings.attribution.decisiveLead = dict.lookupOrDefault<double>("decisiveLead", 3.0);
    // a model with sampling noise of its own: one run per trial size, so a look-alike is
    // judged by the shape of its signature, not by the χ² its one run happened to reach
    settings.attribution.runnerMustFit = modelNoise == 0.0;
    settings.nullSamples = dict.lookupOrDefault<int>("nullSamples", 1000);
    settings.seed = unsigned(dict.requireRange("seed", dict.lookupOrDefault<int>("seed", 1), 0, largestSeed, true));
    settings.bracketSteps = dict.lookupOrDefault<int>("bracketSteps", settings.bracketSteps);
    settings.calibrationEvaluations =
        dict.lookupOrDefault<int>("calibrationEvaluations", settings.calibrationEvaluations);
    settings.refineEvaluations = dict.lookupOrDefault<int>("refineEvaluations", settings.refineEvaluations);
    settings.maxEffects = dict.lookupOrDefault<int>("maxEffects", settings.maxEffects);
    settings.refitIterations = dict.lookupOrDefault<int>("refitIterations", settings.refitIterations);
    settings.candidateRetuneIterations =
        dict.lookupOrDefault<int>("candidateRetuneIterations", settings.candidateRetuneIterations);
    dict.requireRange("significance", settings.attribution.significance, 0, 1, false, "", true);
    dict.requireRange("shareThreshold", settings.attribution.shareThreshold, 0, 1, true);
    dict.requireRange("beatMargin", settings.attribution.beatMargin, 0, largestMultiple, true);
    dict.requireRange("ambiguityCosine", settings.attribution.ambiguityCosine, 0, 1, true);
    dict.requireRange("detectionMargin", settings.attribution.detectionMargin, 0, largestMultiple, true);
    dict.requireRange("decisiveLead", settings.attribution.decisiveLead, 0, 1e3, true);
    for (const auto& [key, value, least, most] : {std::tuple<const char*, int, int, int>
             {"nullSamples", settings.nullSamples, 10, mostSamples},
             {"runBudget", settings.runBudget, 1, mostRuns},
             {"bracketSteps", settings.bracketSteps, 0, mostDoublings},
             {"calibrationEvaluations", settings.calibrationEvaluations, 0, mostSteps},
             {"refineEvaluations", settings.refineEvaluations, 0, mostSteps},
             {"maxEffects", settings.maxEffects, 1, mostSteps},
             {"refitIterations", settings.refitIterations, 0, mostSteps},
             {"candidateRetuneIterations", settings.candidateRetuneIterations, 0, mostSteps}})
    {
        dict.requireRange(key, value, least, most, true);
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
        settings.probeSteps[e.keyword] = probeSteps.requireRange(e.keyword, probeSteps.lookup<double>(e.keyword),
                                                                 -largestValue, largestValue, true);
    }

    settings.experiments.push_back({});
    for (const Experiment& x : experiments) settings.experiments.push_back(x.set);
    return settings;
}

std::vector<double> readSeeds(const Dictionary& modelDict)
{
    const auto seeds = modelDict.lookup<std::vector<double>>("seeds");
    for (double seed : seeds) modelDict.requireRange("seeds", seed, 1, largestRandomSeed, true);
    return seeds;
}


//- The keywords of system/findMissingEffectDict (docs/dictionaries.md): an unknown one is an
//  error before any run (probeSteps and experiments/*/set hold names of candidates and model
//  entries, not looked into)
std::vector<std::string> keywords()
{
    std::vector<std::string> k{"observables", "candidates", "retune", "runBudget", "significance",
        "shareThreshold", "beatMargin", "ambiguityCosine", "decisiveLead", "detectionMargin", "surfaceMargin",
        "nullSamples", "seed", "modelNoise", "probeSteps", "bracketSteps", "refineEvaluations",
        "calibrationEvaluations", "candidateRetuneIterations", "maxEffects", "refitIterations",
        "secantProbes", "heldOut", "lookAlikes", "experiments/*/measured", "experiments/*/set"};
    for (const char* m : {"kind", "profiles", "law", "velocity", "temperature", "inProcess", "seeds",
                          "seedEntry"})
    {
        k.push_back(std::string("model/") + m);
    }
    for (const char* m : {"noiseModel", "views", "velocity", "temperature", "halfWindow", "profileFloor",
                          "correlationBiasDraws",
                          "resolution/flowHeight", "resolution/surfaceVelocity", "resolution/holdup",
                          "resolutionWeight", "blockLength"})
    {
        k.push_back(std::string("measured/") + m);
    }
    return k;
}

} // namespace missingEffectDict
} // namespace gf
