/*---------------------------------------------------------------------------*\
Description
    The erodible-bed run of demChuteFoam (ErodibleRun.hpp).
\*---------------------------------------------------------------------------*/
#include "dem/ErodibleRun.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/Format.hpp"
#include "dem/ChutePacking.hpp"
#include "dem/LammpsSession.hpp"
#include "frames/FrameFile.hpp"
#include "granular/Material.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

namespace gf
{

namespace
{

using Clock = std::chrono::steady_clock;

constexpr double defaultRelaxTime = 0.2;     // s of tilted settling before the gate opens (0.05 s
                                             // left the bed top creeping at 8 mm/s)
constexpr double minimumFlowTime = 0.05;     // s before "at rest" may end the record

double seconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

std::string fmt(double v) { return formatNumber(v, 4); }

struct FrameStats
{
    double inChute = 0, meanVx = 0, maxSpeed = 0;
};

FrameStats statsOf(const ParticleArrays& a)
{
    FrameStats s;
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        if (a.type[i] != 1) continue;
        s.inChute += 1;
        sum += a.v[3*i];
        const double v2 = a.v[3*i]*a.v[3*i] + a.v[3*i + 1]*a.v[3*i + 1]
                        + a.v[3*i + 2]*a.v[3*i + 2];
        s.maxSpeed = std::max(s.maxSpeed, std::sqrt(v2));
    }
    s.meanVx = s.inChute > 0 ? sum/s.inChute : 0.0;
    return s;
}

} // namespace


std::string ErodibleRun::stateText(long frame)
{
    state_.frameCount = frame;
    const State& s = state_;
    std::ostringstream os;
    os << stateHeader()
       << "frameCount " << s.frameCount << ";\nbedTop " << formatNumber(s.bedTop, 17)
       << ";\n" << vtkStateText();
    return os.str();
}


long ErodibleRun::readState(const fs::path& path)
{
    const Dictionary d = Dictionary::read(path.string());
    State s;
    s.frameCount = d.lookup<long>("frameCount");
    s.bedTop = d.lookup<double>("bedTop");
    readVtkState(d);
    state_ = s;
    chute_->bedTop = s.bedTop;
    return s.frameCount;
}


void ErodibleRun::readSubstrate(Dictionary& chuteDict)
{
    chute_ = ErodibleChute::fromDict(chuteDict, material());
}


std::vector<std::string> ErodibleRun::chuteKeywords() const
{
    return ErodibleChute::keywords();
}


std::vector<std::string> ErodibleRun::demKeywords() const
{
    return DemControls::demKeywords(true);
}


void ErodibleRun::schedule(const Dictionary& dem)
{
    relaxTime_ = dem.requireRange("relaxTime",
        dem.lookupOrDefault<double>("relaxTime", "s", defaultRelaxTime), 0, 1e4, true, "s");
    const DemControls& c = controls();
    framesToSample_ = std::max(2L, std::lround(c.sampleDuration*c.frameRate));
    framesPerRestart_ = c.restartInterval > 0
                      ? std::max(1L, std::lround(c.restartInterval/framePeriod())) : 0;
    const ErodibleChute& e = *chute_;
    if (e.lipHeight < e.depth)
    {
        warn("lipHeight " + fmt(e.lipHeight) + " m is below the bed depth " + fmt(e.depth)
             + " m: the top of the bed is not held");
    }
}


ChutePacking ErodibleRun::pack()
{
    ChutePacking packing = chute_->pack(material(), controls().fillFraction,
                                        controls().randomSeed, &releaseGrains_);
    chute_->baseTop = packing.baseTop;
    return packing;
}


