/*---------------------------------------------------------------------------*\
Description
    gf::SeedAveragedModel: a model with sampling noise of its own (the DEM
    chain: each run is one chaotic sample of the flow, its packing and
    particle draw set by a random seed) run once per seed at every parameter
    set; its observables are the mean over the seeds, whose sampling variance
    is 1/N of one run's (findMissingEffect divides modelNoise by N). The run
    with the model case's own seed is the model case's run (no seed entry
    written), so runs made without seeds are reused.

Usage
    gf::SeedAveragedModel seeds(caseModel, "system/controlDict/randomSeed", {1001, 1002});
    gf::ChuteObservables o = seeds.run({{"constant/granularProperties/wallFriction", 0.09}});
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Model.hpp"

#include <string>
#include <vector>

namespace gf
{

class SeedAveragedModel : public Model
{
public:
    //- `seedKey`: the dictionary path of the seed entry; `seeds`: at least one, distinct
    SeedAveragedModel(Model& model, std::string seedKey, std::vector<double> seeds);

    std::string kind() const override { return model_.kind(); }
    double baseline(const std::string& key) const override { return model_.baseline(key); }
    std::size_t seeds() const { return seeds_.size(); }

protected:
    ChuteObservables evaluate(const ParameterValues& values) override;

private:
    Model& model_;
    std::string seedKey_;
    std::vector<double> seeds_;
};

} // namespace gf
