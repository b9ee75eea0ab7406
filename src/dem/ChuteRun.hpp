/*---------------------------------------------------------------------------*\
Description
    gf::ChuteRun: the run control of demChuteFoam. Reads and validates the
    case's dictionaries (nothing is written when one is wrong), generates the
    packing and the LAMMPS input, then drives LAMMPS in process:

        fill (packed insertion) -> settle -> tilt -> flow until steady -> sample

    Flow statistics are sampled every 1/statsRate and averaged per steady-state
    interval into postProcessing/demChuteFoam/flowStats.dat; the paper's
    criterion plus a trend check decides when the flow is steady, after which
    sampleDuration of frames (dem/frames/frame_NNNNNN.gfr, every 1/frameRate) is
    recorded. Particle .vtp files every writeInterval (dem/VTK/particles.pvd),
    LAMMPS restarts every restartInterval (dem/restart/), resumed from the
    newest complete one when the case is rerun. A fresh run keeps the case's
    earlier outputs aside until it has succeeded (gf::DemOutputs).

    Outputs: dem/in.lammps dem/log.lammps dem/initial.data dem/chuteGeometry
    dem/frames/ dem/VTK/ dem/restart/ postProcessing/demChuteFoam/flowStats.dat

Usage
    gf::ChuteRun run(tree, messages);
    int status = run.execute(parallel);   // 0 sampled, 2 not steady by endTime, 3 stopped
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/Progress.hpp"

#include <functional>
#include <string>

namespace gf
{

struct RunMessages
{
    std::function<void(const std::string&)> info;
    std::function<void(const std::string&)> warning;
    Progress::Sink progress;
    std::function<void(bool)> setQuiet;   //!< silence the non-root ranks
};

class ChuteRun
{
public:
    enum Status { sampled = 0, notSteady = 2, stopped = 3 };

    ChuteRun(CaseTree tree, RunMessages messages);

    //- Validate everything and print the plan; throws gf::Error, writes nothing
    void prepare();
    //- Run (prepare() first); returns a Status
    int execute(bool parallel);

private:
    struct Impl;
    std::shared_ptr<Impl> impl_;
};

} // namespace gf
