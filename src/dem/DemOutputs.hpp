/*---------------------------------------------------------------------------*\
Description
    gf::DemOutputs: what a demChuteFoam run (fixed or erodible bed) does with
    the outputs of an earlier run of the case (docs/demChuteFoam.md, "Earlier
    outputs"), one guard for every substrate (gf::DemDriver) over
    gf::EarlierOutputs (folder <case>/.demChuteFoam.previous):

      - a resume (a complete restart pair in dem/restart) continues in place;
      - a fresh start moves the earlier outputs aside (rename) before it writes;
      - finish(0) removes them; finish(status != 0), an exception (the guard
        destroyed unfinished) or an exit() while they are held
        (EarlierOutputs::restoreArmed in the executable's exit handler) puts
        them back and removes what the failed run wrote;
      - a start that finds them held (the run over them was killed) resumes
        that run when it left a restart pair (they stay held until it
        finishes), otherwise puts them back, then starts afresh.

    A run over a case with no earlier outputs holds nothing: when it fails,
    what it wrote stays (its dem/log.lammps, flowStats.dat), as before.
    In parallel runs every rank calls start() (all look for the restart
    before rank 0 moves anything); only rank 0 moves files and reports.
    One run per case at a time: rank 0 holds <case>/.demChuteFoam.lock
    (gf::RunLock) from start() on; a second run stops with an error naming
    the holder's pid and host before it touches anything, and the lock of a
    killed run is taken over with a message.

Usage
    gf::DemOutputs outputs(caseRoot, messages.info);
    const auto resume = outputs.start(parallel);   // before LAMMPS opens dem/log.lammps
    ... the run ...
    return outputs.finish(status);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/EarlierOutputs.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace gf
{

namespace fs = std::filesystem;

class DemOutputs
{
public:
    using Resume = std::optional<std::pair<fs::path, fs::path>>;

    DemOutputs(const fs::path& caseRoot, std::function<void(const std::string&)> info);
    //- Restores the earlier outputs when finish() was not reached (an exception)
    ~DemOutputs();
    DemOutputs(const DemOutputs&) = delete;
    DemOutputs& operator=(const DemOutputs&) = delete;

    //- The newest complete restart pair to resume from, if any; on rank 0 the earlier
    //  outputs are recovered, kept or set aside first (see above)
    Resume start(bool parallel);
    //- The run's exit status: 0 removes the earlier outputs, any other puts them back
    int finish(int status);

    //- The outputs of demChuteFoam a fresh run replaces, relative to the case
    static std::vector<fs::path> outputs();

private:
    void report(const std::string& s) const { if (info_) info_(s); }
    void restoreAndSay(const std::string& why);

    std::optional<StageLock> lock_;      //!< rank 0, from start() to the guard's end
    EarlierOutputs earlier_;
    std::function<void(const std::string&)> info_;
    fs::path root_;
    bool rankZero_ = true;
    bool started_ = false;
};

} // namespace gf
