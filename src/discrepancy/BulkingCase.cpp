/*---------------------------------------------------------------------------*\
Description
    gf::BulkingCase (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/BulkingCase.hpp"

#include "bulking/BulkingModels.hpp"
#include "caseDict/Error.hpp"

#include <algorithm>

namespace gf
{

namespace
{

//- The columns of trackBoundary's zones.dat that the study reads
const std::vector<std::string>& zonesColumns()
{
    static const std::vector<std::string> c = {"time", "flowVelocity", "flowThickness", "erosionDepth"};
    return c;
}

//- Time by time mean of series with the same times. dv_f/dt is linear in v_f
//  (moving average and central differences on the same times), so the mean of
//  the views' dv_f/dt is that of the mean v_f.
FlowSeries meanSeries(const std::vector<FlowSeries>& views)
{
    FlowSeries m;
    m.time = views.front().time;
    const std::size_t n = m.size();
    const double w = 1.0/double(views.size());
    m.velocity.assign(n, 0.0);
    m.thickness.assign(n, 0.0);
    m.acceleration.assign(n, 0.0);
    for (const FlowSeries& v : views)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            m.velocity[i] += w*v.velocity[i];
            m.thickness[i] += w*v.thickness[i];
            m.acceleration[i] += w*v.acceleration[i];
        }
        m.initialBedLevel += w*v.initialBedLevel;
    }
    return m;
}

} // namespace


BulkingCase::BulkingCase
(
    const CaseTree& modelCase, const CaseTree& measuredCase,
    const Dictionary& modelDict, const Dictionary& measuredDict
)
{
    if (modelDict.found("law")) law_ = modelDict.lookupChoice("law", ErosionLaw::names());

    // the law's coefficients and the d43: where bulkingModels takes them
    bulking_ = BulkingModels::bulkingDict(modelCase);
    d43_ = BulkingModels::flowD43(measuredCase, bulking_);

    // the views: trackBoundary's zones.dat, each read as bulkingModels reads it
    const auto names = measuredDict.lookup<std::vector<std::string>>("views");
    std::vector<FlowSeries> series;
    std::vector<std::string> laws;
    for (const std::string& name : names)
    {
        const fs::path path = measuredCase.root() / name;
        const std::string shown = measuredCase.display(path);
        if (!fs::exists(path))
        {
            throw measuredDict.error("measured/views: " + shown + " does not exist", "views");
        }
        const DatTable table = DatTable::read(path);
        for (const std::string& column : zonesColumns())
        {
            if (table.hasColumn(column)) continue;
            throw measuredDict.error("measured/views: " + shown + " has no column '" + column + "'"
                + (column == "erosionDepth" ? " (the boundary trace)" : "")
                + ": a bulkingModels study compares trackBoundary's zones.dat", "views");
        }
        // the bulkingModels stage of the model case on this table: the series as
        // bulkingModels reads it (smoothingTime, initialBedLevel; `models` checked)
        const BulkingModels stage(modelCase, path);
        laws = stage.models();
        series.push_back(stage.series());
        if (series.back().time != series.front().time)
        {
            throw measuredDict.error("measured/views: " + shown + " has other times than "
                + measuredCase.display(measuredCase.root() / names.front())
                + ": the views are averaged time by time", "views");
        }
        views_.push_back(BulkingModel::observedTrace(series.back()));
    }

    if (law_.empty())
    {
        if (laws.size() != 1)
        {
            std::string listed;
            for (const std::string& l : laws) listed += " " + l;
            throw modelDict.error("model/law: give the erosion law, e.g. law fagentsBaloga2006;"
                                  " (bulking/models of system/postProcessDict names" + listed + ")", "law");
        }
        law_ = laws.front();
    }
    model_ = std::make_unique<BulkingModel>(meanSeries(series), law_, bulking_, d43_);
}


ParameterValues BulkingCase::caseEntries(const ParameterValues& values) const
{
    // a debulkingRate of <law>Coeffs wins over bulking's (DebulkingTerm::read): write it there
    const std::string coeffs = law_ + "Coeffs";
    const bool inCoeffs =
        bulking_.isDict(coeffs) && bulking_.subDict(coeffs).found(DebulkingTerm::keyword());
    ParameterValues entries;
    for (const auto& [key, value] : values)
    {
        entries[inCoeffs && key == BulkingModel::debulkingKey()
                ? model_->parameterKey(DebulkingTerm::keyword()) : key] = value;
    }
    return entries;
}


std::map<std::string, std::string> BulkingCase::units(const ParameterValues& entries) const
{
    const std::string coeffs = law_ + "Coeffs";
    const auto law = ErosionLaw::New(law_, bulking_.isDict(coeffs) ? bulking_.subDict(coeffs) : bulking_, d43_);
    const std::vector<std::string> parameters = law->parameterNames();
    std::map<std::string, std::string> units;
    for (const auto& [key, value] : entries)
    {
        const std::string name = key.substr(key.rfind('/') + 1);
        if (name == DebulkingTerm::keyword()) units[key] = "1/s";
        else if (std::find(parameters.begin(), parameters.end(), name) != parameters.end())
        {
            units[key] = law->parameterUnits(name);
        }
    }
    return units;
}

} // namespace gf
