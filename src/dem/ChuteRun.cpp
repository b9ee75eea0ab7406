#include "dem/ChuteRun.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/Format.hpp"
#include "dem/ChutePacking.hpp"
#include "dem/LammpsSession.hpp"
#include "frames/FrameFile.hpp"
#include "granular/Material.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace gf
{

namespace
{

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

std::string fmt(double v, int precision = 4) { return formatNumber(v, precision); }

} // namespace


std::string ChuteRun::stateText(long frame)
{
    state_.frameCount = frame;
    const State& s = state_;
    std::ostringstream os;
    os << std::setprecision(17);
    os << stateHeader()
       << "frameCount " << s.frameCount << ";\nsampling " << (s.sampling ? "yes" : "no")
       << ";\nsampleStart " << s.sampleStart << ";\nintervals (";
    for (const auto& f : s.intervals)
    {
        os << ' ' << f.endTime << ' ' << f.meanVelocity << ' ' << f.velocityStd << ' '
           << f.flowHeight << ' ' << f.kineticEnergy;
    }
    os << " );\n" << vtkStateText();
    return os.str();
}


long ChuteRun::readState(const fs::path& path)
{
    const Dictionary d = Dictionary::read(path.string());
    State s;
    s.frameCount = d.lookup<long>("frameCount");
    s.sampling = d.lookup<bool>("sampling");
    s.sampleStart = d.lookup<long>("sampleStart");
    const auto v = d.lookupOrDefault<std::vector<double>>("intervals", {});
    for (std::size_t i = 0; i + 5 <= v.size(); i += 5)
    {
        s.intervals.push_back({v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4]});
    }
    readVtkState(d);
    state_ = s;
    return s.frameCount;
}


void ChuteRun::readSubstrate(Dictionary& chuteDict)
{
    chute_ = ChuteGeometry::fromDict(chuteDict, material().psd.d43(),
                                     material().psd.maxDiameter());
}


std::vector<std::string> ChuteRun::chuteKeywords() const
{
    return ChuteGeometry::keywords();
}


std::vector<std::string> ChuteRun::demKeywords() const
{
    return DemControls::demKeywords(false);
}


void ChuteRun::schedule(const Dictionary& dem)
{
    const DemControls& c = controls();
    const long statsFrames = c.framesPerStatsSample;
    framesPerInterval_ = std::lround(c.steady.interval/framePeriod()/statsFrames)*statsFrames;
    if (std::abs(framesPerInterval_*framePeriod() - c.steady.interval) > 1e-6*c.steady.interval)
    {
        throw dem.subOrEmptyDict("steadyState").error("steadyState interval "
            + fmt(c.steady.interval) + " s is not a whole number of statistics samples ("
            + fmt(statsFrames*framePeriod()) + " s)", "interval");
    }
    if (c.restartInterval > 0)
    {
        const long n = std::max(1L, std::lround(c.restartInterval/c.steady.interval));
        framesPerRestart_ = n*framesPerInterval_;
    }
    framesToSample_ = std::max(1L, std::lround(c.sampleDuration*c.frameRate));
    framesToEnd_ = std::lround(c.endTime*c.frameRate);
}


ChutePacking ChuteRun::pack()
{
    ChutePacking packing = ChutePacking::generate(*chute_, material(), controls().fillFraction,
                                                  controls().randomSeed);
    baseTop_ = packing.baseTop;
    return packing;
}


void ChuteRun::describe(const ChutePacking& packing)
{
    const Material& material = this->material();
    const ChuteGeometry& chute = *chute_;
    const std::vector<double> flowD = packing.diameters(1), baseD = packing.diameters(2);
    const double sD43 = ParticleSizeDistribution::sampleD43(flowD);
    const double sD32 = ParticleSizeDistribution::sampleD32(flowD);
    info("chute: slope " + fmt(chute.slope*180/3.14159265358979323846) + " deg, "
         + fmt(chute.length/material.psd.d43()) + " x " + fmt(chute.width/material.psd.d43())
         + " d43 (length x width), " + chute.size + " size, "
         + std::to_string(packing.count(1)) + " flowing and " + std::to_string(packing.count(2))
         + " frozen base grains, baseTop " + fmt(packing.baseTop) + " m");
    info("flow grains sampled: d43 " + fmt(sD43*1e6) + " um, d32 " + fmt(sD32*1e6)
         + " um; histogram: d43 " + fmt(material.psd.d43()*1e6) + " um, d32 "
         + fmt(material.psd.d32()*1e6) + " um (" + fmt(100*(sD43/material.psd.d43() - 1), 2)
         + " %, " + fmt(100*(sD32/material.psd.d32() - 1), 2) + " %)");
    info("base grains sampled: d43 "
         + fmt(ParticleSizeDistribution::sampleD43(baseD)*1e6) + " um, d32 "
         + fmt(ParticleSizeDistribution::sampleD32(baseD)*1e6) + " um; histogram: d43 "
         + fmt(chute.basePsd.d43()*1e6) + " um, d32 " + fmt(chute.basePsd.d32()*1e6) + " um");
}


