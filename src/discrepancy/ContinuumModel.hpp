/*---------------------------------------------------------------------------*\
Description
    gf::ContinuumModel: the muIChuteFoam model evaluated in-process (no case
    directory): a gf::Model of kind "muIChuteFoam" whose parameters are the
    keywords of constant/muIProperties, named by path
    ("constant/muIProperties/wallFriction") or by keyword alone.

Usage
    gf::ContinuumModel model(properties);
    gf::ChuteObservables o = model.run({{"constant/muIProperties/wallFriction", 0.05}});
\*---------------------------------------------------------------------------*/
#pragma once

#include "continuum/MuIChuteSolver.hpp"
#include "discrepancy/Model.hpp"

namespace gf
{

class ContinuumModel : public Model
{
public:
    explicit ContinuumModel(MuIProperties baseline, MuINumerics numerics = MuINumerics());

    std::string kind() const override { return "muIChuteFoam"; }
    double baseline(const std::string& key) const override;

    //- The muIProperties keyword of a parameter path; throws for another dictionary
    static std::string keyword(const std::string& key);

    static ChuteObservables observables(const MuIChuteSolution& solution);

protected:
    ChuteObservables evaluate(const ParameterValues& values) override;

private:
    MuIProperties baseline_;
    MuIChuteSolver solver_;
};

} // namespace gf
