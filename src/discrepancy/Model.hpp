/*---------------------------------------------------------------------------*\
Description
    gf::Model: anything that maps parameter values to chute observables. A
    parameter is named by its case-relative dictionary path, e.g.
    "constant/muIProperties/muS"; run() takes absolute values for the
    parameters that differ from the model case (its baseline) and counts
    the runs, so a study can keep to its budget.

    Implementations: gf::ContinuumModel (muIChuteFoam in-process); the
    case-tree model (a copy of the model case per run, run by its Allrun)
    belongs to utilities/findMissingEffect.

Usage
    gf::ChuteObservables o = model.run({{"constant/muIProperties/muS", 0.39}});
    double muS = model.baseline("constant/muIProperties/muS");
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/ChuteObservables.hpp"

#include <map>
#include <string>

namespace gf
{

using ParameterValues = std::map<std::string, double>;

class Model
{
public:
    virtual ~Model() = default;

    //- The kind that effects map their keys for ("muIChuteFoam", "demChuteFoam")
    virtual std::string kind() const = 0;
    //- The model case's value of a parameter
    virtual double baseline(const std::string& key) const = 0;

    ChuteObservables run(const ParameterValues& values)
    {
        ++runs_;
        return evaluate(values);
    }
    int runs() const { return runs_; }

protected:
    virtual ChuteObservables evaluate(const ParameterValues& values) = 0;

private:
    int runs_ = 0;
};

} // namespace gf