void ChuteRun::writeInput(long flowSteps, const std::string& note) const
{
    if (rootRank())
    {
        atomicWriteText(tree().dem() / "in.lammps", input().script("dem/initial.data", flowSteps,
                                                                   note));
    }
}


void ChuteRun::startFresh(const ChutePacking& packing)
{
    const DemControls& c = controls();
    if (rootRank())
    {
        atomicWriteText(tree().dem() / "initial.data", packing.lammpsData());
        atomicWriteText(tree().dem() / "chuteGeometry",
                        chute_->dictionaryText(packing.baseTop, material().psd.d43(),
                                               material().psd.d32(), material().density));
        writeInput(framesToEnd_*c.stepsPerFrame, "flow run: up to endTime; rewritten "
                   "with the length actually run when demChuteFoam ends");
    }
    lmp().commands(input().systemCommands("dem/initial.data"));
    lmp().commands(input().modelCommands());
    lmp().commands(input().settleCommands());
    info("settling for " + fmt(c.settleTime) + " s (" + std::to_string(input().settleSteps())
         + " steps)");
    lmp().command("run " + std::to_string(input().settleSteps()));
    lmp().commands(input().tiltCommands(true));
    lmp().commands(input().wallCommands());   // walls afresh for the flow (LammpsInput.hpp)
    lmp().command("reset_timestep 0");
}


// The flow from a restart file: read_restart restores the atoms and the contact history of
// the pairs and of the walls (per-atom restart data of fix NEIGH_HISTORY and of the two
// wall/gran fixes); pair granular must be redefined (this LAMMPS crashes otherwise), the
// fixes defined afresh (they are not in the file), gravity tilted
void ChuteRun::loadRestart(const std::string& file)
{
    lmp().commands(input().restartSystemCommands(file));
    lmp().commands(input().modelCommands());
    lmp().command(input().tiltCommands(false)[1]);
}


ChuteRun::Loop ChuteRun::startLoop(long k) const
{
    const DemControls& c = controls();
    Loop loop{SteadyStateDetector(c.steady), FlowStatistics(baseTop_, material().density),
              DatTable({{"time", "s"}, {"meanVelocity", "m/s"}, {"velocityStd", "m/s"},
                        {"flowHeight", "m"}, {"kineticEnergy", "J"}}),
              nullptr};
    loop.table.addComment("demChuteFoam: flowing grains, per " + fmt(c.steady.interval)
                          + " s interval ending at time (since the tilt)");
    for (const auto& f : state_.intervals)
    {
        loop.detector.add(f);
        loop.table.addRow({f.endTime, f.meanVelocity, f.velocityStd, f.flowHeight,
                           f.kineticEnergy});
    }
    loop.progress = std::make_unique<Progress>(
        state_.sampling ? "sampling" : "flow (until steady)",
        state_.sampling ? framesToSample_ : framesToEnd_, progressSink());
    loop.progress->resumedFrom(state_.sampling ? k - state_.sampleStart : k);
    return loop;
}


bool ChuteRun::output(long k, bool statsNow, bool vtkNow, const ParticleArrays& a, Loop& loop)
{
    const double t = k*framePeriod();
    if (statsNow)
    {
        loop.stats.addSample(a);
    }
    bool intervalDone = false;
    if (k % framesPerInterval_ == 0)
    {
        const FlowInterval f = loop.stats.finish(t);
        loop.detector.add(f);
        state_.intervals.push_back(f);
        loop.table.addRow({f.endTime, f.meanVelocity, f.velocityStd, f.flowHeight,
                           f.kineticEnergy});
        if (rootRank()) loop.table.write(statsDir() / "flowStats.dat");
        info(loop.detector.report());
        intervalDone = true;
    }
    const bool frameNow = state_.sampling;
    if (frameNow || vtkNow)
    {
        const Frame frame = frameFromParticles(a, static_cast<std::uint64_t>(k - state_.sampleStart),
                                               t, chute_->length, chute_->width);
        if (rootRank() && frameNow)
        {
            const auto fs0 = Clock::now();
            writeRecordFrame(frame);
            loop.frameSeconds += seconds(fs0, Clock::now());
            ++loop.framesWritten;
        }
        if (vtkNow)
        {
            writeVtk(frame, k);
        }
    }
    return intervalDone;
}


