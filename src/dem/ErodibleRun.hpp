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

    The substrate `erodible` of gf::DemDriver, which holds the preparation,
    the session, restarts and messages; this class adds the phases above.

Usage
    auto run = gf::DemDriver::New(tree, messages);   // substrate { type erodible; }
    run->prepare();                          // validates, writes nothing
    int status = run->execute(parallel);     // 0: frames recorded
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/DatWriter.hpp"
#include "dem/DemDriver.hpp"
#include "dem/ErodibleChute.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

class ErodibleRun : public DemDriver
{
public:
    using DemDriver::DemDriver;

    std::string type() const override { return "erodible"; }

private:
    //- The driver state beside a LAMMPS restart
    struct State
    {
        long frameCount = 0;
        double bedTop = 0;
    };

    void readSubstrate(Dictionary& chuteDict) override;
    std::vector<std::string> chuteKeywords() const override;
    std::vector<std::string> demKeywords() const override;
    void schedule(const Dictionary& demDict) override;
    ChutePacking pack() override;
    const ChuteGeometry& geometry() const override { return chute_->chute; }
    void describe(const ChutePacking& packing) override;
    std::string timeOrigin() const override { return "the gate opened"; }
    void startFresh(const ChutePacking& packing) override;
    long readState(const fs::path& file) override;
    std::string stateText(long frame) override;
    void loadRestart(const std::string& file) override;
    int flow(long startFrame, bool resumed) override;

    //- Issue commands that a replay of dem/in.lammps needs too
    void issue(const std::vector<std::string>& lines);
    //- dem/in.lammps: the commands up to the opening and the flow run's length
    void writeInput(long flowSteps, const std::string& note) const;
    //- postProcessing/demChuteFoam/flowStats.dat, with the rows up to a resumed frame
    DatTable startTable(bool resumed) const;
    //- The statistics row, frame and VTK file of frame k; true when every grain is slower
    //  than stoppedVelocity
    bool output(long k, DatTable& table);

    std::optional<ErodibleChute> chute_;
    double relaxTime_ = 0;
    State state_;
    std::size_t releaseGrains_ = 0;        //!< the last grains of the packing
    std::vector<std::string> preFlow_;     //!< the commands up to the opening, for dem/in.lammps
};

} // namespace gf
