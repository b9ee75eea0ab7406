/*---------------------------------------------------------------------------*\
Description
    Unit tests of gf::DemOutputs (src/dem/DemOutputs.hpp), the guard of the
    earlier outputs of a demChuteFoam case, without LAMMPS: a fresh start sets
    them aside, success removes them, a failing status or an exception puts
    them back; a start that finds them held (a killed run) resumes over them
    when a restart pair exists, else puts them back first.
    Files under GF_TEST_TMP/dem/<test>.
\*---------------------------------------------------------------------------*/
#include "caseTree/CaseTree.hpp"
#include "dem/DemOutputs.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace gf::test;

namespace
{

fs::path finishedCase()
{
    const fs::path dir = testDir("dem");
    writeFile(dir / "dem/frames/frame_000000.gfr", "earlier frame");
    writeFile(dir / "dem/chuteGeometry", "earlier geometry");
    writeFile(dir / "dem/log.lammps", "earlier log");
    writeFile(dir / "postProcessing/demChuteFoam/flowStats.dat", "earlier stats");
    writeFile(dir / "system/controlDict", "endTime 1 [s];");
    writeFile(gf::StageLock::file(gf::CaseTree(dir), "demChuteFoam"), "");   // the run that made them held it
    return dir;
}

void newRunWrites(const fs::path& dir, bool restart)
{
    writeFile(dir / "dem/frames/frame_000000.gfr", "new frame");
    writeFile(dir / "dem/log.lammps", "new log");
    if (restart)
    {
        writeFile(dir / "dem/restart/restart_90.lammps", "restart");
        writeFile(dir / "dem/restart/state_90", "state");
    }
}

//- The state a SIGKILL leaves in a fresh run over a finished case: the earlier outputs held in
//  .demChuteFoam.previous, the new run's in place (with a restart pair or not yet)
void killedOver(const fs::path& dir, bool restart)
{
    const fs::path held = dir / ".demChuteFoam.previous";
    for (const char* o : {"dem/frames", "dem/chuteGeometry", "dem/log.lammps",
                          "postProcessing/demChuteFoam/flowStats.dat"})
    {
        fs::create_directories((held / o).parent_path());
        fs::rename(dir / o, held / o);
    }
    newRunWrites(dir, restart);
}

struct Messages
{
    std::vector<std::string> lines;
    std::function<void(const std::string&)> sink()
    {
        return [this](const std::string& s) { lines.push_back(s); };
    }
    bool said(const std::string& part) const
    {
        return std::any_of(lines.begin(), lines.end(),
                           [&](const std::string& l) { return l.find(part) != std::string::npos; });
    }
};

} // namespace


TEST(DemOutputs, AFreshRunThatSucceedsRemovesTheEarlierOutputs)
{
    const fs::path dir = finishedCase();
    Messages m;
    {
        gf::DemOutputs outputs(dir, m.sink());
        EXPECT_FALSE(outputs.start(false));
        EXPECT_FALSE(fs::exists(dir / "dem/frames"));
        EXPECT_TRUE(fs::exists(dir / ".demChuteFoam.previous/dem/frames/frame_000000.gfr"));
        newRunWrites(dir, false);
        EXPECT_EQ(outputs.finish(0), 0);
    }
    EXPECT_FALSE(fs::exists(dir / ".demChuteFoam.previous"));
    EXPECT_EQ(gf::readTextFile(dir / "dem/log.lammps"), "new log");
    EXPECT_FALSE(fs::exists(dir / "dem/chuteGeometry"));   // the earlier run's, not rewritten here
    EXPECT_TRUE(m.said("4 earlier outputs of the case"));
}

TEST(DemOutputs, AFailingStatusOrAnExceptionPutsTheEarlierOutputsBack)
{
    const fs::path dir = finishedCase();
    const auto before = filesWithText(dir);
    Messages m;
    {
        gf::DemOutputs outputs(dir, m.sink());
        outputs.start(false);
        newRunWrites(dir, true);
        EXPECT_EQ(outputs.finish(2), 2);
    }
    EXPECT_EQ(filesWithText(dir), before);
    EXPECT_TRUE(m.said("exit status 2): its outputs are removed and the 4 earlier outputs"));

    Messages m2;
    try
    {
        gf::DemOutputs outputs(dir, m2.sink());
        outputs.start(false);
        newRunWrites(dir, true);
        throw std::runtime_error("a late error");
    }
    catch (const std::runtime_error&)
    {
    }
    EXPECT_EQ(filesWithText(dir), before);
    EXPECT_TRUE(m2.said("this run failed: its outputs are removed"));
}

