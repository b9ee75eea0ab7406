/*---------------------------------------------------------------------------*\
Description
    The erodible-bed run of demChuteFoam (ErodibleRun.hpp).
\*---------------------------------------------------------------------------*/
#include "dem/ErodibleRun.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/Format.hpp"
#include "caseTree/VtkWriter.hpp"
#include "dem/DemControls.hpp"
#include "dem/DemOutputs.hpp"
#include "dem/ErodibleChute.hpp"
#include "frames/FrameFile.hpp"
#include "dem/LammpsInput.hpp"
#include "dem/LammpsSession.hpp"
#include "dem/RestartFiles.hpp"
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

// The driver state beside a LAMMPS restart
struct RunState
{
    long frameCount = 0;
    double bedTop = 0;
    std::vector<std::pair<double, std::string>> vtkFiles;
};

std::string stateText(const RunState& s)
{
    std::ostringstream os;
    os << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
       << "    object runState;\n}\n"
       << "frameCount " << s.frameCount << ";\nbedTop " << formatNumber(s.bedTop, 17)
       << ";\nvtkTimes (";
    for (const auto& v : s.vtkFiles) os << ' ' << formatNumber(v.first, 17);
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
    s.bedTop = d.lookup<double>("bedTop");
    const auto times = d.lookupOrDefault<std::vector<double>>("vtkTimes", {});
    const auto files = d.lookupOrDefault<std::vector<std::string>>("vtkFiles", {});
    for (std::size_t i = 0; i < std::min(times.size(), files.size()); ++i)
    {
        s.vtkFiles.emplace_back(times[i], files[i]);
    }
    return s;
}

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


struct ErodibleRun::Impl
{
    Impl(CaseTree t, RunMessages m) : tree(std::move(t)), msg(std::move(m)), root(fs::absolute(tree.root())) {}

    CaseTree tree;
    RunMessages msg;
    //- The case folder, absolute: execute() changes into it, so a relative -case no
    //  longer names it from there (restarts were looked for in <case>/<case>/dem/restart)
    fs::path root;
    std::optional<Material> material;
    std::optional<ErodibleChute> chute;
    std::optional<DemControls> controls;
    double relaxTime = defaultRelaxTime;
    bool prepared = false;
    long framesToSample = 0, framesPerRestart = 0, framesPerVtk = 0;

    void info(const std::string& s) const { if (msg.info) msg.info(s); }
    void warn(const std::string& s) const { if (msg.warning) msg.warning(s); }
    fs::path restartDir() const { return root / "dem" / "restart"; }

    RestartFiles restarts() const { return RestartFiles(restartDir()); }
};


ErodibleRun::ErodibleRun(CaseTree tree, RunMessages messages)
:
    impl_(std::make_shared<Impl>(std::move(tree), std::move(messages)))
{}


void ErodibleRun::prepare()
{
    Impl& m = *impl_;
    Dictionary granular = m.tree.readDict("constant/granularProperties");
    m.material = Material::fromDict(granular);
    Dictionary chuteDict = m.tree.readDict("constant/chuteProperties");
    m.chute = ErodibleChute::fromDict(chuteDict, *m.material);
    Dictionary control = m.tree.readDict("system/controlDict");
    Dictionary dem = m.tree.readDict("system/demDict");
    control.setD43(m.material->psd.d43());
    dem.setD43(m.material->psd.d43());
    m.controls = DemControls::fromDicts(control, dem, *m.material);
    m.relaxTime = dem.requireRange("relaxTime",
        dem.lookupOrDefault<double>("relaxTime", "s", defaultRelaxTime), 0, 1e4, true, "s");

    // an unknown keyword is an error (file, line, the nearest valid one), before any run
    granular.checkKeywords(Material::keywords());
    chuteDict.checkKeywords(ErodibleChute::keywords());
    control.checkKeywords(DemControls::controlKeywords());
    dem.checkKeywords(DemControls::demKeywords(true));

    const DemControls& c = *m.controls;
    const double framePeriod = 1.0/c.frameRate;
    m.framesToSample = std::max(2L, std::lround(c.sampleDuration*c.frameRate));
    m.framesPerRestart = c.restartInterval > 0
                       ? std::max(1L, std::lround(c.restartInterval/framePeriod)) : 0;
    m.framesPerVtk = c.writeInterval > 0 ? std::max(1L, std::lround(c.writeInterval/framePeriod)) : 0;
    const ErodibleChute& e = *m.chute;
    if (e.lipHeight < e.depth)
    {
        m.warn("lipHeight " + fmt(e.lipHeight) + " m is below the bed depth " + fmt(e.depth)
               + " m: the top of the bed is not held");
    }
    m.prepared = true;
}


