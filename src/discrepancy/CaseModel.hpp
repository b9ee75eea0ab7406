/*---------------------------------------------------------------------------*\
Description
    gf::CaseModel: a gf::Model that works on case directories (DESIGN.md §7;
    the copies and edits are gf::CaseVariant's).
    Each run is a copy of the model case under
    <modelCase>/findMissingEffect/runs/NNN with the changed dictionary
    entries written into it (source-preserving edits) and listed in its file
    `changes`, run by its own Allrun; the observables are read back from its
    profiles table. A run whose `changes` match and whose table exists is
    reused, so nothing is rerun needlessly and an interrupted study resumes;
    a run whose Allrun ended with an error of its own (exit 1-125: no steady
    flow there, say) is marked `failed` and reused as that failure (delete it
    to run it again); one that could not run a program (126, 127) or that a
    signal ended is not;
    but only while the model case's own inputs (constant/, system/ but the
    study's system/findMissingEffectDict, its top-level files; kept with each
    run as `modelInputs`) are what they were when the run was made: after an
    edit of the model case, its runs are redone.
    A model measured through several views (the DEM chain: SV1, SV2) lists
    one table per view; its observables are their bin-by-bin mean.

    Allrun scripts find bin/RunFunctions through GF_PROJECT_DIR, which is
    set for the child from the first folder above the model case that holds
    bin/RunFunctions when it is not set already.

Usage
    gf::CaseModel model("cases/muIChute", "muIChuteFoam", {"postProcessing/muIChuteFoam/profiles.dat"});
    gf::ChuteObservables o = model.run({{"constant/muIProperties/wallFriction", 0.02}});
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "discrepancy/Model.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace gf
{

class CaseModel : public Model
{
public:
    CaseModel
    (
        const fs::path& modelCase, std::string kind, std::vector<std::string> profiles,
        std::string velocityColumn = "u", std::string temperatureColumn = "T"
    );

    std::string kind() const override { return kind_; }
    double baseline(const std::string& key) const override;

    //- Copy the inputs of `source` (gf::CaseVariant::copyInputs) to
    //  `target` and set `values` there, each with its `units` when listed (`lambda 1.9 [m^-1];`)
    static void copyCase(const fs::path& source, const fs::path& target, const ParameterValues& values,
                         const std::map<std::string, std::string>& units = {});

    int reused() const { return reused_; }
    //- The inputs of a case but the study's own findMissingEffectDict
    //  (gf::CaseVariant::inputsText): what a run's `modelInputs` must equal to be reused
    static std::string inputsText(const fs::path& modelCase);
    std::function<void(const std::string&)> log;   //!< one line per run, when set

protected:
    ChuteObservables evaluate(const ParameterValues& values) override;

private:
    //- The mean of the run's profile tables
    ChuteObservables read(const fs::path& dir) const;
    bool finished(const fs::path& dir) const;

    fs::path modelCase_;
    std::string kind_;
    std::vector<std::string> profiles_;
    std::string velocityColumn_, temperatureColumn_;
    fs::path runs_;
    int reused_ = 0;
};

} // namespace gf
