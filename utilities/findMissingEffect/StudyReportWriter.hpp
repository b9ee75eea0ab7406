/*---------------------------------------------------------------------------*\
Description
    gf::StudyReportWriter: postProcessing/findMissingEffect/ of the measured
    case: report.md (verdict, scores table, fitted size with its interval,
    gap before/after per observable, runs used), report.json (the same,
    machine-readable), profiles.dat (measured against the model before
    and after, σ and whitened residuals per profile bin), scores.dat and a
    gnuplot script plots.gp for them (profiles and residual along depth,
    candidates' scores).

Usage
    gf::StudyReportWriter(layout, report, context).write(outputFolder);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "discrepancy/MissingEffectStudy.hpp"

#include <string>

namespace gf
{

struct ReportContext
{
    std::string measuredCase, modelCase, calibratedCase, command;
    int runBudget = 0, reusedRuns = 0;
    double significance = 0.0;
    std::string noiseModel;       //!< replicates or blockBootstrap
    double modelNoise = 0.0;      //!< the model's own variance / the measured mean's
};

class StudyReportWriter
{
public:
    StudyReportWriter(const ObservableLayout& layout, const StudyReport& report, ReportContext context);

    std::string markdown() const;
    std::string json() const;
    void write(const fs::path& folder) const;

private:
    const ObservableLayout& layout_;
    const StudyReport& report_;
    ReportContext context_;
};

} // namespace gf
