/*---------------------------------------------------------------------------*\
Description
    gf::StudyReportWriter: postProcessing/findMissingEffect/ of the measured
    case: report.md (verdict, scores table, fitted size with its interval,
    gap before/after per observable, runs used), report.json (the same,
    machine-readable), profiles.dat (measured against the model before
    and after, σ and whitened residuals per profile bin), for a boundary
    trace trace.dat (the same per trace time), scores.dat and a gnuplot
    script plots.gp for them (profiles and residual along depth, the trace
    and its residual against time, candidates' scores).

Usage
    gf::StudyReportWriter(layout, report, context).write(outputFolder);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "discrepancy/MissingEffectStudy.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace gf
{

struct ReportContext
{
    std::string measuredCase, modelCase, calibratedCase, command;
    int runBudget = 0, reusedRuns = 0;
    double significance = 0.0;
    std::string noiseModel;       //!< replicates or blockBootstrap
    double modelNoise = 0.0;      //!< the model's own variance / the measured mean's
    int modelSeeds = 1;           //!< the model is the mean of this many seeded runs
    bool inProcess = false;       //!< evaluated in-process (bulkingModels), not case runs
    //- What the measured and the model case both state and differ in (slope, grain size,
    //  density), found before any run
    std::vector<std::string> aPrioriMismatches;
    //- Further experiments (findMissingEffectDict experiments): one line each, its measured
    //  case and the model entries it sets
    std::vector<std::string> experiments;
};

class StudyReportWriter
{
public:
    StudyReportWriter(const ObservableLayout& layout, const StudyReport& report, ReportContext context);

    std::string markdown() const;
    std::string json() const;
    void write(const fs::path& folder) const;

private:
    //- profiles.dat and the depth-profile plots (velocity, temperature)
    void writeProfiles(const fs::path& folder, std::ostream& gp) const;
    //- trace.dat and the time-axis plot of the boundary trace
    void writeTrace(const fs::path& folder, std::ostream& gp) const;
    //- scores.dat and its plot
    void writeScores(const fs::path& folder, std::ostream& gp) const;

    //- Per compared entry: measured, model case, re-tuned, with effect, sigma, residuals before and after
    static constexpr int columnsPerEntry = 7;
    static void addEntryColumns(std::vector<DatColumn>& columns, const std::string& name, const std::string& units);
    void addEntry(std::vector<double>& row, Eigen::Index i) const;

    const ObservableLayout& layout_;
    const StudyReport& report_;
    ReportContext context_;
};

} // namespace gf
