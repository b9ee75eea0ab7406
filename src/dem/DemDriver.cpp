/*---------------------------------------------------------------------------*\
Description
    The run of demChuteFoam shared by every substrate, and the table of
    substrates (DemDriver.hpp).
\*---------------------------------------------------------------------------*/
#include "dem/DemDriver.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/Format.hpp"
#include "caseTree/VtkWriter.hpp"
#include "dem/ChutePacking.hpp"
#include "dem/ChuteRun.hpp"
#include "dem/DemOutputs.hpp"
#include "dem/ErodibleRun.hpp"
#include "dem/LammpsSession.hpp"
#include "dem/RestartFiles.hpp"
#include "frames/FrameFile.hpp"

#include <cmath>

namespace gf
{

namespace
{

using Factory = std::unique_ptr<DemDriver> (*)(const CaseTree&, RunMessages);

template<class Substrate>
std::unique_ptr<DemDriver> make(const CaseTree& tree, RunMessages messages)
{
    return std::make_unique<Substrate>(tree, std::move(messages));
}

//- The substrates by name: a new one is a class derived from DemDriver and one line here
const std::vector<std::pair<std::string, Factory>>& table()
{
    static const std::vector<std::pair<std::string, Factory>> t{
        {"erodible", &make<ErodibleRun>},
        {"fixed", &make<ChuteRun>},
    };
    return t;
}

} // namespace


std::vector<std::string> DemDriver::substrates()
{
    std::vector<std::string> names;
    for (const auto& entry : table()) names.push_back(entry.first);
    return names;
}


std::unique_ptr<DemDriver> DemDriver::New(const CaseTree& tree, RunMessages messages)
{
    const Dictionary chuteDict = tree.readDict("constant/chuteProperties");
    std::string type = "fixed";
    if (chuteDict.isDict("substrate") && chuteDict.subDict("substrate").found("type"))
    {
        type = chuteDict.subDict("substrate").lookupChoice("type", substrates());
    }
    for (const auto& entry : table())
    {
        if (entry.first == type) return entry.second(tree, std::move(messages));
    }
    throw Error("no substrate '" + type + "'");   // lookupChoice has named the valid ones
}


DemDriver::DemDriver(CaseTree tree, RunMessages messages)
:
    tree_(std::move(tree)),
    msg_(std::move(messages)),
    root_(fs::absolute(tree_.root()))
{}


DemDriver::~DemDriver() = default;


fs::path DemDriver::restartDir() const
{
    return root_ / "dem" / "restart";
}


void DemDriver::prepare()
{
    Dictionary granular = tree_.readDict("constant/granularProperties");
    material_ = Material::fromDict(granular);
    Dictionary chuteDict = tree_.readDict("constant/chuteProperties");
    chuteDict.setD43(material_->psd.d43());
    readSubstrate(chuteDict);
    Dictionary control = tree_.readDict("system/controlDict");
    Dictionary dem = tree_.readDict("system/demDict");
    control.setD43(material_->psd.d43());
    dem.setD43(material_->psd.d43());
    controls_ = DemControls::fromDicts(control, dem, *material_);

    // an unknown keyword is an error (file, line, the nearest valid one), before any run
    granular.checkKeywords(Material::keywords());
    chuteDict.checkKeywords(chuteKeywords());
    control.checkKeywords(DemControls::controlKeywords());
    dem.checkKeywords(demKeywords());

    const DemControls& c = *controls_;
    framesPerVtk_ = c.writeInterval > 0 ? std::max(1L, std::lround(c.writeInterval/framePeriod()))
                                        : 0;
    schedule(dem);
    prepared_ = true;
}


void DemDriver::openSession(bool parallel, bool resumed, std::unique_ptr<LammpsSession>& session)
{
    logFile_ = resumed ? "dem/log.lammps.resumed" : "dem/log.lammps";
    session = std::make_unique<LammpsSession>(logFile_, parallel);
    lmp_ = session.get();
    rootRank_ = session->rank() == 0;
    if (!rootRank_)
    {
        if (msg_.setQuiet) msg_.setQuiet(true);
        msg_.progress = [](const std::string&, bool) {};
    }
    setup_ = true;
}


int DemDriver::execute(bool parallel)
{
    if (!prepared_)
    {
        prepare();
    }
    if (parallel && !LammpsSession::parallelBuild())
    {
        throw Error("-parallel needs a build with GF_WITH_MPI=ON");
    }
    // a fresh run moves the earlier outputs aside, removed when it has succeeded and put back
    // when it fails (declared before the session, so that LAMMPS is closed before that)
    DemOutputs outputs(root_, msg_.info);
    const auto resume = outputs.start(parallel);

    // LAMMPS paths are relative to the case folder, so that dem/in.lammps replays there
    fs::current_path(tree_.root());
    fs::create_directories(run_.dem());

    const ChutePacking packing = pack();
    input_.emplace(geometry(), *material_, *controls_, packing.baseTop);
    std::unique_ptr<LammpsSession> session;
    openSession(parallel, resume.has_value(), session);
    describe(packing);
    info(controls_->timeStepCriterion);
    info("LAMMPS " + std::string(parallel ? "on " + std::to_string(session->ranks()) + " ranks"
                                          : "serial") + ", log in " + logFile_);

    long startFrame = 0;
    if (resume)
    {
        startFrame = readState(resume->second);
        info("resuming from " + run_.display(resume->first) + " at t = "
             + formatNumber(startFrame*framePeriod(), 4) + " s after " + timeOrigin());
        loadRestart(resume->first.string());
    }
    else
    {
        startFresh(packing);
    }
    if (rootRank_)
    {
        fs::create_directories(framesDir());
        fs::create_directories(vtkDir());
        if (framesPerRestart_ > 0) fs::create_directories(restartDir());
    }
    const int status = flow(startFrame, resume.has_value());
    const int result = outputs.finish(status);
    lmp_ = nullptr;
    return result;
}


void DemDriver::runFrame()
{
    lmp_->command("run " + std::to_string(controls_->stepsPerFrame)
                  + (setup_ ? " pre yes" : " pre no") + " post no");
    setup_ = false;
}


void DemDriver::writeRestart(long frame)
{
    lmp_->command("write_restart dem/restart/writing.lammps");
    // Continue from the file just written, exactly as a rerun resumed from it does: the
    // next run's setup (needed after write_restart, which re-inits LAMMPS and remaps atoms)
    // recomputes forces from full-step velocities, and every init changes the walls'
    // damping (LammpsInput::wallCommands), so an uninterrupted run matches a resumed one
    // bit for bit only if it reloads too
    lmp_->command("clear");
    loadRestart("dem/restart/writing.lammps");
    setup_ = true;
    const std::string state = stateText(frame);
    if (rootRank_)
    {
        RestartFiles(restartDir()).commit(frame, state, framesPerRestart_);
    }
}


void DemDriver::writeRecordFrame(const Frame& frame) const
{
    if (rootRank_)
    {
        writeFrame(framesDir() / frameFileName(frame.index), frame);
    }
}


void DemDriver::writeVtk(const Frame& frame, long k)
{
    if (rootRank_)
    {
        writeFrameVtp(vtkDir(), frame, k, vtkFiles_);
    }
}


std::string DemDriver::stateHeader()
{
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
           "    object runState;\n}\n";
}


std::string DemDriver::vtkStateText() const
{
    std::string text = "vtkTimes (";
    for (const auto& v : vtkFiles_) text += ' ' + formatNumber(v.first, 17);
    text += " );\nvtkFiles (";
    for (const auto& v : vtkFiles_) text += " \"" + v.second + '"';
    return text + " );\n";
}


void DemDriver::readVtkState(const Dictionary& d)
{
    const auto times = d.lookupOrDefault<std::vector<double>>("vtkTimes", {});
    const auto files = d.lookupOrDefault<std::vector<std::string>>("vtkFiles", {});
    vtkFiles_.clear();
    for (std::size_t i = 0; i < std::min(times.size(), files.size()); ++i)
    {
        vtkFiles_.emplace_back(times[i], files[i]);
    }
}

} // namespace gf
