/*---------------------------------------------------------------------------*\
Description
    Unit tests of gf::EarlierOutputs (src/caseTree/EarlierOutputs.hpp): earlier
    outputs set aside by rename, removed on success, put back on failure, and
    every state a kill can leave (held, .restoring, .moving, .discarding)
    recovered. Files under GF_TEST_TMP/caseTree/<test>.

Usage
    build/tests/test_caseTree_earlierOutputs
\*---------------------------------------------------------------------------*/
#include "caseTree/CaseTree.hpp"
#include "caseTree/EarlierOutputs.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace gf::test;

namespace
{

const std::vector<fs::path> outputs{"dem/frames", "dem/log.lammps", "dem/restart",
                                    "postProcessing/demChuteFoam/flowStats.dat"};

//- A case with the outputs of a finished run (and an input that no stage replaces)
fs::path finishedCase(const fs::path& dir)
{
    writeFile(dir / "dem/frames/frame_000000.gfr", "frame 0 of the earlier run");
    writeFile(dir / "dem/frames/frame_000001.gfr", "frame 1 of the earlier run");
    writeFile(dir / "dem/log.lammps", "earlier log");
    writeFile(dir / "postProcessing/demChuteFoam/flowStats.dat", "earlier stats");
    writeFile(dir / "system/controlDict", "endTime 1 [s];");
    return dir;
}

//- What a new run writes over it
void newRunWrites(const fs::path& dir)
{
    writeFile(dir / "dem/frames/frame_000000.gfr", "frame 0 of the new run");
    writeFile(dir / "dem/log.lammps", "new log");
    writeFile(dir / "dem/restart/state_90", "new restart");
}

} // namespace


TEST(EarlierOutputs, SetAsideThenRestoreGivesTheCaseBackAsItWas)
{
    const fs::path dir = finishedCase(testDir("caseTree"));
    const auto before = filesWithText(dir);
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    EXPECT_EQ(earlier.folderName(), ".demChuteFoam.previous");
    EXPECT_FALSE(earlier.held());
    EXPECT_EQ(earlier.setAside(), 3u);   // frames, log, stats (no restart folder)
    EXPECT_TRUE(earlier.held());
    EXPECT_EQ(earlier.heldCount(), 3u);
    EXPECT_FALSE(fs::exists(dir / "dem/frames"));
    EXPECT_TRUE(fs::exists(dir / "system/controlDict"));
    // not a temporary: no stage's start removes it
    EXPECT_TRUE(gf::CaseTree(dir).removeStaleTemporaries().empty());
    newRunWrites(dir);
    EXPECT_EQ(earlier.restore(), 3u);
    EXPECT_EQ(filesWithText(dir), before);   // the new restart folder is gone too
    EXPECT_FALSE(earlier.held());
}

TEST(EarlierOutputs, DiscardKeepsTheNewOutputs)
{
    const fs::path dir = finishedCase(testDir("caseTree"));
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    earlier.setAside();
    newRunWrites(dir);
    earlier.discard();
    EXPECT_FALSE(earlier.held());
    EXPECT_FALSE(fs::exists(dir / ".demChuteFoam.previous.discarding"));
    EXPECT_EQ(filesWithText(dir), (std::vector<std::string>{"dem/frames/frame_000000.gfr=frame 0 of the new run",
        "dem/log.lammps=new log", "dem/restart/state_90=new restart", "system/controlDict=endTime 1 [s];"}));
}

TEST(EarlierOutputs, NothingToKeepMakesNoFolder)
{
    const fs::path dir = testDir("caseTree");
    writeFile(dir / "system/controlDict", "x");
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    EXPECT_EQ(earlier.setAside(), 0u);
    EXPECT_FALSE(earlier.held());
    newRunWrites(dir);
    EXPECT_EQ(earlier.restore(), 0u);   // nothing held: the failed run's output stays
    EXPECT_EQ(gf::readTextFile(dir / "dem/log.lammps"), "new log");
}

TEST(EarlierOutputs, SetAsideRefusesWhenOutputsAreHeld)
{
    const fs::path dir = finishedCase(testDir("caseTree"));
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    earlier.setAside();
    newRunWrites(dir);
    expectErrorMatching([&] { earlier.setAside(); }, "already held");
}

