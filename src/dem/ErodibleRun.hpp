/*---------------------------------------------------------------------------*\
Description
    gf::ErodibleRun: the run control of demChuteFoam for
    `substrate { type erodible; }` (paper §2.2): a transient flow released from
    a box onto an erodible bed held by a lip (gf::ErodibleChute).

        fill (packed insertion of base, bed, release) -> settle (vertical
        gravity, gate closed) -> tilt and relax (relaxTime) -> measure the bed
        top -> open the gate (t = 0) -> record frames

    No steady-state detection: frames dem/frame_NNNNNN.gfr every 1/frameRate
    from the opening of the gate for sampleDuration, or until every grain is
    slower than steadyState/stoppedVelocity (the chute is empty or at rest).
    Grains past the lip are removed in the outlet (fix evaporate every frame).
    Per frame, postProcessing/demChuteFoam/flowStats.dat: grains in the chute,
    grains removed, mean vx and the largest speed of the flowing grains.
    .vtp every writeInterval, restarts every restartInterval (resumed from the
    newest complete pair when rerun, as the fixed bed), -parallel as the fixed
    bed; earlier outputs kept aside until the run has succeeded (gf::DemOutputs).

    Outputs: dem/in.lammps dem/log.lammps dem/initial.data dem/chuteGeometry
    (periodic no, bedTop, gate, lip, windowCentre) dem/frames/ dem/VTK/
    dem/restart/ postProcessing/demChuteFoam/flowStats.dat

Usage
    gf::ErodibleRun run(tree, messages);
    run.prepare();                          // validates, writes nothing
    int status = run.execute(parallel);     // 0: frames recorded
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "dem/ChuteRun.hpp"

#include <memory>

namespace gf
{

class ErodibleRun
{
public:
    ErodibleRun(CaseTree tree, RunMessages messages);

    //- Validate everything and print the plan; throws gf::Error, writes nothing
    void prepare();
    //- Run (prepare() first); returns 0 when frames were recorded
    int execute(bool parallel);

private:
    struct Impl;
    std::shared_ptr<Impl> impl_;
};

} // namespace gf
