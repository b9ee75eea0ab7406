/*---------------------------------------------------------------------------*\
Description
    gf::SeedAveragedModel (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/SeedAveragedModel.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>

namespace gf
{

SeedAveragedModel::SeedAveragedModel(Model& model, std::string seedKey, std::vector<double> seeds)
:
    model_(model), seedKey_(std::move(seedKey)), seeds_(std::move(seeds))
{
    if (seeds_.empty())
    {
        throw Error("seeds: at least one seed");
    }
    std::vector<double> sorted = seeds_;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
        throw Error("seeds: a seed is listed twice (the runs would be the same sample)");
    }
    model_.baseline(seedKey_);   // throws when the model case has no such entry
}


ChuteObservables SeedAveragedModel::evaluate(const ParameterValues& values)
{
    if (values.count(seedKey_))
    {
        throw Error("seeds: the seed entry '" + seedKey_ + "' is also varied by the study");
    }
    const double own = model_.baseline(seedKey_);
    std::vector<ChuteObservables> runs;
    for (const double seed : seeds_)
    {
        ParameterValues v = values;
        if (seed != own) v[seedKey_] = seed;
        runs.push_back(model_.run(v));
    }
    return ChuteObservables::mean(runs);
}

} // namespace gf