void ErodibleRun::describe(const ChutePacking& packing)
{
    const ErodibleChute& chute = *chute_;
    const double d43 = material().psd.d43();
    const std::vector<double> flowD = packing.diameters(1);
    const double sD43 = ParticleSizeDistribution::sampleD43(flowD);
    const double sD32 = ParticleSizeDistribution::sampleD32(flowD);
    info("erodible chute: slope " + fmt(chute.chute.slope*180/3.14159265358979323846)
         + " deg, " + fmt(chute.chuteLength/d43) + " x " + fmt(chute.chute.width/d43)
         + " d43 (upstream wall to lip x width), bed " + fmt(chute.depth/d43)
         + " d43 deep, release box " + fmt(chute.releaseLength/d43) + " x "
         + fmt(chute.releaseHeight/d43) + " d43, gate opening " + fmt(chute.gateOpening/d43)
         + " d43, lip " + fmt(chute.lipHeight/d43) + " d43; "
         + std::to_string(packing.count(1) - releaseGrains_) + " bed grains, "
         + std::to_string(releaseGrains_) + " in the release box, "
         + std::to_string(packing.count(2)) + " frozen base grains, baseTop "
         + fmt(packing.baseTop) + " m");
    info("flow grains sampled: d43 " + fmt(sD43*1e6) + " um, d32 " + fmt(sD32*1e6)
         + " um; histogram: d43 " + fmt(d43*1e6) + " um, d32 " + fmt(material().psd.d32()*1e6)
         + " um");
}


void ErodibleRun::issue(const std::vector<std::string>& lines)
{
    lmp().commands(lines);
    preFlow_.insert(preFlow_.end(), lines.begin(), lines.end());
}


void ErodibleRun::startFresh(const ChutePacking& packing)
{
    ErodibleChute& chute = *chute_;
    const DemControls& c = controls();
    const Material& material = this->material();
    const double d43 = material.psd.d43();
    if (rootRank())
    {
        atomicWriteText(tree().dem() / "initial.data", packing.lammpsData());
    }
    issue(input().systemCommands("dem/initial.data"));
    issue(input().modelCommands());
    issue(chute.regionCommands(packing.baseTop));
    issue(chute.clearGateCommands());
    issue(chute.fixCommands(input(), material, false, c.stepsPerFrame, c.randomSeed));
    issue(input().settleCommands());
    info("settling for " + fmt(c.settleTime) + " s (" + std::to_string(input().settleSteps())
         + " steps), gate closed");
    issue({"run " + std::to_string(input().settleSteps())});
    const long relaxSteps = std::lround(relaxTime_/c.timeStep);
    issue(input().tiltCommands(false));
    issue(chute.wallCommands(input(), material, false));   // walls afresh (ErodibleChute.hpp)
    info("tilted to the slope; relaxing for " + fmt(relaxTime_) + " s ("
         + std::to_string(relaxSteps) + " steps)");
    if (relaxSteps > 0) issue({"run " + std::to_string(relaxSteps)});
    chute.bedTop = chute.measureBedTop(lmp().gather());
    state_.bedTop = chute.bedTop;
    info("bed top " + fmt(chute.bedTop) + " m (" + fmt((chute.bedTop - packing.baseTop)/d43)
         + " d43 above baseTop, " + fmt(chute.depth/d43) + " asked); opening the gate to "
         + fmt(chute.bedTop + chute.gateOpening) + " m: t = 0");
    issue(chute.openGateCommands(input(), material));
    issue({"reset_timestep 0"});
    issue(chute.outletCommands(c.stepsPerFrame, c.randomSeed));
    issue(chute.wallCommands(input(), material, true));    // walls afresh for the flow
    if (rootRank())
    {
        atomicWriteText(tree().dem() / "chuteGeometry",
                        chute.dictionaryText(packing.baseTop, chute.bedTop, d43,
                                             material.psd.d32(), material.density));
    }
}


// the state of a restart file, as a rerun resumed from it has it; regions and fixes are not
// in the restart, and pair granular must be redefined after read_restart in this LAMMPS (the
// contact history is reassigned from the file)
void ErodibleRun::loadRestart(const std::string& file)
{
    const DemControls& c = controls();
    lmp().commands(input().restartSystemCommands(file));
    lmp().commands(input().modelCommands());
    lmp().commands(chute_->regionCommands(chute_->baseTop));
    lmp().commands(chute_->fixCommands(input(), material(), true, c.stepsPerFrame, c.randomSeed));
    lmp().command(input().tiltCommands(false)[1]);
}


void ErodibleRun::writeInput(long flowSteps, const std::string& note) const
{
    if (!rootRank() || preFlow_.empty()) return;
    std::ostringstream os;
    os << "# LAMMPS input written by demChuteFoam (erodible bed); replay with: lmp -in "
          "dem/in.lammps\n# (from the case folder). The bed top measured after the relaxation"
          " (" << formatNumber(chute_->bedTop) << " m) sets the open gate.\n# " << note
       << "\n# " << controls().timeStepCriterion << "\n\n";
    for (const auto& l : preFlow_) os << l << '\n';
    os << "run " << flowSteps << '\n';
    atomicWriteText(tree().dem() / "in.lammps", os.str());
}


