/*---------------------------------------------------------------------------*\
Description
    gf::BulkingModel (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/BulkingModel.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>

namespace gf
{

BulkingModel::BulkingModel(FlowSeries drive, const std::string& law, const Dictionary& bulking, double d43)
:
    drive_(std::move(drive)),
    law_(law),
    coeffs_(bulking.isDict(law + "Coeffs") ? bulking.subDict(law + "Coeffs") : bulking),
    d43_(d43),
    debulking_(DebulkingTerm::read(bulking, coeffs_))
{
    if (drive_.acceleration.size() != drive_.size()) drive_.differentiate(0.0);
    ErosionLaw::New(law_, coeffs_, d43_);   // an unknown law lists the valid ones
}


const std::string& BulkingModel::prefix()
{
    static const std::string p = "system/postProcessDict/bulking/";
    return p;
}


std::string BulkingModel::parameterKey(const std::string& parameter) const
{
    return prefix() + law_ + "Coeffs/" + parameter;
}


std::string BulkingModel::keyword(const std::string& key) const
{
    std::string k = key.rfind(prefix(), 0) == 0 ? key.substr(prefix().size()) : key;
    const std::string coeffs = law_ + "Coeffs/";
    if (k.rfind(coeffs, 0) == 0) k = k.substr(coeffs.size());
    if (k == DebulkingTerm::keyword()) return k;
    const std::vector<std::string> names = ErosionLaw::New(law_, coeffs_, d43_)->parameterNames();
    if (k.find('/') == std::string::npos && std::find(names.begin(), names.end(), k) != names.end())
    {
        return k;
    }
    std::string valid = DebulkingTerm::keyword();
    for (const std::string& n : names) valid += " " + n;
    throw Error("parameter '" + key + "' is not an entry of the bulking model (" + law_
                + "); its entries: " + valid);
}


double BulkingModel::baseline(const std::string& key) const
{
    const std::string k = keyword(key);
    if (k == DebulkingTerm::keyword()) return debulking_.rate();
    return ErosionLaw::New(law_, coeffs_, d43_)->parameter(k);
}


ChuteObservables BulkingModel::observedTrace(const FlowSeries& series)
{
    if (series.observedErosion.size() != series.size())
    {
        throw Error("bulkingModels: the flow series has no observed erosion depth");
    }
    ChuteObservables o;
    o.traceTime = series.time;
    o.erosionDepth = series.observedErosion;
    return o;
}


ChuteObservables BulkingModel::trace(const FlowSeries& series, const BedLevelPrediction& prediction)
{
    ChuteObservables o;
    o.traceTime = series.time;
    o.erosionDepth = prediction.erosionDepth;
    return o;
}


ChuteObservables BulkingModel::evaluate(const ParameterValues& values)
{
    const std::unique_ptr<ErosionLaw> law = ErosionLaw::New(law_, coeffs_, d43_);
    DebulkingTerm debulking = debulking_;
    for (const auto& [key, value] : values)
    {
        const std::string k = keyword(key);
        if (k == DebulkingTerm::keyword()) debulking = DebulkingTerm(value);
        else law->setParameter(k, value);
    }
    return trace(drive_, predictBedLevel(*law, drive_, debulking));
}

} // namespace gf