TEST(DemOutputs, AKilledRunIsResumedOverHeldOutputsWhenItLeftARestart)
{
    const fs::path dir = finishedCase();
    killedOver(dir, true);
    Messages m;
    gf::DemOutputs outputs(dir, m.sink());
    const auto resume = outputs.start(false);
    ASSERT_TRUE(resume);
    EXPECT_EQ(resume->second.filename(), "state_90");
    EXPECT_TRUE(m.said("is resumed; the 4 earlier outputs stay in .demChuteFoam.previous"));
    EXPECT_EQ(gf::readTextFile(dir / "dem/log.lammps"), "new log");   // nothing moved
    outputs.finish(0);
    EXPECT_FALSE(fs::exists(dir / ".demChuteFoam.previous"));
}

TEST(DemOutputs, AResumedRunThatFailsPutsTheEarlierOutputsBack)
{
    const fs::path dir = finishedCase();
    const auto before = filesWithText(dir);
    killedOver(dir, true);
    {
        gf::DemOutputs outputs(dir, nullptr);
        ASSERT_TRUE(outputs.start(false));
        outputs.finish(1);
    }
    EXPECT_EQ(filesWithText(dir), before);
}

TEST(DemOutputs, AKilledRunWithoutARestartGivesTheEarlierOutputsBackThenStartsAfresh)
{
    const fs::path dir = finishedCase();
    const auto before = filesWithText(dir);
    killedOver(dir, false);
    Messages m;
    {
        gf::DemOutputs outputs(dir, m.sink());
        EXPECT_FALSE(outputs.start(false));
        EXPECT_TRUE(m.said("put back the 4 earlier outputs of the case from .demChuteFoam.previous"));
        // and set aside again for this run, which fails: the case is as before the killed run
        EXPECT_TRUE(fs::exists(dir / ".demChuteFoam.previous/dem/frames/frame_000000.gfr"));
        EXPECT_EQ(gf::readTextFile(dir / ".demChuteFoam.previous/dem/log.lammps"), "earlier log");
        newRunWrites(dir, false);
    }
    EXPECT_EQ(filesWithText(dir), before);
}

TEST(DemOutputs, ACaseWithoutEarlierOutputsKeepsWhatAFailedRunWrote)
{
    const fs::path dir = testDir("dem");
    writeFile(dir / "system/controlDict", "endTime 1 [s];");
    {
        gf::DemOutputs outputs(dir, nullptr);
        outputs.start(false);
        EXPECT_FALSE(fs::exists(dir / ".demChuteFoam.previous"));
        newRunWrites(dir, true);
        outputs.finish(2);
    }
    EXPECT_EQ(gf::readTextFile(dir / "dem/log.lammps"), "new log");   // why it failed
    // its restart is resumed by the next run, as before
    gf::DemOutputs next(dir, nullptr);
    EXPECT_TRUE(next.start(false));
}

TEST(DemOutputs, OneRunPerCaseASecondStopsBeforeTouchingTheFirstOnesOutputs)
{
    // issue 17, item 4: while a run holds the case, a second one stops at start() naming the
    // holder, and the first run's set-aside outputs stay where they are
    const fs::path dir = finishedCase();
    {
        Messages m;
        gf::DemOutputs first(dir, m.sink());
        EXPECT_FALSE(first.start(false));
        newRunWrites(dir, false);
        {
            gf::DemOutputs second(dir, nullptr);
            expectErrorMatching([&] { second.start(false); },
                                "another run holds this case \\(pid [0-9]+ on host");
        }
        EXPECT_TRUE(fs::exists(dir / ".demChuteFoam.previous/dem/frames/frame_000000.gfr"));
        EXPECT_EQ(gf::readTextFile(dir / "dem/log.lammps"), "new log");
        EXPECT_EQ(first.finish(0), 0);
    }
    EXPECT_FALSE(fs::exists(dir / ".demChuteFoam.previous"));

    // the lock of a killed run (its file still names it, no process holds it) is taken over
    writeFile(gf::StageLock::file(gf::CaseTree(dir), "demChuteFoam"), "pid 999999999\nhost " + gf::shortHostName() + "\n");
    Messages m2;
    gf::DemOutputs after(dir, m2.sink());
    after.start(false);
    EXPECT_TRUE(m2.said("took over ")); EXPECT_TRUE(m2.said("/.demChuteFoam.lock from pid 999999999 on host " + gf::shortHostName() + ", which no longer runs")) << (m2.lines.empty() ? "" : m2.lines[0]);
    EXPECT_EQ(after.finish(0), 0);
}