void ChuteRun::startSampling(long k, const ParticleArrays& a, Loop& loop)
{
    const DemControls& c = controls();
    const double t = k*framePeriod();
    state_.sampling = true;
    state_.sampleStart = k;
    info("steady at t = " + fmt(t) + " s after the tilt; recording "
         + fmt(c.sampleDuration) + " s of frames at " + fmt(c.frameRate) + " Hz");
    loop.progress->finish();
    loop.progress = std::make_unique<Progress>("sampling", framesToSample_, progressSink());
    // this frame is the first of the sample
    if (rootRank())
    {
        const auto fs0 = Clock::now();
        writeRecordFrame(frameFromParticles(a, 0, t, chute_->length, chute_->width));
        loop.frameSeconds += seconds(fs0, Clock::now());
        ++loop.framesWritten;
    }
    loop.progress->advance();
}


int ChuteRun::flow(long startFrame, bool resumed)
{
    const DemControls& c = controls();
    Loop loop = startLoop(startFrame);
    const auto runStart = Clock::now();
    long k = startFrame;
    int status = notSteady;
    while (true)
    {
        runFrame();
        ++k;
        loop.progress->advance();
        const bool statsNow = k % c.framesPerStatsSample == 0;
        const bool vtkNow = framesPerVtk_ > 0 && k % framesPerVtk_ == 0;
        if (!(statsNow || vtkNow || state_.sampling))
        {
            continue;
        }
        const auto outStart = Clock::now();
        const ParticleArrays a = lmp().gather();
        const bool intervalDone = output(k, statsNow, vtkNow, a, loop);
        loop.outputSeconds += seconds(outStart, Clock::now());

        if (state_.sampling && k - state_.sampleStart + 1 >= framesToSample_)
        {
            status = sampled;
            break;
        }
        if (intervalDone && !state_.sampling)
        {
            if (loop.detector.stopped())
            {
                status = stopped;
                break;
            }
            if (loop.detector.steady())
            {
                startSampling(k, a, loop);
            }
            else if (k >= framesToEnd_)
            {
                status = notSteady;
                break;
            }
        }
        if (framesPerRestart_ > 0 && k % framesPerRestart_ == 0)
        {
            const auto rs0 = Clock::now();
            writeRestart(k);
            loop.outputSeconds += seconds(rs0, Clock::now());
        }
    }
    loop.progress->finish();
    report(status, k, startFrame, resumed, seconds(runStart, Clock::now()), loop);
    return status;
}


void ChuteRun::report(int status, long k, long firstK, bool resumed, double runSeconds,
                      const Loop& loop) const
{
    const DemControls& c = controls();
    const double framePeriod = this->framePeriod();
    writeInput(k*c.stepsPerFrame, "flow run: " + fmt(k*framePeriod) + " s as run by demChuteFoam"
               + std::string(resumed ? " (over a resumed run)" : ""));

    info("flow run: t = " + fmt(k*framePeriod) + " s after the tilt; "
         + fmt((k - firstK)*framePeriod) + " s simulated in this run in " + fmt(runSeconds)
         + " s wall; output (gather, statistics, frames, VTK, restarts) "
         + fmt(loop.outputSeconds) + " s = "
         + fmt(100*loop.outputSeconds/std::max(runSeconds, 1e-9), 3) + " %; frame files "
         + std::to_string(loop.framesWritten) + " in " + fmt(loop.frameSeconds) + " s = "
         + fmt(100*loop.frameSeconds/std::max(runSeconds, 1e-9), 3) + " %");
    if (status == sampled)
    {
        if (rootRank())
        {
            // a finished run starts afresh when run again
            fs::remove_all(restartDir());
        }
        info("wrote " + std::to_string(framesToSample_) + " frames to "
             + tree().display(framesDir()) + " (t = " + fmt(state_.sampleStart*framePeriod)
             + " to " + fmt(k*framePeriod) + " s)");
    }
    else if (status == stopped)
    {
        warn("the flow stopped (jammed) at t = " + fmt(k*framePeriod)
             + " s: mean velocity below " + fmt(c.steady.stoppedVelocity) + " m/s. "
             + loop.detector.report() + ". Lower the friction, rolling or wall friction, or "
             "steepen the slope.");
    }
    else
    {
        warn("the flow is not steady by endTime = " + fmt(c.endTime) + " s. Measured: "
             + loop.detector.report() + ". An accelerating flow needs more resistance "
             "(rollingFriction, wallFriction) or a gentler slope; otherwise raise endTime.");
    }
}

} // namespace gf