int ErodibleRun::execute(bool parallel)
{
    Impl& m = *impl_;
    if (!m.prepared) prepare();
    const Material& material = *m.material;
    ErodibleChute& chute = *m.chute;
    const DemControls& c = *m.controls;
    const double framePeriod = 1.0/c.frameRate;
    if (parallel && !LammpsSession::parallelBuild())
    {
        throw Error("-parallel needs a build with GF_WITH_MPI=ON");
    }
    // the earlier outputs: moved aside by a fresh run until it has succeeded (as ChuteRun)
    DemOutputs outputs(m.root, m.msg.info);
    const auto resume = outputs.start(parallel);

    fs::current_path(m.tree.root());
    CaseTree tree(".");
    fs::create_directories(tree.dem());

    std::size_t releaseGrains = 0;
    const ChutePacking packing = chute.pack(material, c.fillFraction, c.randomSeed, &releaseGrains);
    chute.baseTop = packing.baseTop;
    const LammpsInput input(chute.chute, material, c, packing.baseTop);
    const std::vector<double> flowD = packing.diameters(1);
    const double sD43 = ParticleSizeDistribution::sampleD43(flowD);
    const double sD32 = ParticleSizeDistribution::sampleD32(flowD);
    const double d43 = material.psd.d43();

    const std::string logFile = resume ? "dem/log.lammps.resumed" : "dem/log.lammps";
    auto lmp = std::make_unique<LammpsSession>(logFile, parallel);
    const bool root = lmp->rank() == 0;
    if (!root)
    {
        if (m.msg.setQuiet) m.msg.setQuiet(true);
        m.msg.progress = [](const std::string&, bool) {};
    }

    m.info("erodible chute: slope " + fmt(chute.chute.slope*180/3.14159265358979323846)
           + " deg, " + fmt(chute.chuteLength/d43) + " x " + fmt(chute.chute.width/d43)
           + " d43 (upstream wall to lip x width), bed " + fmt(chute.depth/d43)
           + " d43 deep, release box " + fmt(chute.releaseLength/d43) + " x "
           + fmt(chute.releaseHeight/d43) + " d43, gate opening " + fmt(chute.gateOpening/d43)
           + " d43, lip " + fmt(chute.lipHeight/d43) + " d43; "
           + std::to_string(packing.count(1) - releaseGrains) + " bed grains, "
           + std::to_string(releaseGrains) + " in the release box, " + std::to_string(packing.count(2))
           + " frozen base grains, baseTop " + fmt(packing.baseTop) + " m");
    m.info("flow grains sampled: d43 " + fmt(sD43*1e6) + " um, d32 " + fmt(sD32*1e6)
           + " um; histogram: d43 " + fmt(d43*1e6) + " um, d32 " + fmt(material.psd.d32()*1e6)
           + " um");
    m.info(c.timeStepCriterion);
    m.info("LAMMPS " + std::string(parallel ? "on " + std::to_string(lmp->ranks()) + " ranks"
                                            : "serial") + ", log in " + logFile);

    const fs::path framesDir = tree.frames();
    const fs::path vtkDir = tree.dem() / "VTK";
    const fs::path statsDir = tree.postProcessing("demChuteFoam");
    RunState state;
    std::vector<std::string> preFlow;     // the commands up to the opening, for dem/in.lammps

    auto issue = [&](const std::vector<std::string>& lines)
    {
        lmp->commands(lines);
        preFlow.insert(preFlow.end(), lines.begin(), lines.end());
    };

    // the state of a restart file, as a rerun resumed from it has it; regions and fixes
    // are not in the restart, and pair granular must be redefined after read_restart in
    // this LAMMPS (the contact history is reassigned from the file)
    auto loadRestart = [&](const std::string& file)
    {
        lmp->commands(input.restartSystemCommands(file));
        lmp->commands(input.modelCommands());
        lmp->commands(chute.regionCommands(packing.baseTop));
        lmp->commands(chute.fixCommands(input, material, true, c.stepsPerFrame, c.randomSeed));
        lmp->command(input.tiltCommands(false)[1]);
    };
    if (resume)
    {
        state = readState(resume->second);
        chute.bedTop = state.bedTop;
        m.info("resuming from " + tree.display(resume->first) + " at t = "
               + fmt(state.frameCount*framePeriod) + " s after the gate opened");
        loadRestart(resume->first.string());
    }
    else
    {
        if (root)
        {
            atomicWriteText(tree.dem() / "initial.data", packing.lammpsData());
        }
        issue(input.systemCommands("dem/initial.data"));
        issue(input.modelCommands());
        issue(chute.regionCommands(packing.baseTop));
        issue(chute.clearGateCommands());
        issue(chute.fixCommands(input, material, false, c.stepsPerFrame, c.randomSeed));
        issue(input.settleCommands());
        m.info("settling for " + fmt(c.settleTime) + " s (" + std::to_string(input.settleSteps())
               + " steps), gate closed");
        issue({"run " + std::to_string(input.settleSteps())});
        const long relaxSteps = std::lround(m.relaxTime/c.timeStep);
        issue(input.tiltCommands(false));
        issue(chute.wallCommands(input, material, false));   // walls afresh (ErodibleChute.hpp)
        m.info("tilted to the slope; relaxing for " + fmt(m.relaxTime) + " s ("
               + std::to_string(relaxSteps) + " steps)");
        if (relaxSteps > 0) issue({"run " + std::to_string(relaxSteps)});
        chute.bedTop = chute.measureBedTop(lmp->gather());
        state.bedTop = chute.bedTop;
        m.info("bed top " + fmt(chute.bedTop) + " m (" + fmt((chute.bedTop - packing.baseTop)/d43)
               + " d43 above baseTop, " + fmt(chute.depth/d43) + " asked); opening the gate to "
               + fmt(chute.bedTop + chute.gateOpening) + " m: t = 0");
        issue(chute.openGateCommands(input, material));
        issue({"reset_timestep 0"});
        issue(chute.outletCommands(c.stepsPerFrame, c.randomSeed));
        issue(chute.wallCommands(input, material, true));    // walls afresh for the flow
        if (root)
        {
            atomicWriteText(tree.dem() / "chuteGeometry",
                            chute.dictionaryText(packing.baseTop, chute.bedTop, d43,
                                                 material.psd.d32(), material.density));
        }
    }
    auto writeInput = [&](long flowSteps, const std::string& note)
    {
        if (!root || preFlow.empty()) return;
        std::ostringstream os;
        os << "# LAMMPS input written by demChuteFoam (erodible bed); replay with: lmp -in "
              "dem/in.lammps\n# (from the case folder). The bed top measured after the relaxation"
              " (" << formatNumber(chute.bedTop) << " m) sets the open gate.\n# " << note
           << "\n# " << c.timeStepCriterion << "\n\n";
        for (const auto& l : preFlow) os << l << '\n';
        os << "run " << flowSteps << '\n';
        atomicWriteText(tree.dem() / "in.lammps", os.str());
    };
    writeInput(m.framesToSample*c.stepsPerFrame, "flow run: sampleDuration; rewritten with the "
               "length actually run when demChuteFoam ends");
    if (root)
    {
        fs::create_directories(framesDir);
        fs::create_directories(vtkDir);
        if (m.framesPerRestart > 0) fs::create_directories(m.restartDir());
    }

    DatTable table({{"time", "s"}, {"grains", ""}, {"removed", ""}, {"meanVx", "m/s"},
                    {"maxSpeed", "m/s"}});
    table.addComment("demChuteFoam (erodible bed): flow and bed grains in the chute, removed at"
                     " the outlet, their mean vx and largest speed; t = 0 when the gate opened");
    if (resume && fs::exists(statsDir / "flowStats.dat"))
    {
        const DatTable old = DatTable::read(statsDir / "flowStats.dat");
        for (std::size_t i = 0; i < old.rows(); ++i)
        {
            if (old.row(i)[0] <= state.frameCount*framePeriod + 0.5*framePeriod) table.addRow(old.row(i));
        }
    }

    const auto runStart = Clock::now();
    double outputSeconds = 0;
    long k = state.frameCount;
    const long firstK = k;
    bool stoppedEarly = false;
    Progress progress("flow (frames)", m.framesToSample, m.msg.progress);
    progress.resumedFrom(k);
    bool first = true, ran = false;
    while (true)
    {
        // a fresh run records frame 0 (t = 0, the gate just opened) before running
        if (!first || resume)
        {
            lmp->command("run " + std::to_string(c.stepsPerFrame) + (ran ? " pre no" : " pre yes")
                         + " post no");
            ran = true;
            ++k;
            progress.advance();
        }
        first = false;
        const double t = k*framePeriod;
        const auto outStart = Clock::now();
        const ParticleArrays a = lmp->gather();
        const FrameStats fsNow = statsOf(a);
        const double grainsAtStart = table.rows() ? table.row(0)[1] : fsNow.inChute;
        table.addRow({t, fsNow.inChute, grainsAtStart - fsNow.inChute, fsNow.meanVx, fsNow.maxSpeed});
        if (root)
        {
            const Frame frame = frameFromParticles(a, static_cast<std::uint64_t>(k), t,
                                                   chute.xLength(), chute.chute.width);
            writeFrame(framesDir / frameFileName(frame.index), frame);
            if (m.framesPerVtk > 0 && k % m.framesPerVtk == 0)
            {
                writeFrameVtp(vtkDir, frame, k, state.vtkFiles);
            }
            if (k % 18 == 0) table.write(statsDir / "flowStats.dat");
        }
        outputSeconds += seconds(outStart, Clock::now());
        if (k + 1 >= m.framesToSample)
        {
            break;
        }
        if (t >= minimumFlowTime && fsNow.maxSpeed < c.steady.stoppedVelocity)
        {
            stoppedEarly = true;
            break;
        }
        if (m.framesPerRestart > 0 && k > 0 && k % m.framesPerRestart == 0)
        {
            lmp->command("write_restart dem/restart/writing.lammps");
            // continue from the file just written, as a rerun resumed from it does: the
            // write re-inits LAMMPS (which changes the walls' damping) and the next run
            // needs its setup
            lmp->command("clear");
            loadRestart("dem/restart/writing.lammps");
            ran = false;
            state.frameCount = k;
            if (root)
            {
                table.write(statsDir / "flowStats.dat");
                m.restarts().commit(k, stateText(state), m.framesPerRestart);
            }
        }
    }
    progress.finish();
    const double runSeconds = seconds(runStart, Clock::now());
    if (root)
    {
        table.write(statsDir / "flowStats.dat");
        fs::remove_all(m.restartDir());
    }
    writeInput(k*c.stepsPerFrame, "flow run: " + fmt(k*framePeriod) + " s as run by demChuteFoam");
    m.info("flow run: " + fmt((k - firstK)*framePeriod) + " s simulated in this run in "
           + fmt(runSeconds) + " s wall; output " + fmt(100*outputSeconds/std::max(runSeconds, 1e-9))
           + " %; " + fmt(table.row(table.rows() - 1)[2]) + " grains removed at the outlet");
    if (stoppedEarly)
    {
        m.info("every grain slower than " + fmt(c.steady.stoppedVelocity) + " m/s at t = "
               + fmt(k*framePeriod) + " s: the chute is at rest or empty, record ended early");
    }
    m.info("wrote " + std::to_string(k + 1) + " frames to " + tree.display(framesDir) + " (t = 0 to "
           + fmt(k*framePeriod) + " s after the gate opened)");
    return outputs.finish(0);
}

} // namespace gf
