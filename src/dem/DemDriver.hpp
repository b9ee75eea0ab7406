/*---------------------------------------------------------------------------*\
Description
    gf::DemDriver: the run of demChuteFoam, whatever lies under the flow. It
    holds what every chute model does alike:

        prepare()   read and check granularProperties, controlDict, demDict
                    and the substrate's chuteProperties; nothing is written
        execute()   earlier outputs aside (gf::DemOutputs) -> packing -> the
                    LAMMPS session (serial or -parallel) -> a fresh start or
                    a resume from the newest complete restart -> the
                    substrate's flow loop -> exit status

    and the pieces of a flow loop: one frame period of LAMMPS, a restart
    written and reloaded (so that an uninterrupted run matches a resumed one
    bit for bit), frame and VTK files, messages with progress.

    A substrate is a class derived from DemDriver that adds its phases
    (readSubstrate, schedule, pack, describe, startFresh, loadRestart, flow
    and the state kept beside a restart), registered by name in the table of
    DemDriver::New (DemDriver.cpp), which reads the name from
    constant/chuteProperties `substrate { type <name>; }`:

        fixed     gf::ChuteRun     periodic chute on a frozen rough base,
                                   sampled once the flow is steady
        erodible  gf::ErodibleRun  a release box onto an erodible bed held
                                   by a lip, recorded from the gate's opening

    docs/architecture.md says how to add one.

Usage
    std::unique_ptr<gf::DemDriver> run = gf::DemDriver::New(tree, messages);
    run->prepare();                          // validates, writes nothing
    int status = run->execute(parallel);     // a DemDriver::Status
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/Progress.hpp"
#include "dem/DemControls.hpp"
#include "dem/LammpsInput.hpp"
#include "granular/Material.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

class ChutePacking;
class Dictionary;
class LammpsSession;
class RestartFiles;
struct Frame;

struct RunMessages
{
    std::function<void(const std::string&)> info;
    std::function<void(const std::string&)> warning;
    Progress::Sink progress;
    std::function<void(bool)> setQuiet;   //!< silence the non-root ranks
};

class DemDriver
{
public:
    //- The exit status of execute(): 0 when the frames were recorded
    enum Status { sampled = 0, notSteady = 2, stopped = 3 };

    //- The driver of the case's substrate (chuteProperties substrate/type; `fixed` when the
    //  case has no substrate { } (its reader then names what is missing))
    static std::unique_ptr<DemDriver> New(const CaseTree& tree, RunMessages messages);
    //- The substrate names New() knows
    static std::vector<std::string> substrates();

    //- Of a substrate's class (DemDriver itself is abstract); New() picks the class
    DemDriver(CaseTree tree, RunMessages messages);
    virtual ~DemDriver();
    DemDriver(const DemDriver&) = delete;
    DemDriver& operator=(const DemDriver&) = delete;

    //- The substrate's name (its substrate/type)
    virtual std::string type() const = 0;
    //- Validate everything and print the plan; throws gf::Error, writes nothing
    void prepare();
    //- Run (prepare() first if not done); returns a Status
    int execute(bool parallel);

protected:
    // ---- the phases a substrate adds, in the order they run
    //- Its geometry from constant/chuteProperties (setD43 applied), keywords not checked
    virtual void readSubstrate(Dictionary& chuteDict) = 0;
    //- The keywords of constant/chuteProperties it takes
    virtual std::vector<std::string> chuteKeywords() const = 0;
    //- The keywords of system/demDict it takes
    virtual std::vector<std::string> demKeywords() const = 0;
    //- Its own run control and frame schedule, after the keywords are checked
    virtual void schedule(const Dictionary& demDict) = 0;
    //- The grains (regenerated from the seed on resume too: it gives baseTop and the PSDs)
    virtual ChutePacking pack() = 0;
    //- The geometry LAMMPS is given (after pack())
    virtual const ChuteGeometry& geometry() const = 0;
    //- The plan's lines about the chute and its grains
    virtual void describe(const ChutePacking& packing) = 0;
    //- "the tilt", "the gate opened": what t = 0 of the frames is
    virtual std::string timeOrigin() const = 0;
    //- A fresh run up to t = 0: data file, settling, tilt, ...
    virtual void startFresh(const ChutePacking& packing) = 0;
    //- The state beside a restart: read it back (returns its frame count) or write it
    virtual long readState(const fs::path& file) = 0;
    virtual std::string stateText(long frame) = 0;
    //- The flow as a restart file has it (a resumed run, and every restart of a running one)
    virtual void loadRestart(const std::string& file) = 0;
    //- The frames from t = 0 (resumed: from the restart's frame); returns a Status
    virtual int flow(long startFrame, bool resumed) = 0;

    // ---- what the phases use
    void info(const std::string& s) const { if (msg_.info) msg_.info(s); }
    void warn(const std::string& s) const { if (msg_.warning) msg_.warning(s); }
    const Material& material() const { return *material_; }
    const DemControls& controls() const { return *controls_; }
    double framePeriod() const { return 1.0/controls_->frameRate; }
    //- The case folder as LAMMPS sees it (execute() runs in it): paths relative to it
    const CaseTree& tree() const { return run_; }
    const LammpsInput& input() const { return *input_; }
    LammpsSession& lmp() const { return *lmp_; }
    bool rootRank() const { return rootRank_; }
    const Progress::Sink& progressSink() const { return msg_.progress; }
    fs::path framesDir() const { return run_.frames(); }
    fs::path vtkDir() const { return run_.dem() / "VTK"; }
    fs::path statsDir() const { return run_.postProcessing("demChuteFoam"); }
    fs::path restartDir() const;
    //- The log LAMMPS writes to (dem/log.lammps, or .resumed)
    const std::string& logFile() const { return logFile_; }

    //- One frame period of LAMMPS (its setup only in the first run after a (re)load)
    void runFrame();
    //- write_restart, then continue from the file just written, exactly as a rerun resumed
    //  from it does; rank 0 commits it with stateText(frame)
    void writeRestart(long frame);
    //- A frame file of the record (rank 0)
    void writeRecordFrame(const Frame& frame) const;
    //- A .vtp of the frame, listed in dem/VTK/particles.pvd (rank 0)
    void writeVtk(const Frame& frame, long k);

    //- A restart's state: the header of its file, and the .vtp files it lists at the end
    static std::string stateHeader();
    std::string vtkStateText() const;
    void readVtkState(const Dictionary& state);

    //- Frame periods between restarts (0: none), VTK files (0: none), frames to record
    long framesPerRestart_ = 0, framesPerVtk_ = 0, framesToSample_ = 0;

private:
    void openSession(bool parallel, bool resumed, std::unique_ptr<LammpsSession>& session);

    CaseTree tree_;
    RunMessages msg_;
    //- The case folder, absolute: execute() changes into it, so a relative -case no
    //  longer names it from there (restarts were looked for in <case>/<case>/dem/restart)
    fs::path root_;
    CaseTree run_{"."};
    std::optional<Material> material_;
    std::optional<DemControls> controls_;
    std::optional<LammpsInput> input_;
    std::vector<std::pair<double, std::string>> vtkFiles_;   //!< (time, file) of the .pvd
    LammpsSession* lmp_ = nullptr;        //!< execute()'s session, while it runs
    std::string logFile_;
    bool rootRank_ = true;
    bool setup_ = true;                   //!< the next run needs its setup (pre yes)
    bool prepared_ = false;
};

} // namespace gf
