/*---------------------------------------------------------------------------*\
Description
    gf::FindMissingEffectCase: the driver of findMissingEffect
    (docs/findMissingEffect.md). From the model case's
    system/findMissingEffectDict (gf::missingEffectDict), in named steps:

        readDictionary   keywords, a-priori mismatches of the two cases
        makeModel        the model: a case-tree model (gf::CaseModel: copies
                         of the model case run as the DEM chain or
                         muIChuteFoam), the continuum model in-process
                         (gf::ContinuumModel), or a bulking law in-process
                         (gf::BulkingCase); with model/seeds averaged over
                         seeded runs (gf::SeedAveragedModel)
        makeStudy        the measured views and further experiments, their
                         noise, the parameters to re-tune, the settings
        (study)          gf::MissingEffectStudy::run
        writeCalibrated  <modelCase>.with<Effect> when an effect is named
        writeReport      postProcessing/findMissingEffect/ of the measured
                         case (gf::StudyReportWriter), plots with gnuplot

    Set-up errors (unknown effect or law, missing observable or column,
    budget too small) stop the study before any run; one study per measured
    case at a time (a gf::StageLock).

Usage
    gf::FindMissingEffectCase study(measuredDir, modelDir, args.commandLine(), log);
    return study.run();
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"
#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "discrepancy/FindMissingEffectDict.hpp"
#include "discrepancy/MissingEffectStudy.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gf
{

class BulkingCase;
class CaseModel;
class ContinuumModel;
class SeedAveragedModel;
struct ReportContext;

class FindMissingEffectCase
{
public:
    FindMissingEffectCase(const fs::path& measuredCase, const fs::path& modelCase,
                          std::string commandLine, const Log& log);
    ~FindMissingEffectCase();

    //- The whole study; returns the exit status (0)
    int run();

private:
    void readDictionary();
    void makeModel();
    //- The seeded average over the model when model/seeds asks for it
    void makeSeeded();
    MissingEffectStudy makeStudy();
    ReportContext reportContext(const StudyReport& report) const;
    //- The model case with the calibrated effects and baseline; returns its folder
    std::string writeCalibrated(const StudyReport& report) const;
    void writeReport(const StudyReport& report, const ReportContext& context) const;

    //- The model the study runs (the seeded average, or the one model)
    Model& model() const;
    const Dictionary& modelDict() const { return dict_.subDict("model"); }
    const Dictionary& measuredDict() const { return dict_.subDict("measured"); }

    const CaseTree measuredCase_;
    const fs::path modelDir_;
    const CaseTree modelCase_;
    const std::string commandLine_;
    const Log& log_;
    Dictionary dict_;
    std::vector<std::string> mismatches_;

    std::string kind_, noiseType_;
    bool trace_ = false, inProcess_ = false;
    std::vector<std::string> observables_;
    std::vector<std::string> candidates_;    //!< checked against the catalogue on reading
    std::unique_ptr<CaseModel> caseModel_;
    std::unique_ptr<BulkingCase> bulkingCase_;
    std::unique_ptr<ContinuumModel> continuum_;
    std::unique_ptr<SeedAveragedModel> seeded_;
    std::vector<ChuteObservables> measured_;

    std::vector<missingEffectDict::Experiment> experiments_;
    NoiseSettings noiseSettings_;
    std::optional<missingEffectDict::MeasuredNoise> noise_;
    std::vector<RetuneParameter> retune_;
    StudySettings settings_;
};

} // namespace gf