DatTable ErodibleRun::startTable(bool resumed) const
{
    DatTable table({{"time", "s"}, {"grains", ""}, {"removed", ""}, {"meanVx", "m/s"},
                    {"maxSpeed", "m/s"}});
    table.addComment("demChuteFoam (erodible bed): flow and bed grains in the chute, removed at"
                     " the outlet, their mean vx and largest speed; t = 0 when the gate opened");
    const fs::path file = statsDir() / "flowStats.dat";
    if (resumed && fs::exists(file))
    {
        const DatTable old = DatTable::read(file);
        const double last = state_.frameCount*framePeriod() + 0.5*framePeriod();
        for (std::size_t i = 0; i < old.rows(); ++i)
        {
            if (old.row(i)[0] <= last) table.addRow(old.row(i));
        }
    }
    return table;
}


bool ErodibleRun::output(long k, DatTable& table)
{
    const double t = k*framePeriod();
    const ParticleArrays a = lmp().gather();
    const FrameStats now = statsOf(a);
    const double grainsAtStart = table.rows() ? table.row(0)[1] : now.inChute;
    table.addRow({t, now.inChute, grainsAtStart - now.inChute, now.meanVx, now.maxSpeed});
    if (rootRank())
    {
        const Frame frame = frameFromParticles(a, static_cast<std::uint64_t>(k), t,
                                               chute_->xLength(), chute_->chute.width);
        writeRecordFrame(frame);
        if (framesPerVtk_ > 0 && k % framesPerVtk_ == 0)
        {
            writeVtk(frame, k);
        }
        if (k % 18 == 0) table.write(statsDir() / "flowStats.dat");
    }
    return t >= minimumFlowTime && now.maxSpeed < controls().steady.stoppedVelocity;
}


int ErodibleRun::flow(long startFrame, bool resumed)
{
    const DemControls& c = controls();
    writeInput(framesToSample_*c.stepsPerFrame, "flow run: sampleDuration; rewritten with the "
               "length actually run when demChuteFoam ends");
    DatTable table = startTable(resumed);
    const auto runStart = Clock::now();
    double outputSeconds = 0;
    long k = startFrame;
    bool stoppedEarly = false;
    Progress progress("flow (frames)", framesToSample_, progressSink());
    progress.resumedFrom(k);
    // a fresh run records frame 0 (t = 0, the gate just opened) before running
    for (bool first = true; ; first = false)
    {
        if (!first || resumed)
        {
            runFrame();
            ++k;
            progress.advance();
        }
        const auto outStart = Clock::now();
        const bool atRest = output(k, table);
        outputSeconds += seconds(outStart, Clock::now());
        if (k + 1 >= framesToSample_)
        {
            break;
        }
        if (atRest)
        {
            stoppedEarly = true;
            break;
        }
        if (framesPerRestart_ > 0 && k > 0 && k % framesPerRestart_ == 0)
        {
            if (rootRank()) table.write(statsDir() / "flowStats.dat");
            writeRestart(k);
        }
    }
    progress.finish();
    const double runSeconds = seconds(runStart, Clock::now());
    if (rootRank())
    {
        table.write(statsDir() / "flowStats.dat");
        fs::remove_all(restartDir());
    }
    writeInput(k*c.stepsPerFrame, "flow run: " + fmt(k*framePeriod()) + " s as run by demChuteFoam");
    info("flow run: " + fmt((k - startFrame)*framePeriod()) + " s simulated in this run in "
         + fmt(runSeconds) + " s wall; output " + fmt(100*outputSeconds/std::max(runSeconds, 1e-9))
         + " %; " + fmt(table.row(table.rows() - 1)[2]) + " grains removed at the outlet");
    if (stoppedEarly)
    {
        info("every grain slower than " + fmt(c.steady.stoppedVelocity) + " m/s at t = "
             + fmt(k*framePeriod()) + " s: the chute is at rest or empty, record ended early");
    }
    info("wrote " + std::to_string(k + 1) + " frames to " + tree().display(framesDir())
         + " (t = 0 to " + fmt(k*framePeriod()) + " s after the gate opened)");
    return sampled;
}

} // namespace gf
