/*---------------------------------------------------------------------------*\
Description
    gf::BulkingCase: the model of kind bulkingModels of a findMissingEffect
    study and its measured boundary traces (docs/findMissingEffect.md,
    "Erodible beds"). The model is gf::BulkingModel, evaluated in-process
    (milliseconds a run; no case copies): one erosion law with its debulking
    term, its coefficients read from the model case's system/postProcessDict
    `bulking` sub-dictionary (the dictionary bulkingModels reads), driven by
    the measured flow series.

    Measured: one trackBoundary zones.dat per view (trackBoundary writes
    postProcessing/trackBoundary/zones.dat for the view it tracked: keep one
    per view). Each view's series is read as bulkingModels reads it, with the
    model case's settings (gf::BulkingModels: bulking/smoothingTime, and the
    `models` list checked). The views must have the same times. Their trace
    is the erosionDepth column; the drive is the views' mean v_f, h and dv_f/dt
    time by time. The prediction starts at erosion depth 0 (the initial bed
    level, trackBoundary's datum), not at the first frame's observed depth as
    bulkingModels does: a start at a measured depth would carry that frame's
    noise into every predicted frame.

    Property (model)     | Description                                   | Default
    law                  | the erosion law                               | bulking/models when it names one
    d43 (bulking)        | flow d43; else dem/chuteGeometry flowD43 of the measured case | 0

Usage
    gf::BulkingCase bulking(modelCase, measuredCase, dict.subDict("model"), dict.subDict("measured"));
    gf::MissingEffectStudy study(bulking.model(), layout, bulking.measured(), noise, ...);
    const gf::ParameterValues entries = bulking.caseEntries(report.calibratedBaseline);
    gf::CaseModel::copyCase(modelDir, calibrated, entries, bulking.units(entries));
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "discrepancy/BulkingModel.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gf
{

class BulkingCase
{
public:
    //- Reads and checks everything; throws gf::Error naming file and keyword
    BulkingCase
    (
        const CaseTree& modelCase, const CaseTree& measuredCase,
        const Dictionary& modelDict, const Dictionary& measuredDict
    );

    BulkingModel& model() { return *model_; }
    const std::string& law() const { return law_; }
    double d43() const { return d43_; }

    //- The observed boundary trace of each view, in the order of `views`
    const std::vector<ChuteObservables>& views() const { return views_; }
    //- Their mean, time by time
    ChuteObservables measured() const { return ChuteObservables::mean(views_); }

    //- The entries of the model case that carry `values` (a debulkingRate set in
    //  <law>Coeffs wins over bulking's, so the rate is written there)
    ParameterValues caseEntries(const ParameterValues& values) const;
    //- The units of each entry ("1/s", "m^-1"), to write values into a case
    std::map<std::string, std::string> units(const ParameterValues& entries) const;

private:
    std::string law_;
    double d43_ = 0.0;
    Dictionary bulking_;
    std::vector<ChuteObservables> views_;
    std::unique_ptr<BulkingModel> model_;
};

} // namespace gf
