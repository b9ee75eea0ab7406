/*---------------------------------------------------------------------------*\
Description
    gf::DemOutputs (DemOutputs.hpp): the earlier outputs of a demChuteFoam case
    kept until a new run has succeeded.
\*---------------------------------------------------------------------------*/
#include "dem/DemOutputs.hpp"

#include "caseDict/Error.hpp"
#include "dem/LammpsSession.hpp"
#include "dem/RestartFiles.hpp"

namespace gf
{

std::vector<fs::path> DemOutputs::outputs()
{
    return {"dem/frames", "dem/VTK", "dem/restart", "dem/in.lammps", "dem/log.lammps",
            "dem/log.lammps.resumed", "dem/initial.data", "dem/chuteGeometry",
            "postProcessing/demChuteFoam/flowStats.dat"};
}

DemOutputs::DemOutputs(const fs::path& caseRoot, std::function<void(const std::string&)> info)
:
    earlier_(caseRoot, "demChuteFoam", outputs()),
    info_(std::move(info)),
    root_(fs::absolute(caseRoot))
{}

DemOutputs::~DemOutputs()
{
    if (!started_ || !rankZero_) return;
    try
    {
        restoreAndSay("this run failed");
    }
    catch (const Error& e)
    {
        report(std::string("the earlier outputs could not all be put back: ") + e.what()
               + "; the next run puts back the rest");
    }
}

void DemOutputs::restoreAndSay(const std::string& why)
{
    started_ = false;
    const std::size_t n = earlier_.restore();
    if (n > 0)
    {
        report(why + ": its outputs are removed and the " + std::to_string(n)
               + " earlier outputs of the case put back from " + earlier_.folderName());
    }
}

DemOutputs::Resume DemOutputs::start(bool parallel)
{
    // every rank looks for the restart before rank 0 moves anything; the answer does not
    // change by what rank 0 then does: outputs are set aside only when there is no complete
    // pair, so a held folder never holds one and putting it back brings none
    const Resume resume = RestartFiles(root_ / "dem" / "restart").newest();
    rankZero_ = LammpsSession::worldRank(parallel) == 0;
    if (rankZero_)
    {
        // one run per case at a time: a second one stops here, naming the holder, before it
        // has looked at (or moved) anything of the first one's
        lock_.emplace(CaseTree(root_), "demChuteFoam", std::vector<std::string>{""},
                      [this](const std::string& w) { report(w); });
    }
    LammpsSession::worldBarrier(parallel);
    if (rankZero_)
    {
        const std::size_t back = earlier_.finishInterrupted();
        if (back > 0)
        {
            report("put back " + std::to_string(back) + " earlier outputs that a killed run had"
                   " begun to move (" + earlier_.folderName() + ")");
        }
        if (earlier_.held())
        {
            if (resume)
            {
                earlier_.claim();
                report("an interrupted run over earlier outputs is resumed; the "
                       + std::to_string(earlier_.heldCount()) + " earlier outputs stay in "
                       + earlier_.folderName() + " until it has finished");
            }
            else
            {
                const std::size_t n = earlier_.restore();
                report("put back the " + std::to_string(n) + " earlier outputs of the case from "
                       + earlier_.folderName() + ": the run started over them was interrupted"
                       " and left no restart to resume from");
            }
        }
        if (!resume)
        {
            const std::size_t n = earlier_.setAside();
            if (n > 0)
            {
                report("the " + std::to_string(n) + " earlier outputs of the case (dem/frames, "
                       "dem/restart, ...) are moved to " + earlier_.folderName()
                       + " until this run has finished");
            }
        }
    }
    LammpsSession::worldBarrier(parallel);
    started_ = true;
    return resume;
}

int DemOutputs::finish(int status)
{
    if (!started_ || !rankZero_)
    {
        started_ = false;
        return status;
    }
    if (status == 0)
    {
        started_ = false;
        if (earlier_.held())
        {
            earlier_.discard();
            report("removed the earlier outputs (" + earlier_.folderName() + ")");
        }
        return status;
    }
    restoreAndSay("this run did not succeed (exit status " + std::to_string(status) + ")");
    return status;
}

} // namespace gf
