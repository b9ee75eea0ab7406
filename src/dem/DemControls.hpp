/*---------------------------------------------------------------------------*\
Description
    gf::DemControls: run control of demChuteFoam from system/controlDict and
    system/demDict, SI, validated before anything reaches LAMMPS.

    system/controlDict
    Property        | Description                                       | Required | Default | Units
    endTime         | longest flow time after the tilt                  | yes      |         | s
    sampleDuration  | time of frames recorded once the flow is steady   | yes      |         | s
    frameRate       | frames per second (1/frameRate a multiple of Δt)  | no       | 1800    | Hz
    writeInterval   | particle .vtp output interval (0 = none)          | no       | 0.05    | s
    restartInterval | LAMMPS restart interval (0 = none)                | no       | 0.5     | s
    randomSeed      | seed of the packing and size sampling             | no       | 12345   |

    system/demDict
    Property         | Description                                       | Required | Default | Units
    rayleighFraction | Δt = largest divisor of 1/frameRate <= this × T_R(d_min) | no | 0.2 |
    timeStep         | explicit Δt instead (must divide 1/frameRate)     | no       |         | s
    neighbourSkin    | neighbour-list skin                               | no       | 0.25    | length
    fillFraction     | solid fraction of the packed insertion            | no       | 0.3     |
    settleTime       | settling time under vertical gravity              | no       | 0.15    | s
    startVelocity    | start-up shear: vx from 0 at the base to this at the top | no | 1     | m/s
    statsRate        | flow statistics samples per second                | no       | 1800    | Hz
    decomposition    | MPI domain grid: auto (LAMMPS's) or slabs (cuts along x only: processors * 1 1) | no | auto |
    steadyState/interval        | averaging interval                     | no       | 0.25    | s
    steadyState/tolerance       | relative change of mean velocity       | no       | 0.05    |
    steadyState/stdTolerance    | relative change of velocity std        | no       | 0.05    |
    steadyState/heightTolerance | relative change of flow height         | no       | 0.1     |
    steadyState/trendTolerance  | change of the fitted mean velocity over the window | no | 0.05 |
    steadyState/intervals       | consecutive intervals compared         | no       | 3       |
    steadyState/stoppedVelocity | below this the flow counts as stopped  | no       | 0.01    | m/s
    steadyState/earliestTime    | no window ending before this is steady | no       | 0       | s

Usage
    gf::DemControls c = gf::DemControls::fromDicts(controlDict, demDict, material);
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gf
{

class Dictionary;
class Material;

struct SteadyStateCriteria
{
    double interval = 0.25;          // s, paper §2.3
    double tolerance = 0.05;         // paper §2.3: mean velocity (DEM)
    double stdTolerance = 0.05;      // paper §2.3: velocity standard deviation
    double heightTolerance = 0.1;    // paper §2.3: flow height
    double trendTolerance = 0.05;
    int intervals = 3;
    double stoppedVelocity = 0.01;
    double earliestTime = 0;         // s after the tilt: no interval ending earlier is steady
};

class DemControls
{
public:
    //- The keywords demChuteFoam reads: system/controlDict (`application` too, as in
    //  OpenFOAM), system/demDict (an erodible bed adds relaxTime); for checkKeywords
    static std::vector<std::string> controlKeywords();
    static std::vector<std::string> demKeywords(bool erodible);

    static DemControls fromDicts(const Dictionary& controlDict, const Dictionary& demDict,
                                 const Material& material);

    double endTime = 3.0;
    double sampleDuration = 0.5;
    double frameRate = 1800.0;
    double writeInterval = 0.05;
    double restartInterval = 0.5;
    std::uint64_t randomSeed = 12345;

    double timeStep = 0.0;
    long stepsPerFrame = 0;
    std::string timeStepCriterion;   //!< the sentence reported in the logs
    double neighbourSkin = 0.0;
    //- "auto": LAMMPS's processor grid; "slabs": `processors * 1 1` (the grains fill the lower
    //  part of the box, so a cut in z leaves ranks idle)
    std::string decomposition = "auto";
    double fillFraction = 0.3;
    double settleTime = 0.15;
    double startVelocity = 1.0;
    long framesPerStatsSample = 1;
    SteadyStateCriteria steady;
};

} // namespace gf