TEST(EarlierOutputs, AKillWhileMovingAsideIsUndone)
{
    // killed after two of three outputs were moved: .moving holds them, their places are free
    const fs::path dir = finishedCase(testDir("caseTree"));
    const auto before = filesWithText(dir);
    const fs::path moving = dir / ".demChuteFoam.previous.moving";
    fs::create_directories(moving / "dem");
    fs::rename(dir / "dem/frames", moving / "dem/frames");
    fs::rename(dir / "dem/log.lammps", moving / "dem/log.lammps");
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    EXPECT_FALSE(earlier.held());
    EXPECT_EQ(earlier.finishInterrupted(), 2u);
    EXPECT_EQ(filesWithText(dir), before);
}

TEST(EarlierOutputs, AKillWhileRestoringIsFinished)
{
    const fs::path dir = finishedCase(testDir("caseTree"));
    const auto before = filesWithText(dir);
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    earlier.setAside();
    newRunWrites(dir);
    // killed in restore(), right after the folder was renamed: the new outputs still in place
    fs::rename(dir / ".demChuteFoam.previous", dir / ".demChuteFoam.previous.restoring");
    gf::EarlierOutputs next(dir, "demChuteFoam", outputs);
    EXPECT_FALSE(next.held());
    EXPECT_EQ(next.finishInterrupted(), 3u);
    EXPECT_EQ(filesWithText(dir), before);
}

TEST(EarlierOutputs, AKillWhileMovingBackIsFinished)
{
    const fs::path dir = finishedCase(testDir("caseTree"));
    const auto before = filesWithText(dir);
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    earlier.setAside();
    newRunWrites(dir);
    // killed in restore() after the new outputs were removed and the log was moved back
    for (const fs::path& o : outputs) fs::remove_all(dir / o);
    const fs::path moving = dir / ".demChuteFoam.previous.moving";
    fs::rename(dir / ".demChuteFoam.previous", moving);
    fs::rename(moving / "dem/log.lammps", dir / "dem/log.lammps");
    gf::EarlierOutputs next(dir, "demChuteFoam", outputs);
    EXPECT_EQ(next.finishInterrupted(), 2u);
    EXPECT_EQ(filesWithText(dir), before);
}

TEST(EarlierOutputs, AKillWhileDiscardingIsFinished)
{
    const fs::path dir = finishedCase(testDir("caseTree"));
    gf::EarlierOutputs earlier(dir, "demChuteFoam", outputs);
    earlier.setAside();
    newRunWrites(dir);
    const auto after = filesWithText(dir / "dem");
    fs::rename(dir / ".demChuteFoam.previous", dir / ".demChuteFoam.previous.discarding");
    gf::EarlierOutputs next(dir, "demChuteFoam", outputs);
    EXPECT_EQ(next.finishInterrupted(), 0u);
    EXPECT_FALSE(fs::exists(dir / ".demChuteFoam.previous.discarding"));
    EXPECT_EQ(filesWithText(dir / "dem"), after);
}

TEST(EarlierOutputs, RestoreArmedPutsBackWhatThisProcessSetAsideOrClaimed)
{
    // a: set aside by this process; b: set aside and discarded (a success); c: held by a
    // killed run, claimed by a resumed one (the exit handler's cases)
    const fs::path a = finishedCase(testDir("caseTree") / "a");
    const fs::path b = finishedCase(a.parent_path() / "b");
    const fs::path c = finishedCase(a.parent_path() / "c");
    const auto beforeA = filesWithText(a), beforeC = filesWithText(c);
    gf::EarlierOutputs::restoreArmed();   // what the tests before this one left armed
    gf::EarlierOutputs(a, "demChuteFoam", outputs).setAside();
    newRunWrites(a);
    gf::EarlierOutputs successful(b, "demChuteFoam", outputs);
    successful.setAside();
    newRunWrites(b);
    successful.discard();
    const auto afterB = filesWithText(b);
    // c's held state from another process that dies without its exit handlers (as a kill),
    // so that only claim() can arm c here
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
        gf::EarlierOutputs killed(c, "demChuteFoam", outputs);
        killed.setAside();
        newRunWrites(c);
        ::_exit(0);
    }
    int status = 1;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    ASSERT_NE(filesWithText(c), beforeC);   // held: the new run's files in place
    gf::EarlierOutputs resumed(c, "demChuteFoam", outputs);
    resumed.claim();

    EXPECT_EQ(gf::EarlierOutputs::restoreArmed(), 6u);
    EXPECT_EQ(filesWithText(a), beforeA);
    EXPECT_EQ(filesWithText(b), afterB);
    EXPECT_EQ(filesWithText(c), beforeC);
    EXPECT_EQ(gf::EarlierOutputs::restoreArmed(), 0u);   // once
}
