/*---------------------------------------------------------------------------*\
Description
    The readers of system/findMissingEffectDict (docs/dictionaries.md), for
    gf::FindMissingEffectCase: each entry within its documented range, an
    unknown keyword an error before any run; the measured views and their
    noise, the designed further experiments, the parameters to re-tune and
    the study's settings.

Usage
    const Dictionary dict = modelCase.readDict("system/findMissingEffectDict");
    dict.checkKeywords(gf::missingEffectDict::keywords());
    gf::StudySettings s = gf::missingEffectDict::readStudySettings(dict, observables, 0, {});
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "discrepancy/MissingEffectStudy.hpp"
#include "discrepancy/NoiseModel.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gf
{

class Dictionary;

namespace missingEffectDict
{

//- A designed further experiment (experiments/<name>): its measured case, relative to the
//  measured case of -case, and the model entries that make the model case that experiment
struct Experiment
{
    std::string name;
    fs::path measured;
    ParameterValues set;            //!< in the model's own numbers (see experimentValue)
    std::vector<std::string> shown; //!< "entry value [unit]" as the user wrote them
};

//- The compared observables of the measured case and the further experiments (each with its
//  own bins), their means and the noise estimated from their views
struct MeasuredNoise
{
    ObservableLayout layout;
    std::unique_ptr<NoiseModel> noise;
    std::vector<ChuteObservables> means;
};

//- The keywords of system/findMissingEffectDict (docs/dictionaries.md): an unknown one is an
//  error before any run (probeSteps, measured/resolution and experiments/*/set hold names of
//  candidates, observables and model entries, not looked into)
std::vector<std::string> keywords();

//- A word or a list of words: `profiles "a.dat";` or `profiles ("a.dat" "b.dat");`
std::vector<std::string> wordOrList(const Dictionary& dict, const std::string& key);

//- observables: known names; boundaryTrace is the one observable of a bulkingModels model
void checkObservables(const Dictionary& dict, const std::vector<std::string>& observables, bool trace);

//- candidates: effects of the catalogue (gf::EffectRegistry), each once; an error names
//  the dictionary's file and line before any run
std::vector<std::string> readCandidates(const Dictionary& dict);

//- lookAlikes: unset (nullopt: every catalogue effect the model can express that is not a
//  candidate) or effects of the catalogue, each once, none a candidate; an error names the
//  dictionary's file and line before any run
std::optional<std::vector<std::string>> readLookAlikes(const Dictionary& dict,
                                                       const std::vector<std::string>& candidates);

//- Entries that both cases state (chute slope, grain size, density) and that differ by more
//  than 0.1 %: reported before any run
std::vector<std::string> aPrioriMismatches(const CaseTree& measured, const CaseTree& model);

//- The profiles of the measured views (measured/views, relative to the measured case)
std::vector<ChuteObservables> measuredViews(const Dictionary& measuredDict, const CaseTree& measuredCase);

//- experiments { <name> { measured DIR; set { ENTRY VALUE; } } }
std::vector<Experiment> readExperiments(const Dictionary& dict, const CaseTree& measuredCase,
                                        const CaseTree& modelCase, const Model& model, bool inProcess);

//- model/seeds, each a valid controlDict randomSeed
std::vector<double> readSeeds(const Dictionary& modelDict);

//- The noise estimate's settings (modelNoise divided by the seeds each trial averages)
NoiseSettings readNoiseSettings(const Dictionary& dict, const Dictionary& measuredDict, std::size_t seeds);

MeasuredNoise measuredNoiseOf
(
    const Dictionary& dict, const Dictionary& measuredDict, const std::vector<std::string>& observables,
    const std::vector<std::string>& names, const std::vector<std::vector<ChuteObservables>>& experimentViews,
    const std::string& noiseType, const NoiseSettings& noiseSettings
);

//- The baseline parameters to re-tune, each key one the model has
std::vector<RetuneParameter> readRetune(const Dictionary& dict, Model& model);

//- The study's settings, each within its documented range
StudySettings readStudySettings(const Dictionary& dict, const std::vector<std::string>& observables,
                                double modelNoise, const std::vector<Experiment>& experiments);

} // namespace missingEffectDict
} // namespace gf
