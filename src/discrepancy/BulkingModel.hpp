/*---------------------------------------------------------------------------*\
Description
    gf::BulkingModel: the bulkingModels stage evaluated in-process, a
    gf::Model of kind "bulkingModels": one erosion law (src/bulking), with
    its debulking term (gf::DebulkingTerm), driven by a measured flow series
    v_f(t), h(t) (trackBoundary's zones.dat), mapping its parameters to the
    boundary trace (observable `boundaryTrace`: predicted erosion depth at
    the series' times).

    Parameters are entries of the bulking sub-dictionary of
    system/postProcessDict, named by path:
        system/postProcessDict/bulking/debulkingRate                   [1/s]
        system/postProcessDict/bulking/<law>Coeffs/<parameter>         (e.g. lambda [m^-1])
    or by the part after "bulking/". Values are SI (the law's parameter units).
    The baseline is the dictionary's (debulkingRate 0 when absent, the law's
    defaults for the rest).

Usage
    gf::FlowSeries drive = gf::FlowSeries::fromZones(gf::DatTable::read(zones), 0.05);
    gf::BulkingModel model(drive, "fagentsBaloga2006", postProcessDict.subOrEmptyDict("bulking"), d43);
    gf::ChuteObservables o = model.run({{"system/postProcessDict/bulking/debulkingRate", 2.0}});
    gf::ChuteObservables measured = gf::BulkingModel::observedTrace(drive);
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/BedLevelModel.hpp"
#include "bulking/FlowSeries.hpp"
#include "discrepancy/Model.hpp"

#include <string>

namespace gf
{

class BulkingModel : public Model
{
public:
    //- `bulking`: the bulking sub-dictionary (the law's coefficients in <law>Coeffs, else in it)
    BulkingModel(FlowSeries drive, const std::string& law, const Dictionary& bulking, double d43);

    std::string kind() const override { return "bulkingModels"; }
    double baseline(const std::string& key) const override;

    //- "system/postProcessDict/bulking/"
    static const std::string& prefix();
    //- Path of the debulking rate entry
    static std::string debulkingKey() { return prefix() + DebulkingTerm::keyword(); }
    //- Path of a law parameter ("system/postProcessDict/bulking/lambdaCoeffs/lambda")
    std::string parameterKey(const std::string& parameter) const;

    //- The boundary trace of a series' observed erosion depth
    static ChuteObservables observedTrace(const FlowSeries& series);
    //- The boundary trace of a prediction
    static ChuteObservables trace(const FlowSeries& series, const BedLevelPrediction& prediction);

    const FlowSeries& drive() const { return drive_; }

protected:
    ChuteObservables evaluate(const ParameterValues& values) override;

private:
    //- "debulkingRate" or a parameter name of the law; throws for another entry
    std::string keyword(const std::string& key) const;

    FlowSeries drive_;
    std::string law_;
    Dictionary coeffs_;
    double d43_;
    DebulkingTerm debulking_;
};

} // namespace gf
