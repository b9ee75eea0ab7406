#include "dem/ChuteRun.hpp"

#include "caseTree/DatWriter.hpp"
#include "caseTree/VtkWriter.hpp"
#include "dem/ChutePacking.hpp"
#include "dem/DemControls.hpp"
#include "dem/DemOutputs.hpp"
#include "dem/FlowStatistics.hpp"
#include "frames/FrameFile.hpp"
#include "dem/LammpsInput.hpp"
#include "dem/LammpsSession.hpp"
#include "dem/RestartFiles.hpp"
#include "dem/SteadyStateDetector.hpp"
#include "granular/ChuteGeometry.hpp"
#include "granular/Material.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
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

std::string fmt(double v, int precision = 4)
{
    std::ostringstream os;
    os << std::setprecision(precision) << v;
    return os.str();
}

// The state beside a LAMMPS restart: what the driver needs to continue
struct RunState
{
    long frameCount = 0;          // frame periods since the tilt
    bool sampling = false;
    long sampleStart = 0;
    std::vector<FlowInterval> intervals;
    std::vector<std::pair<double, std::string>> vtkFiles;
};

std::string stateText(const RunState& s)
{
    std::ostringstream os;
    os << std::setprecision(17);
    os << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
       << "    object runState;\n}\n"
       << "frameCount " << s.frameCount << ";\nsampling " << (s.sampling ? "yes" : "no")
       << ";\nsampleStart " << s.sampleStart << ";\nintervals (";
    for (const auto& f : s.intervals)
    {
        os << ' ' << f.endTime << ' ' << f.meanVelocity << ' ' << f.velocityStd << ' '
           << f.flowHeight << ' ' << f.kineticEnergy;
    }
    os << " );\nvtkTimes (";
    for (const auto& v : s.vtkFiles) os << ' ' << v.first;
    os << " );\nvtkFiles (";
    for (const auto& v : s.vtkFiles) os << " \"" << v.second << '"';
    os << " );\n";
    return os.str();
}

RunState readState(const fs::path& path)
{
    const Dictionary d = Dictionary::read(path.string());
    RunState s;
    s.frameCount = d.lookup<long>("frameCount");
    s.sampling = d.lookup<bool>("sampling");
    s.sampleStart = d.lookup<long>("sampleStart");
    const auto v = d.lookupOrDefault<std::vector<double>>("intervals", {});
    for (std::size_t i = 0; i + 5 <= v.size(); i += 5)
    {
        s.intervals.push_back({v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4]});
    }
    const auto times = d.lookupOrDefault<std::vector<double>>("vtkTimes", {});
    const auto files = d.lookupOrDefault<std::vector<std::string>>("vtkFiles", {});
    for (std::size_t i = 0; i < std::min(times.size(), files.size()); ++i)
    {
        s.vtkFiles.emplace_back(times[i], files[i]);
    }
    return s;
}

} // namespace

struct ChuteRun::Impl
{
    Impl(CaseTree t, RunMessages m) : tree(std::move(t)), msg(std::move(m)), root(fs::absolute(tree.root())) {}

    CaseTree tree;
    RunMessages msg;
    //- The case folder, absolute: execute() changes into it, so a relative -case no
    //  longer names it from there (restarts were looked for in <case>/<case>/dem/restart)
    fs::path root;
    std::optional<Material> material;
    std::optional<ChuteGeometry> chute;
    std::optional<DemControls> controls;
    bool prepared = false;

    long framesPerInterval = 0, framesPerRestart = 0, framesPerVtk = 0, framesToSample = 0;
    long framesToEnd = 0;

    void info(const std::string& s) const { if (msg.info) msg.info(s); }
    void warn(const std::string& s) const { if (msg.warning) msg.warning(s); }

    fs::path restartDir() const { return root / "dem" / "restart"; }

    RestartFiles restarts() const { return RestartFiles(restartDir()); }
};

ChuteRun::ChuteRun(CaseTree tree, RunMessages messages)
:
    impl_(std::make_shared<Impl>(std::move(tree), std::move(messages)))
{}

