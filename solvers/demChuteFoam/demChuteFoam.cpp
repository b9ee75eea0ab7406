/*---------------------------------------------------------------------------*\
Description
    demChuteFoam: DEM of steady granular chute flow over a fixed rough bed
    (or, with substrate { type erodible; }, of a transient release over an
    erodible bed held by a lip: src/dem/ErodibleRun.hpp),
    LAMMPS driven in process through its C library API. Fill, settle, tilt,
    flow until the paper's steady-state criterion holds, then record frames.
    The substrate's driver is selected at run time by its name
    (gf::DemDriver::New, src/dem/DemDriver.hpp). See docs/demChuteFoam.md.

    Exit status: 0 frames recorded; 1 bad input or a LAMMPS error; 2 the flow
    was not steady by endTime; 3 the flow stopped (jammed). A fresh run keeps
    the case's earlier outputs aside until it has succeeded (src/dem/DemOutputs.hpp).

Usage
    demChuteFoam -case cases/chuteFixed38
    mpirun -np 2 demChuteFoam -case cases/chuteFixed38 -parallel
\*---------------------------------------------------------------------------*/

#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/EarlierOutputs.hpp"
#include "dem/DemDriver.hpp"
#include "dem/LammpsSession.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace
{

// LAMMPS calls exit(1) on any error, past every destructor: put back the earlier outputs
// that the run had moved aside (after the message, which reads the run's dem/log.lammps)
void restoreEarlierOutputs(const std::string& why)
{
    const std::size_t n = gf::EarlierOutputs::restoreArmed();
    if (n > 0)
    {
        std::cout << why << ": its outputs are removed and the " << n
                  << " earlier outputs of the case put back" << std::endl;
    }
    // the case's .demChuteFoam.lock: emptied as a normal end empties it
    gf::RunLock::releaseAll();
}

// LAMMPS calls exit(1) on any error; say which command failed and what LAMMPS said
void explainLammpsExit()
{
    if (!gf::LammpsSession::inCommand())
    {
        restoreEarlierOutputs("the run ended before it had finished");
        return;
    }
    std::string reason;
    std::ifstream log(gf::LammpsSession::logFile());
    for (std::string line; std::getline(log, line);)
    {
        if (line.rfind("ERROR", 0) == 0)
        {
            reason = line;
        }
    }
    std::cerr << "demChuteFoam: LAMMPS stopped in command '" << gf::LammpsSession::currentCommand()
              << "'" << (reason.empty() ? "" : ": " + reason) << " (see "
              << gf::LammpsSession::logFile() << " in the case)" << std::endl;
    restoreEarlierOutputs("LAMMPS stopped the run");
}

} // namespace

int main(int argc, char** argv)
{
    gf::ArgSpec spec("demChuteFoam",
        "DEM of steady chute flow over a fixed rough bed (LAMMPS through its C library API)");
    spec.allowParallel();
    spec.addBoolOption("dryRun", "check the dictionaries, print the plan, write nothing");
    spec.addDictionary("constant/chuteProperties");
    spec.addDictionary("constant/granularProperties");
    spec.addDictionary("system/controlDict");
    spec.addDictionary("system/demDict");
    spec.addExample("demChuteFoam -case cases/chuteFixed38");
    spec.addExample("mpirun -np 2 demChuteFoam -case cases/chuteFixed38 -parallel");

    return gf::runApplication(spec, argc, argv, [](const gf::ArgList& args, gf::Log& log)
    {
        gf::RunMessages messages;
        messages.info = [&log](const std::string& s) { log.info(s); };
        messages.warning = [&log](const std::string& s) { log.warning(s); };
        messages.progress = log.progressSink();
        messages.setQuiet = [&log](bool q) { log.quiet = q; };

        // the substrate's driver, by constant/chuteProperties substrate/type (gf::DemDriver)
        const std::unique_ptr<gf::DemDriver> run = gf::DemDriver::New(gf::CaseTree(args.caseDir()),
                                                                      messages);
        run->prepare();
        if (args.found("dryRun"))
        {
            log.info("dictionaries are valid (dry run: nothing written)");
            return 0;
        }
        // the handler reads the session's static strings: construct them before
        // registering it, so that they are destroyed after it runs
        (void)gf::LammpsSession::currentCommand();
        (void)gf::LammpsSession::logFile();
        std::atexit(explainLammpsExit);
        return run->execute(args.parallel());
    });
}
