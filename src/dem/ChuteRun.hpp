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

    The substrate `fixed` of gf::DemDriver, which holds the preparation, the
    session, restarts and messages; this class adds the phases above.

Usage
    auto run = gf::DemDriver::New(tree, messages);   // substrate { type fixed; }
    int status = run->execute(parallel);   // 0 sampled, 2 not steady by endTime, 3 stopped
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/DatWriter.hpp"
#include "dem/DemDriver.hpp"
#include "dem/FlowStatistics.hpp"
#include "dem/SteadyStateDetector.hpp"
#include "granular/ChuteGeometry.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

struct ParticleArrays;

class ChuteRun : public DemDriver
{
public:
    using DemDriver::DemDriver;

    std::string type() const override { return "fixed"; }

private:
    //- The state beside a LAMMPS restart: what the driver needs to continue
    struct State
    {
        long frameCount = 0;          // frame periods since the tilt
        bool sampling = false;
        long sampleStart = 0;
        std::vector<FlowInterval> intervals;
    };
    //- What the flow loop works with
    struct Loop
    {
        SteadyStateDetector detector;
        FlowStatistics stats;
        DatTable table;
        std::unique_ptr<Progress> progress;
        double outputSeconds = 0, frameSeconds = 0;
        long framesWritten = 0;
    };

    void readSubstrate(Dictionary& chuteDict) override;
    std::vector<std::string> chuteKeywords() const override;
    std::vector<std::string> demKeywords() const override;
    void schedule(const Dictionary& demDict) override;
    ChutePacking pack() override;
    const ChuteGeometry& geometry() const override { return *chute_; }
    void describe(const ChutePacking& packing) override;
    std::string timeOrigin() const override { return "the tilt"; }
    void startFresh(const ChutePacking& packing) override;
    long readState(const fs::path& file) override;
    std::string stateText(long frame) override;
    void loadRestart(const std::string& file) override;
    int flow(long startFrame, bool resumed) override;

    //- dem/in.lammps with the flow run's length
    void writeInput(long flowSteps, const std::string& note) const;
    //- The detector, statistics table and progress of a flow from the restored state
    Loop startLoop(long k) const;
    //- The statistics, frame and VTK file of frame k from one gather; true when a
    //  steady-state interval ended with it
    bool output(long k, bool statsNow, bool vtkNow, const ParticleArrays& a, Loop& loop);
    //- Steady at frame k: the sample starts with this frame
    void startSampling(long k, const ParticleArrays& a, Loop& loop);
    //- dem/in.lammps as run and the closing messages
    void report(int status, long k, long firstK, bool resumed, double runSeconds,
                const Loop& loop) const;

    std::optional<ChuteGeometry> chute_;
    double baseTop_ = 0;
    State state_;
    long framesPerInterval_ = 0, framesToEnd_ = 0;
};

} // namespace gf