void ChuteRun::prepare()
{
    Impl& m = *impl_;
    Dictionary granular = m.tree.readDict("constant/granularProperties");
    m.material = Material::fromDict(granular);
    Dictionary chuteDict = m.tree.readDict("constant/chuteProperties");
    m.chute = ChuteGeometry::fromDict(chuteDict, m.material->psd.d43(),
                                      m.material->psd.maxDiameter());
    Dictionary control = m.tree.readDict("system/controlDict");
    Dictionary dem = m.tree.readDict("system/demDict");
    control.setD43(m.material->psd.d43());
    dem.setD43(m.material->psd.d43());
    m.controls = DemControls::fromDicts(control, dem, *m.material);

    // an unknown keyword is an error (file, line, the nearest valid one), before any run
    granular.checkKeywords(Material::keywords());
    chuteDict.checkKeywords(ChuteGeometry::keywords());
    control.checkKeywords(DemControls::controlKeywords());
    dem.checkKeywords(DemControls::demKeywords(false));

    const DemControls& c = *m.controls;
    const double framePeriod = 1.0/c.frameRate;
    const long statsFrames = c.framesPerStatsSample;
    m.framesPerInterval = std::lround(c.steady.interval/framePeriod/statsFrames)*statsFrames;
    if (std::abs(m.framesPerInterval*framePeriod - c.steady.interval) > 1e-6*c.steady.interval)
    {
        throw dem.subOrEmptyDict("steadyState").error("steadyState interval "
            + fmt(c.steady.interval) + " s is not a whole number of statistics samples ("
            + fmt(statsFrames*framePeriod) + " s)", "interval");
    }
    if (c.restartInterval > 0)
    {
        const long n = std::max(1L, std::lround(c.restartInterval/c.steady.interval));
        m.framesPerRestart = n*m.framesPerInterval;
    }
    if (c.writeInterval > 0)
    {
        m.framesPerVtk = std::max(1L, std::lround(c.writeInterval/framePeriod));
    }
    m.framesToSample = std::max(1L, std::lround(c.sampleDuration*c.frameRate));
    m.framesToEnd = std::lround(c.endTime*c.frameRate);
    m.prepared = true;
}

int ChuteRun::execute(bool parallel)
{
    Impl& m = *impl_;
    if (!m.prepared)
    {
        prepare();
    }
    const Material& material = *m.material;
    const ChuteGeometry& chute = *m.chute;
    const DemControls& c = *m.controls;
    const double framePeriod = 1.0/c.frameRate;
    if (parallel && !LammpsSession::parallelBuild())
    {
        throw Error("-parallel needs a build with GF_WITH_MPI=ON");
    }
    // a fresh run moves the earlier outputs aside, removed when it has succeeded and put back
    // when it fails (declared before the session, so that LAMMPS is closed before that)
    DemOutputs outputs(m.root, m.msg.info);
    const auto resume = outputs.start(parallel);

    // LAMMPS paths are relative to the case folder, so that dem/in.lammps replays there
    fs::current_path(m.tree.root());
    CaseTree tree(".");
    fs::create_directories(tree.dem());

    // The packing is regenerated from the seed on resume too: it gives baseTop and the PSDs
    const ChutePacking packing = ChutePacking::generate(chute, material, c.fillFraction,
                                                        c.randomSeed);
    const LammpsInput input(chute, material, c, packing.baseTop);
    const std::vector<double> flowD = packing.diameters(1), baseD = packing.diameters(2);
    const double sD43 = ParticleSizeDistribution::sampleD43(flowD);
    const double sD32 = ParticleSizeDistribution::sampleD32(flowD);

    std::unique_ptr<LammpsSession> lmp;
    const bool appendLog = resume.has_value();
    const std::string logFile = appendLog ? "dem/log.lammps.resumed" : "dem/log.lammps";
    lmp = std::make_unique<LammpsSession>(logFile, parallel);
    const bool root = lmp->rank() == 0;
    if (!root)
    {
        if (m.msg.setQuiet) m.msg.setQuiet(true);
        m.msg.progress = [](const std::string&, bool) {};
    }

    m.info("chute: slope " + fmt(chute.slope*180/3.14159265358979323846) + " deg, "
           + fmt(chute.length/material.psd.d43()) + " x " + fmt(chute.width/material.psd.d43())
           + " d43 (length x width), " + chute.size + " size, "
           + std::to_string(packing.count(1)) + " flowing and " + std::to_string(packing.count(2))
           + " frozen base grains, baseTop " + fmt(packing.baseTop) + " m");
    m.info("flow grains sampled: d43 " + fmt(sD43*1e6) + " um, d32 " + fmt(sD32*1e6)
           + " um; histogram: d43 " + fmt(material.psd.d43()*1e6) + " um, d32 "
           + fmt(material.psd.d32()*1e6) + " um (" + fmt(100*(sD43/material.psd.d43() - 1), 2)
           + " %, " + fmt(100*(sD32/material.psd.d32() - 1), 2) + " %)");
    m.info("base grains sampled: d43 "
           + fmt(ParticleSizeDistribution::sampleD43(baseD)*1e6) + " um, d32 "
           + fmt(ParticleSizeDistribution::sampleD32(baseD)*1e6) + " um; histogram: d43 "
           + fmt(chute.basePsd.d43()*1e6) + " um, d32 " + fmt(chute.basePsd.d32()*1e6) + " um");
    m.info(c.timeStepCriterion);
    m.info("LAMMPS " + std::string(parallel ? "on " + std::to_string(lmp->ranks()) + " ranks"
                                            : "serial") + ", log in " + logFile);

    const fs::path framesDir = tree.frames();
    const fs::path vtkDir = tree.dem() / "VTK";
    const fs::path statsDir = tree.postProcessing("demChuteFoam");
    RunState state;

    auto writeInput = [&](long flowSteps, const std::string& note)
    {
        if (root)
        {
            atomicWriteText(tree.dem() / "in.lammps", input.script("dem/initial.data", flowSteps,
                                                                   note));
        }
    };

    // The flow from a restart file, as a resumed run and (at every restart) the running one
    // do it: read_restart restores the atoms and the contact history of the pairs and of the
    // walls (per-atom restart data of fix NEIGH_HISTORY and of the two wall/gran fixes);
    // pair granular must be redefined (this LAMMPS crashes otherwise), the fixes defined
    // afresh (they are not in the file), gravity tilted
    auto loadRestart = [&](const std::string& file)
    {
        lmp->commands(input.restartSystemCommands(file));
        lmp->commands(input.modelCommands());
        lmp->command(input.tiltCommands(false)[1]);
    };
    if (resume)
    {
        state = readState(resume->second);
        m.info("resuming from " + tree.display(resume->first) + " at t = "
               + fmt(state.frameCount*framePeriod) + " s after the tilt");
        loadRestart(resume->first.string());
    }
    else
    {
        if (root)
        {
            atomicWriteText(tree.dem() / "initial.data", packing.lammpsData());
            atomicWriteText(tree.dem() / "chuteGeometry",
                            chute.dictionaryText(packing.baseTop, material.psd.d43(),
                                                 material.psd.d32(), material.density));
            writeInput(m.framesToEnd*c.stepsPerFrame, "flow run: up to endTime; rewritten "
                       "with the length actually run when demChuteFoam ends");
        }
        lmp->commands(input.systemCommands("dem/initial.data"));
        lmp->commands(input.modelCommands());
        lmp->commands(input.settleCommands());
        m.info("settling for " + fmt(c.settleTime) + " s (" + std::to_string(input.settleSteps())
               + " steps)");
        lmp->command("run " + std::to_string(input.settleSteps()));
        lmp->commands(input.tiltCommands(true));
        lmp->commands(input.wallCommands());   // walls afresh for the flow (LammpsInput.hpp)
        lmp->command("reset_timestep 0");
    }
    if (root)
    {
        fs::create_directories(framesDir);
        fs::create_directories(vtkDir);
        if (m.framesPerRestart > 0) fs::create_directories(m.restartDir());
    }

    SteadyStateDetector detector(c.steady);
    for (const auto& f : state.intervals) detector.add(f);
    FlowStatistics stats(packing.baseTop, material.density);

    DatTable table({{"time", "s"}, {"meanVelocity", "m/s"}, {"velocityStd", "m/s"},
                    {"flowHeight", "m"}, {"kineticEnergy", "J"}});
    table.addComment("demChuteFoam: flowing grains, per " + fmt(c.steady.interval)
                     + " s interval ending at time (since the tilt)");
    for (const auto& f : state.intervals)
    {
        table.addRow({f.endTime, f.meanVelocity, f.velocityStd, f.flowHeight, f.kineticEnergy});
    }

    auto makeFrame = [&](const ParticleArrays& a, std::uint64_t index, double t)
    {
        return frameFromParticles(a, index, t, chute.length, chute.width);
    };

    const auto runStart = Clock::now();
    double outputSeconds = 0, frameSeconds = 0;
    long framesWritten = 0;
    long k = state.frameCount;
    const long firstK = k;
    bool first = true;
    int status = notSteady;
    auto progress = std::make_unique<Progress>(
        state.sampling ? "sampling" : "flow (until steady)",
        state.sampling ? m.framesToSample : m.framesToEnd, m.msg.progress);
    progress->resumedFrom(state.sampling ? k - state.sampleStart : k);

    while (true)
    {
        lmp->command("run " + std::to_string(c.stepsPerFrame) + (first ? " pre yes" : " pre no")
                     + " post no");
        first = false;
        ++k;
        progress->advance();
        const double t = k*framePeriod;
        const bool statsNow = k % c.framesPerStatsSample == 0;
        const bool vtkNow = m.framesPerVtk > 0 && k % m.framesPerVtk == 0;
        const bool frameNow = state.sampling;
        if (!(statsNow || vtkNow || frameNow))
        {
            continue;
        }
        const auto outStart = Clock::now();
        const ParticleArrays a = lmp->gather();
        if (statsNow)
        {
            stats.addSample(a);
        }
        bool intervalDone = false;
        if (k % m.framesPerInterval == 0)
        {
            const FlowInterval f = stats.finish(t);
            detector.add(f);
            state.intervals.push_back(f);
            table.addRow({f.endTime, f.meanVelocity, f.velocityStd, f.flowHeight, f.kineticEnergy});
            if (root) table.write(statsDir / "flowStats.dat");
            m.info(detector.report());
            intervalDone = true;
        }
        if (frameNow || vtkNow)
        {
            const Frame frame = makeFrame(a, static_cast<std::uint64_t>(k - state.sampleStart), t);
            if (root && frameNow)
            {
                const auto fs0 = Clock::now();
                writeFrame(framesDir / frameFileName(frame.index), frame);
                frameSeconds += seconds(fs0, Clock::now());
                ++framesWritten;
            }
            if (root && vtkNow)
            {
                writeFrameVtp(vtkDir, frame, k, state.vtkFiles);
            }
        }
        outputSeconds += seconds(outStart, Clock::now());

        if (state.sampling && k - state.sampleStart + 1 >= m.framesToSample)
        {
            status = sampled;
            break;
        }
        if (intervalDone && !state.sampling)
        {
            if (detector.stopped())
            {
                status = stopped;
                break;
            }
            if (detector.steady())
            {
                state.sampling = true;
                state.sampleStart = k;
                m.info("steady at t = " + fmt(t) + " s after the tilt; recording "
                       + fmt(c.sampleDuration) + " s of frames at " + fmt(c.frameRate) + " Hz");
                progress->finish();
                progress = std::make_unique<Progress>("sampling", m.framesToSample,
                                                      m.msg.progress);
                // this frame is the first of the sample
                if (root)
                {
                    const auto fs0 = Clock::now();
                    writeFrame(framesDir / frameFileName(0), makeFrame(a, 0, t));
                    frameSeconds += seconds(fs0, Clock::now());
                    ++framesWritten;
                }
                progress->advance();
            }
            else if (k >= m.framesToEnd)
            {
                status = notSteady;
                break;
            }
        }
        if (m.framesPerRestart > 0 && k % m.framesPerRestart == 0)
        {
            const auto rs0 = Clock::now();
            lmp->command("write_restart dem/restart/writing.lammps");
            // Continue from the file just written, exactly as a rerun resumed from it does:
            // the next run's setup (needed after write_restart, which re-inits LAMMPS and
            // remaps atoms) recomputes forces from full-step velocities, and every init
            // changes the walls' damping (LammpsInput::wallCommands), so an uninterrupted run
            // matches a resumed one bit for bit only if it reloads too
            lmp->command("clear");
            loadRestart("dem/restart/writing.lammps");
            first = true;
            state.frameCount = k;
            if (root)
            {
                m.restarts().commit(k, stateText(state), m.framesPerRestart);
            }
            outputSeconds += seconds(rs0, Clock::now());
        }
    }
    progress->finish();
    const double runSeconds = seconds(runStart, Clock::now());
    writeInput(k*c.stepsPerFrame, "flow run: " + fmt(k*framePeriod) + " s as run by demChuteFoam"
               + std::string(resume ? " (over a resumed run)" : ""));

    m.info("flow run: t = " + fmt(k*framePeriod) + " s after the tilt; "
           + fmt((k - firstK)*framePeriod) + " s simulated in this run in " + fmt(runSeconds) + " s wall; "
           "output (gather, statistics, frames, VTK, restarts) " + fmt(outputSeconds) + " s = "
           + fmt(100*outputSeconds/std::max(runSeconds, 1e-9), 3) + " %; frame files "
           + std::to_string(framesWritten) + " in " + fmt(frameSeconds) + " s = "
           + fmt(100*frameSeconds/std::max(runSeconds, 1e-9), 3) + " %");
    if (status == sampled)
    {
        if (root)
        {
            // a finished run starts afresh when run again
            fs::remove_all(m.restartDir());
        }
        m.info("wrote " + std::to_string(m.framesToSample) + " frames to "
               + tree.display(framesDir) + " (t = " + fmt(state.sampleStart*framePeriod) + " to "
               + fmt(k*framePeriod) + " s)");
    }
    else if (status == stopped)
    {
        m.warn("the flow stopped (jammed) at t = " + fmt(k*framePeriod)
               + " s: mean velocity below " + fmt(c.steady.stoppedVelocity) + " m/s. "
               + detector.report() + ". Lower the friction, rolling or wall friction, or steepen "
               "the slope.");
    }
    else
    {
        m.warn("the flow is not steady by endTime = " + fmt(c.endTime) + " s. Measured: "
               + detector.report() + ". An accelerating flow needs more resistance "
               "(rollingFriction, wallFriction) or a gentler slope; otherwise raise endTime.");
    }
    return outputs.finish(status);
}

} // namespace gf
