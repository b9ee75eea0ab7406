/*---------------------------------------------------------------------------*\
Description
    Unit tests of src/caseTree: case paths, atomic writes (no temporary file is
    left behind, the target is complete or untouched), .dat tables, VTK output
    read back through VTK, progress lines, the command line (ArgList) and the
    executable front end (runApplication).

    Files are written under GF_TEST_TMP/caseTree/<test>.

Usage
    build-tests/tests/test_caseTree [--gtest_filter=Vtk*]
\*---------------------------------------------------------------------------*/
#include "caseTree/Application.hpp"
#include "caseTree/ArgList.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/Progress.hpp"
#include "caseTree/VtkWriter.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace gf::test;

namespace
{

fs::path testDir()
{
    return gf::test::testDir("caseTree");
}

std::vector<std::string> filesIn(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
    {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

//- argv from strings, for ArgList and runApplication
class Argv
{
public:
    Argv(std::initializer_list<std::string> args)
    :
        strings_(args)
    {
        for (std::string& s : strings_) pointers_.push_back(s.data());
        pointers_.push_back(nullptr);
    }
    int argc() const { return static_cast<int>(strings_.size()); }
    char** argv() { return pointers_.data(); }

private:
    std::vector<std::string> strings_;
    std::vector<char*> pointers_;
};

} // namespace


// * * * * * * * * * * * * * * * * Case tree * * * * * * * * * * * * * * * * //

TEST(CaseTree, PathsAndDictionaries)
{
    const fs::path dir = testDir();
    writeFile(dir / "system" / "pivDict", "FoamFile { object pivDict; }\noverlap 0.5;\n");
    const gf::CaseTree tree(dir);
    EXPECT_EQ(tree.root(), dir);
    EXPECT_EQ(tree.constant(), dir / "constant");
    EXPECT_EQ(tree.system(), dir / "system");
    EXPECT_EQ(tree.frames(), dir / "dem" / "frames");
    EXPECT_EQ(tree.images("SV1"), dir / "images" / "SV1");
    EXPECT_EQ(tree.piv("SV2"), dir / "piv" / "SV2");
    EXPECT_TRUE(tree.has("system/pivDict"));
    EXPECT_FALSE(tree.has("system/demDict"));

    const fs::path out = tree.postProcessing("granularProfiles", "dem");
    EXPECT_EQ(out, dir / "postProcessing" / "granularProfiles" / "dem");
    EXPECT_TRUE(fs::is_directory(out));
    EXPECT_TRUE(fs::is_directory(tree.postProcessing("trackBoundary")));

    const gf::Dictionary piv = tree.readDict("system/pivDict");
    EXPECT_DOUBLE_EQ(piv.lookup<double>("overlap"), 0.5);
    EXPECT_EQ(piv.name(), "pivDict");
    EXPECT_GF_ERROR(tree.readDict("system/demDict"),
                    Eq("file: " + (dir / "system" / "demDict").string() + ": dictionary file does not exist"));
    // errors of a dictionary read through the tree name its path in the case
    EXPECT_GF_ERROR(piv.lookup<int>("passes"),
                    Eq("file: " + (dir / "system" / "pivDict").string()
                       + " at line 1: keyword 'passes' is undefined in dictionary 'pivDict'"));
}

TEST(CaseTree, MissingCaseDirectory)
{
    const fs::path dir = testDir() / "absent";
    EXPECT_GF_ERROR(gf::CaseTree tree(dir), Eq("file: " + dir.string() + ": case directory does not exist"));
}


// * * * * * * * * * * * * * * * Atomic writes * * * * * * * * * * * * * * * //

TEST(AtomicWrite, TemporaryNameIsHiddenAndKeepsTheExtensionBesideTheTarget)
{
    const fs::path target = fs::path("a") / "piv" / "000001.vti";
    const fs::path temp = gf::temporaryPathFor(target);
    EXPECT_EQ(temp.parent_path(), target.parent_path());
    EXPECT_EQ(temp.extension(), ".vti");
    EXPECT_NE(temp, target);
    // hidden, so that listings of finished outputs by extension skip it
    EXPECT_TEXT(temp.filename().string(), MatchesRegex("\\.000001\\.tmp\\.[0-9]+@[A-Za-z0-9-]+\\.vti"));
    const auto writer = gf::temporaryWriter(temp);
    ASSERT_TRUE(writer.has_value());
    EXPECT_EQ(writer->pid, static_cast<long>(::getpid()));
    EXPECT_EQ(writer->host, gf::shortHostName());
}

TEST(AtomicWrite, TemporaryWriterOfNamesOldAndNew)
{
    const auto staging = gf::temporaryWriter(".SV1.tmp.4711@node-1");
    ASSERT_TRUE(staging.has_value());
    EXPECT_EQ(staging->pid, 4711);
    EXPECT_EQ(staging->host, "node-1");
    const auto old = gf::temporaryWriter("piv/SV1/.000037.tmp.815.vti");   // no host: before issue 17
    ASSERT_TRUE(old.has_value());
    EXPECT_EQ(old->pid, 815);
    EXPECT_EQ(old->host, "");
    for (const char* name : {"000037.vti", ".000037.vti", "000037.tmp.815.vti", ".a.tmp.x.vti", "piv.pvd"})
    {
        EXPECT_FALSE(gf::temporaryWriter(name).has_value()) << name;
    }
}

//- The pid of a process that has ended (a child that exited and was reaped)
static long deadPid()
{
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return static_cast<long>(child);
}

TEST(AtomicWrite, StaleTemporariesOfEndedProcessesAreRemoved)
{
    const fs::path dir = testDir();
    const long dead = deadPid();
    ASSERT_FALSE(gf::processAlive(dead));
    ASSERT_TRUE(gf::processAlive(::getpid()));
    const std::string host = gf::shortHostName();
    const std::string me = std::to_string(::getpid());
    const std::string gone = std::to_string(dead);
    const fs::path piv = dir / "piv" / "SV1";
    writeFile(piv / "000036.vti", "complete");
    writeFile(piv / (".000037.tmp." + gone + "@" + host + ".vti"), "half");   // killed writer
    writeFile(piv / (".000038.tmp." + gone + ".vti"), "half");                // killed, old name
    writeFile(piv / (".000039.tmp." + me + "@" + host + ".vti"), "being written");
    writeFile(piv / (".000040.tmp." + gone + "@otherHost.vti"), "another host's writer");
    writeFile(dir / "images" / (".SV2.tmp." + gone + "@" + host) / "img_000001.png", "staging");

    std::vector<std::string> removed;
    for (const fs::path& p : gf::removeStaleTemporaries(dir)) removed.push_back(p.filename().string());
    std::sort(removed.begin(), removed.end());
    EXPECT_EQ(removed, (std::vector<std::string>{
        ".000037.tmp." + gone + "@" + host + ".vti", ".000038.tmp." + gone + ".vti",
        ".SV2.tmp." + gone + "@" + host}));
    EXPECT_EQ(filesIn(piv), (std::vector<std::string>{
        ".000039.tmp." + me + "@" + host + ".vti", ".000040.tmp." + gone + "@otherHost.vti", "000036.vti"}));
    EXPECT_TRUE(filesIn(dir / "images").empty());
    EXPECT_TRUE(gf::removeStaleTemporaries(dir / "absent").empty());
}

TEST(RunLock, ASecondRunIsRefusedNamingTheHolderAndTheLockIsFreeAfterwards)
{
    const fs::path dir = testDir();
    const fs::path file = dir / ".pivFoam.lock";
    const std::string me = "pid " + std::to_string(::getpid()) + " on host " + gf::shortHostName();
    {
        const gf::RunLock first(file);
        EXPECT_EQ(first.takenOver(), "");
        EXPECT_EQ(gf::readTextFile(file), "pid " + std::to_string(::getpid()) + "\nhost " + gf::shortHostName() + "\n");
        EXPECT_GF_ERROR(gf::RunLock second(file),
                        Eq("file: " + file.string() + ": another run holds this case (" + me
                           + "): wait for it to end, or stop it; a rerun then resumes"));
    }
    // released and emptied: the next run takes it over from nobody
    EXPECT_EQ(gf::readTextFile(file), "");
    const gf::RunLock again(file);
    EXPECT_EQ(again.takenOver(), "");
}

TEST(RunLock, TheLockOfAKilledRunIsTakenOverNamingIt)
{
    const fs::path dir = testDir();
    const fs::path file = dir / ".pivFoam.lock";
    const long dead = deadPid();
    writeFile(file, "pid " + std::to_string(dead) + "\nhost " + gf::shortHostName() + "\n");   // no flock held
    const gf::RunLock lock(file);
    EXPECT_EQ(lock.takenOver(), "pid " + std::to_string(dead) + " on host " + gf::shortHostName());
    EXPECT_EQ(gf::readTextFile(file), "pid " + std::to_string(::getpid()) + "\nhost " + gf::shortHostName() + "\n");
}

TEST(RunLock, ReleaseAllEmptiesAndFreesTheLocksOfThisProcessForAnExitHandler)
{
    // what demChuteFoam's exit handler does when LAMMPS calls exit(1) past every destructor
    const fs::path dir = testDir();
    const fs::path file = dir / ".demChuteFoam.lock";
    gf::RunLock lock(file);
    EXPECT_NE(gf::readTextFile(file), "");
    gf::RunLock::releaseAll();
    EXPECT_EQ(gf::readTextFile(file), "");
    const gf::RunLock next(file);      // free again, and nothing to take over
    EXPECT_EQ(next.takenOver(), "");
}   // `lock` then only closes its file; `next` empties it

TEST(StageLock, OneRunPerStageAndPartWhileOtherPartsRunBesideIt)
{
    const fs::path dir = testDir();
    const gf::CaseTree tree(dir);
    const gf::Log log("granularProfiles");
    EXPECT_EQ(gf::StageLock::file(tree, "granularProfiles", "dem"), dir / ".granularProfiles.dem.lock");
    EXPECT_EQ(gf::StageLock::file(tree, "calibratePIV"), dir / ".calibratePIV.lock");
    {
        const gf::StageLock dem(tree, "granularProfiles", {"dem"}, log);
        EXPECT_NE(gf::readTextFile(dir / ".granularProfiles.dem.lock"), "");
        // another output of the same stage runs beside it; the same one is refused
        const gf::StageLock sv1(tree, "granularProfiles", {"pivSV1"}, log);
        EXPECT_GF_ERROR(gf::StageLock again(tree, "granularProfiles", {"pivSV2", "dem"}, log),
                        HasSubstr((dir / ".granularProfiles.dem.lock").string() + ": another run holds this case"));
        // the refused run took none of its parts with it: pivSV2 is free
        const gf::StageLock sv2(tree, "granularProfiles", {"pivSV2"}, log);
    }
    EXPECT_EQ(gf::readTextFile(dir / ".granularProfiles.dem.lock"), "");

    // a lock a killed run left: taken over with a warning naming the holder
    const long dead = deadPid();
    writeFile(dir / ".calibratePIV.lock", "pid " + std::to_string(dead) + "\nhost " + gf::shortHostName() + "\n");
    testing::internal::CaptureStderr();
    {
        const gf::StageLock lock(tree, "calibratePIV", gf::Log("calibratePIV"));
    }
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("calibratePIV: warning: took over " + (dir / ".calibratePIV.lock").string() + " from pid "
                       + std::to_string(dead) + " on host " + gf::shortHostName() + ", which no longer runs"),
              std::string::npos) << err;
}

TEST(AtomicWrite, RunApplicationRemovesTheStaleTemporariesOfTheCase)
{
    const fs::path dir = testDir();
    const std::string stale = ".000037.tmp." + std::to_string(deadPid()) + "@" + gf::shortHostName() + ".vti";
    writeFile(dir / "piv" / "SV1" / stale, "half");
    writeFile(dir / "piv" / "SV1" / "000036.vti", "complete");
    gf::ArgSpec spec("pivFoam", "PIV");
    Argv a{"pivFoam", "-case", dir.string()};
    testing::internal::CaptureStdout();
    const int status = gf::runApplication(spec, a.argc(), a.argv(), [](const gf::ArgList&, gf::Log&) { return 0; });
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_EQ(status, 0);
    EXPECT_EQ(filesIn(dir / "piv" / "SV1"), std::vector<std::string>{"000036.vti"});
    EXPECT_TEXT(out, HasSubstr("removed " + (dir / "piv" / "SV1" / stale).string() + ", left by process"));
}

TEST(AtomicWrite, UncommittedFileLeavesNothingAndTargetUntouched)
{
    const fs::path dir = testDir();
    const fs::path target = dir / "profiles.dat";
    writeFile(target, "old contents\n");
    {
        gf::AtomicFile file(target);
        file.stream() << "new contents that must never appear\n";
        file.stream().flush();
        EXPECT_TRUE(fs::exists(file.tempPath()));
        EXPECT_EQ(gf::readTextFile(target), "old contents\n");   // not yet visible
    }
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"profiles.dat"});
    EXPECT_EQ(gf::readTextFile(target), "old contents\n");

    // a new target that is never committed does not appear at all
    {
        gf::AtomicFile file(dir / "fresh.dat");
        file.stream() << "x";
    }
    EXPECT_FALSE(fs::exists(dir / "fresh.dat"));
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"profiles.dat"});

    // an exception thrown while writing leaves no temporary file either
    try
    {
        gf::AtomicFile file(target);
        file.stream() << "partial";
        throw gf::Error("interrupted");
    }
    catch (const gf::Error&) {}
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"profiles.dat"});
    EXPECT_EQ(gf::readTextFile(target), "old contents\n");
}

TEST(AtomicWrite, CommitReplacesTheTarget)
{
    const fs::path dir = testDir();
    const fs::path target = dir / "sub" / "folder" / "out.txt";   // folders are created
    {
        gf::AtomicFile file(target);
        file.stream() << "first\n";
        file.commit();
    }
    EXPECT_EQ(gf::readTextFile(target), "first\n");
    gf::atomicWriteText(target, "second\n");
    EXPECT_EQ(gf::readTextFile(target), "second\n");
    EXPECT_EQ(filesIn(target.parent_path()), std::vector<std::string>{"out.txt"});

    const std::vector<unsigned char> bytes{0, 1, 2, 255, 10, 13, 0};
    gf::atomicWriteBinary(dir / "data.bin", bytes.data(), bytes.size());
    const std::string read = gf::readTextFile(dir / "data.bin");
    EXPECT_EQ(std::vector<unsigned char>(read.begin(), read.end()), bytes);
}

TEST(AtomicWrite, ReplacementIsAtomicForAReader)
{
    // a reader that opened the old file keeps reading the old, complete contents:
    // the new file is renamed over it, never rewritten in place
    const fs::path dir = testDir();
    const fs::path target = dir / "table.dat";
    const std::string oldText(100000, 'a');
    gf::atomicWriteText(target, oldText);
    std::ifstream reader(target, std::ios::binary);
    ASSERT_TRUE(reader.good());
    gf::atomicWriteText(target, std::string(50, 'b'));
    std::string seen((std::istreambuf_iterator<char>(reader)), std::istreambuf_iterator<char>());
    EXPECT_EQ(seen, oldText);
    EXPECT_EQ(gf::readTextFile(target), std::string(50, 'b'));
}

TEST(AtomicWrite, CommitTemporaryAndErrors)
{
    const fs::path dir = testDir();
    const fs::path target = dir / "image.png";
    const fs::path temp = gf::temporaryPathFor(target);
    writeFile(temp, "png bytes");
    gf::commitTemporary(temp, target);
    EXPECT_FALSE(fs::exists(temp));
    EXPECT_EQ(gf::readTextFile(target), "png bytes");

    EXPECT_GF_ERROR(gf::commitTemporary(dir / "absent.tmp", dir / "x" / "y.png"),
                    HasSubstr("file: " + (dir / "x" / "y.png").string()
                              + ": cannot move the finished file into place"));
    EXPECT_GF_ERROR(gf::readTextFile(dir / "absent"),
                    Eq("file: " + (dir / "absent").string() + ": file does not exist"));
    // a folder where the file's parent should be
    writeFile(dir / "plainFile", "x");
    EXPECT_GF_ERROR(gf::atomicWriteText(dir / "plainFile" / "out.txt", "x"),
                    HasSubstr("file: " + (dir / "plainFile").string() + ": cannot create folder"));
}


// LIBRARY BUG (kept failing on purpose, see the report): a folder reads as "" instead of
// failing, so DatTable::read of a folder gives an empty table without an error.
TEST(AtomicWrite, ReadTextFileOfAFolderFails)
{
    const fs::path dir = testDir();
    EXPECT_GF_ERROR(gf::readTextFile(dir), HasSubstr("file: " + dir.string() + ": "));
    EXPECT_GF_ERROR(gf::DatTable::read(dir), HasSubstr("file: " + dir.string() + ": "));
}


// * * * * * * * * * * * * * * * * .dat tables * * * * * * * * * * * * * * * //

TEST(DatTable, WriteReadRoundTripWithNaNUnitsAndComments)
{
    const fs::path dir = testDir();
    const fs::path path = dir / "postProcessing" / "granularProfiles" / "dem" / "profiles.dat";
    gf::DatTable table({{"z", "m"}, {"zD43", ""}, {"u", "m/s"}, {"T2D", "m^2/s^2"}});
    table.addComment("granularProfiles: DEM truth, view SV1");
    table.addComment("steadyWindow 1.25 4.25 [s]");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    table.addRow({1.0e-3, 0.5, 0.512, 3.2e-4});
    table.addRow({2.0e-3, 1.5, nan, -1.25e-7});
    table.addRow({-3.5e-3, 123456.7, 1e300, 0.0});
    table.write(path);
    EXPECT_EQ(filesIn(path.parent_path()), std::vector<std::string>{"profiles.dat"});

    const std::string text = gf::readTextFile(path);
    EXPECT_EQ(text.substr(0, text.find("\n", text.find("T2D"))),
              "# granularProfiles: DEM truth, view SV1\n"
              "# steadyWindow 1.25 4.25 [s]\n"
              "# z [m] zD43 [] u [m/s] T2D [m^2/s^2]");
    EXPECT_TEXT(text, HasSubstr("\n0.002 1.5 nan -1.25e-07\n"));

    const gf::DatTable read = gf::DatTable::read(path);
    ASSERT_EQ(read.columns().size(), 4u);
    EXPECT_EQ(read.columns()[0].name, "z");
    EXPECT_EQ(read.columns()[0].units, "m");
    EXPECT_EQ(read.columns()[1].name, "zD43");
    EXPECT_EQ(read.columns()[1].units, "");
    EXPECT_EQ(read.columns()[3].units, "m^2/s^2");
    EXPECT_EQ(read.comments(), table.comments());
    ASSERT_EQ(read.rows(), 3u);
    for (std::size_t i = 0; i < read.rows(); ++i)
    {
        for (std::size_t k = 0; k < 4; ++k)
        {
            const double expected = table.row(i)[k];
            const double got = read.row(i)[k];
            if (std::isnan(expected)) { EXPECT_TRUE(std::isnan(got)) << i << "," << k; continue; }
            EXPECT_NEAR(got, expected, 1e-7*std::abs(expected)) << i << "," << k;
        }
    }
    EXPECT_TRUE(std::isnan(read.column("u")[1]));
    EXPECT_DOUBLE_EQ(read.column("u")[0], 0.512);
    EXPECT_TRUE(read.hasColumn("T2D"));
    EXPECT_FALSE(read.hasColumn("T3D"));
    EXPECT_EQ(read.commentValue("steadyWindow"), "1.25 4.25 [s]");
    EXPECT_EQ(read.commentValue("absent"), "");
    EXPECT_EQ(read.commentValue("steady"), "");   // a whole key, not a prefix
}

TEST(DatTable, ReadsUnitsWithSpacesAndColumnsWithoutUnits)
{
    const fs::path dir = testDir();
    writeFile(dir / "t.dat", "# index time [s] T [m^2 s^-2]\n1 0.5 2\n\n2 1.0 NaN\n");
    const gf::DatTable t = gf::DatTable::read(dir / "t.dat");
    ASSERT_EQ(t.columns().size(), 3u);
    EXPECT_EQ(t.columns()[0].name, "index");
    EXPECT_EQ(t.columns()[0].units, "");
    EXPECT_EQ(t.columns()[1].name, "time");
    EXPECT_EQ(t.columns()[1].units, "s");
    EXPECT_EQ(t.columns()[2].units, "m^2 s^-2");
    EXPECT_EQ(t.column("time"), (std::vector<double>{0.5, 1.0}));
    EXPECT_TRUE(std::isnan(t.column("T")[1]));
}

TEST(DatTable, Errors)
{
    const fs::path dir = testDir();
    gf::DatTable table({{"z", "m"}, {"u", "m/s"}});
    EXPECT_GF_ERROR(table.addRow({1.0}), Eq("row of 1 values for a table of 2 columns"));
    EXPECT_GF_ERROR(table.column("T"), Eq("table has no column 'T' (columns: z, u)"));
    table.addRow({1, 2});
    table.write(dir / "p.dat");
    EXPECT_GF_ERROR(gf::DatTable::read(dir / "p.dat").column("T"),
                    Eq("file: " + (dir / "p.dat").string() + ": table has no column 'T' (columns: z, u)"));

    writeFile(dir / "short.dat", "# a [m] b [m]\n1 2\n3\n");
    EXPECT_GF_ERROR(gf::DatTable::read(dir / "short.dat"),
                    Eq("file: " + (dir / "short.dat").string()
                       + " at line 3: row has 1 values but the header names 2 columns"));
    writeFile(dir / "word.dat", "# a [m]\n\n1\nabc\n");
    EXPECT_GF_ERROR(gf::DatTable::read(dir / "word.dat"),
                    Eq("file: " + (dir / "word.dat").string() + " at line 4: 'abc' is not a number"));
    writeFile(dir / "noHeader.dat", "1 2\n");
    EXPECT_GF_ERROR(gf::DatTable::read(dir / "noHeader.dat"),
                    Eq("file: " + (dir / "noHeader.dat").string()
                       + " at line 1: table has no '#' header naming its columns"));
    EXPECT_GF_ERROR(gf::DatTable::read(dir / "absent.dat"), HasSubstr("file does not exist"));
}

// LIBRARY BUG (kept failing on purpose, see the report): a table with a header but no
// rows (e.g. profiles of an empty bin range) reads back without its units, and a unit
// with a space such as [m^2 s^-2] turns its second half into an extra column.
TEST(DatTable, HeaderOnlyTableKeepsColumnsAndUnits)
{
    const fs::path dir = testDir();
    gf::DatTable table({{"z", "m"}, {"T", "m^2 s^-2"}});
    table.addComment("steadyWindow 0 1 [s]");
    table.write(dir / "empty.dat");
    const gf::DatTable read = gf::DatTable::read(dir / "empty.dat");
    EXPECT_EQ(read.rows(), 0u);
    EXPECT_EQ(read.commentValue("steadyWindow"), "0 1 [s]");
    ASSERT_EQ(read.columns().size(), 2u);
    EXPECT_EQ(read.columns()[0].units, "m");
    EXPECT_EQ(read.columns()[1].units, "m^2 s^-2");
}


// * * * * * * * * * * * * * * * * VTK output * * * * * * * * * * * * * * * * //

TEST(VtkWriter, VtiRoundTripValuesDimsAndVectorComponents)
{
    const fs::path dir = testDir();
    const int nx = 5, nz = 3;
    std::vector<float> u(nx*nz), w(nx*nz), ux(nx*nz), uz(nx*nz);
    for (int j = 0; j < nz; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            const int k = i + nx*j;   // x fastest
            u[k] = 0.25f*i + 10.0f*j;
            w[k] = -0.5f*k;
            ux[k] = 1.0f + i;
            uz[k] = -2.0f - j;
        }
    }
    gf::VtiImage image(nx, nz, {1.0e-3, 2.0e-3}, {4e-4, 5e-4});
    EXPECT_EQ(image.nx(), nx);
    EXPECT_EQ(image.nz(), nz);
    image.addField("u", u);
    image.addField("w", w);
    image.addVectorField("U", ux, uz);
    const fs::path path = dir / "piv" / "SV1" / "000001.vti";
    image.write(path);
    EXPECT_EQ(filesIn(path.parent_path()), std::vector<std::string>{"000001.vti"});

    int readNx = 0, readNz = 0;
    EXPECT_EQ(gf::readVtiField(path, "u", &readNx, &readNz), u);
    EXPECT_EQ(readNx, nx);
    EXPECT_EQ(readNz, nz);
    EXPECT_EQ(gf::readVtiField(path, "w"), w);
    EXPECT_EQ(gf::readVtiField(path, "U", nullptr, nullptr, 0), ux);
    EXPECT_EQ(gf::readVtiField(path, "U", nullptr, nullptr, 1), std::vector<float>(nx*nz, 0.0f));
    EXPECT_EQ(gf::readVtiField(path, "U", nullptr, nullptr, 2), uz);

    // the geometry is in metres in the x-z frame
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.string().c_str());
    reader->Update();
    vtkImageData* data = reader->GetOutput();
    double origin[3], spacing[3];
    data->GetOrigin(origin);
    data->GetSpacing(spacing);
    EXPECT_DOUBLE_EQ(origin[0], 1.0e-3);
    EXPECT_DOUBLE_EQ(origin[1], 2.0e-3);
    EXPECT_DOUBLE_EQ(spacing[0], 4e-4);
    EXPECT_DOUBLE_EQ(spacing[1], 5e-4);
    EXPECT_EQ(data->GetNumberOfPoints(), nx*nz);
    EXPECT_EQ(data->GetPointData()->GetArray("U")->GetNumberOfComponents(), 3);
    // the file is binary (base64 inline) and compressed, as DESIGN.md §4 asks
    const std::string text = gf::readTextFile(path);
    EXPECT_TEXT(text, HasSubstr("compressor=\"vtkZLibDataCompressor\""));
    EXPECT_TEXT(text, HasSubstr("Name=\"u\" format=\"binary\""));
    EXPECT_EQ(text.find("format=\"ascii\""), std::string::npos);
}

TEST(VtkWriter, ReadVtiGivesGeometryAndEveryArrayInOneRead)
{
    const fs::path dir = testDir();
    gf::VtiImage image(3, 2, {0.5e-3, 1.25e-3}, {2e-4, 3e-4});
    image.addField("u", {1, 2, 3, 4, 5, 6});
    image.addVectorField("U", {1, 1, 1, 1, 1, 1}, {-1, -2, -3, -4, -5, -6});
    image.write(dir / "f.vti");
    const gf::VtiData data = gf::readVti(dir / "f.vti");
    EXPECT_EQ(data.nx, 3);
    EXPECT_EQ(data.nz, 2);
    EXPECT_DOUBLE_EQ(data.origin[0], 0.5e-3);
    EXPECT_DOUBLE_EQ(data.origin[1], 1.25e-3);
    EXPECT_DOUBLE_EQ(data.spacing[0], 2e-4);
    EXPECT_DOUBLE_EQ(data.spacing[1], 3e-4);
    EXPECT_EQ(data.field("u"), (std::vector<float>{1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(data.field("U_2"), (std::vector<float>{-1, -2, -3, -4, -5, -6}));
    EXPECT_EQ(data.field("U_1"), (std::vector<float>(6, 0.0f)));
    EXPECT_FALSE(data.has("U"));
    EXPECT_GF_ERROR(data.field("w"), Eq("file: " + (dir / "f.vti").string() + ": no point array 'w'"));
    EXPECT_GF_ERROR(gf::readVti(dir / "absent.vti"), HasSubstr("file does not exist"));
}

TEST(VtkWriter, VtiErrors)
{
    const fs::path dir = testDir();
    EXPECT_GF_ERROR(gf::VtiImage(0, 3, {0, 0}, {1, 1}),
                    Eq("image data needs at least one point in each direction"));
    gf::VtiImage image(2, 2, {0, 0}, {1, 1});
    EXPECT_GF_ERROR(image.addField("u", {1, 2, 3}), Eq("field 'u' has 3 values for a 2x2 image"));
    EXPECT_GF_ERROR(image.addVectorField("U", {1, 2, 3, 4}, {1}),
                    Eq("vector field 'U' does not match the image size"));
    image.addField("u", {1, 2, 3, 4});
    image.write(dir / "a.vti");
    EXPECT_GF_ERROR(gf::readVtiField(dir / "a.vti", "w"),
                    Eq("file: " + (dir / "a.vti").string() + ": no point array 'w'"));
    EXPECT_GF_ERROR(gf::readVtiField(dir / "a.vti", "u", nullptr, nullptr, 1),
                    Eq("file: " + (dir / "a.vti").string() + ": array 'u' has no component 1"));
    EXPECT_GF_ERROR(gf::readVtiField(dir / "absent.vti", "u"),
                    Eq("file: " + (dir / "absent.vti").string() + ": file does not exist"));
}

TEST(VtkWriter, VtpParticlesReadBackByVtk)
{
    const fs::path dir = testDir();
    const std::vector<float> x{0.0f, 1e-3f, 2e-3f, 3e-3f};
    const std::vector<float> y{0.5e-3f, 0.5e-3f, 1e-3f, 2e-3f};
    const std::vector<float> z{1.2e-3f, 2e-3f, 3e-3f, 4e-3f};
    const std::vector<float> d{8e-4f, 9e-4f, 1e-3f, 7e-4f};
    const std::vector<float> vx{0.1f, 0.2f, 0.3f, 0.4f};
    gf::VtpParticles particles;
    particles.setPoints(x, y, z);
    particles.addField("d", d);
    particles.addVectorField("v", vx, y, z);
    EXPECT_GF_ERROR(particles.addField("bad", {1.0f}),
                    Eq("particle field 'bad' does not match the number of particles"));
    EXPECT_GF_ERROR(particles.setPoints(x, y, {1.0f}), Eq("particle coordinates have different lengths"));
    EXPECT_GF_ERROR(particles.addVectorField("w", vx, y, {1.0f}),
                    Eq("particle vector field 'w' does not match the number of particles"));
    const fs::path path = dir / "dem" / "VTK" / "particles_000010.vtp";
    particles.write(path);
    EXPECT_EQ(filesIn(path.parent_path()), std::vector<std::string>{"particles_000010.vtp"});

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.string().c_str());
    reader->Update();
    ASSERT_EQ(reader->GetErrorCode(), 0u);
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), 4);
    EXPECT_EQ(poly->GetNumberOfVerts(), 4);
    for (vtkIdType i = 0; i < 4; ++i)
    {
        double p[3];
        poly->GetPoint(i, p);
        EXPECT_FLOAT_EQ(static_cast<float>(p[0]), x[i]);
        EXPECT_FLOAT_EQ(static_cast<float>(p[1]), y[i]);
        EXPECT_FLOAT_EQ(static_cast<float>(p[2]), z[i]);
    }
    vtkDataArray* dArray = poly->GetPointData()->GetArray("d");
    ASSERT_NE(dArray, nullptr);
    EXPECT_EQ(dArray->GetNumberOfComponents(), 1);
    EXPECT_FLOAT_EQ(static_cast<float>(dArray->GetComponent(2, 0)), 1e-3f);
    vtkDataArray* vArray = poly->GetPointData()->GetArray("v");
    ASSERT_NE(vArray, nullptr);
    EXPECT_EQ(vArray->GetNumberOfComponents(), 3);
    EXPECT_FLOAT_EQ(static_cast<float>(vArray->GetComponent(3, 0)), 0.4f);
    EXPECT_FLOAT_EQ(static_cast<float>(vArray->GetComponent(3, 2)), 4e-3f);
}

TEST(VtkWriter, PvdIsAValidCollection)
{
    const fs::path dir = testDir();
    const fs::path path = dir / "piv" / "SV1" / "piv.pvd";
    gf::writePvd(path, {{0.0, "000000.vti"}, {1.0/1800.0, "000001.vti"}, {2.5, "000002.vti"}});
    EXPECT_EQ(filesIn(path.parent_path()), std::vector<std::string>{"piv.pvd"});

    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(path.string().c_str());
    ASSERT_EQ(parser->Parse(), 1);
    vtkXMLDataElement* root = parser->GetRootElement();
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    ASSERT_NE(collection, nullptr);
    ASSERT_EQ(collection->GetNumberOfNestedElements(), 3);
    const char* files[] = {"000000.vti", "000001.vti", "000002.vti"};
    const double times[] = {0.0, 1.0/1800.0, 2.5};
    for (int k = 0; k < 3; ++k)
    {
        vtkXMLDataElement* dataSet = collection->GetNestedElement(k);
        EXPECT_STREQ(dataSet->GetName(), "DataSet");
        EXPECT_STREQ(dataSet->GetAttribute("file"), files[k]);
        EXPECT_NEAR(std::stod(dataSet->GetAttribute("timestep")), times[k], 1e-12);
    }
}


// * * * * * * * * * * * * * * * * * Progress * * * * * * * * * * * * * * * * //

TEST(Progress, FormatDuration)
{
    EXPECT_EQ(gf::Progress::formatDuration(0), "0:00");
    EXPECT_EQ(gf::Progress::formatDuration(59.4), "0:59");
    EXPECT_EQ(gf::Progress::formatDuration(59.6), "1:00");
    EXPECT_EQ(gf::Progress::formatDuration(19), "0:19");
    EXPECT_EQ(gf::Progress::formatDuration(754), "12:34");
    EXPECT_EQ(gf::Progress::formatDuration(3599), "59:59");
    EXPECT_EQ(gf::Progress::formatDuration(3600), "1:00:00");
    EXPECT_EQ(gf::Progress::formatDuration(3725), "1:02:05");
    EXPECT_EQ(gf::Progress::formatDuration(100*3600 + 1), "100:00:01");
    EXPECT_EQ(gf::Progress::formatDuration(-1), "?");
    EXPECT_EQ(gf::Progress::formatDuration(std::numeric_limits<double>::quiet_NaN()), "?");
    EXPECT_EQ(gf::Progress::formatDuration(std::numeric_limits<double>::infinity()), "?");
}

TEST(Progress, LineFormat)
{
    gf::Progress progress("pivFoam SV1", 400, nullptr);
    EXPECT_TEXT(progress.line(), MatchesRegex("pivFoam SV1: 0/400 \\(0%\\) 0/s, elapsed 0:00, ETA \\?"));
    progress.advance(120);
    EXPECT_EQ(progress.done(), 120);
    EXPECT_TEXT(progress.line(),
                MatchesRegex("pivFoam SV1: 120/400 \\(30%\\) [0-9.e+]+/s, elapsed 0:00, ETA [0-9:]+"));
    gf::Progress unknownTotal("frames", 0, nullptr);
    unknownTotal.advance(5);
    EXPECT_TEXT(unknownTotal.line(), MatchesRegex("frames: 5 [0-9.e+]+/s, elapsed 0:00"));
}

TEST(Progress, RateAndEta)
{
    gf::Progress progress("x", 10, nullptr);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    progress.advance(2);
    // 2 in ~0.2 s: ~10/s, so the 8 left take ~0.8 s
    const std::string line = progress.line();
    std::smatch m;
    ASSERT_TRUE(std::regex_search(line, m, std::regex("\\) ([0-9.e+]+)/s"))) << line;
    const double rate = std::stod(m[1]);
    EXPECT_GT(rate, 0.5) << line;     // generous: a loaded machine sleeps longer
    EXPECT_LE(rate, 10.0) << line;    // the sleep takes at least 0.2 s
    EXPECT_TEXT(line, MatchesRegex(".*, ETA 0:[0-9][0-9]"));
}

TEST(Progress, AResumedRunsRateCountsOnlyWhatItDid)
{
    // a DEM run resumed at frame 1000 of 2000: the 1000 are done, but took the killed run's
    // time; counted in the rate they made the ETA ~1000x too short
    gf::Progress progress("flow", 2000, nullptr);
    progress.resumedFrom(1000);
    EXPECT_TEXT(progress.line(), HasSubstr("flow: 1000/2000 (50%) 0/s"));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    progress.advance(2);
    const std::string line = progress.line();
    std::smatch m;
    ASSERT_TRUE(std::regex_search(line, m, std::regex("\\) ([0-9.e+]+)/s"))) << line;
    EXPECT_LE(std::stod(m[1]), 10.0) << line;     // 2 in at least 0.2 s
    EXPECT_TEXT(line, HasSubstr("1002/2000 (50%)"));
    // 998 left at <= 10/s: at least 99.8 s
    ASSERT_TRUE(std::regex_search(line, m, std::regex("ETA (?:([0-9]+):)?([0-9]+):([0-9][0-9])$"))) << line;
    const int hours = m[1].matched ? std::stoi(m[1]) : 0;
    EXPECT_GE(3600*hours + 60*std::stoi(m[2]) + std::stoi(m[3]), 99) << line;
}

TEST(Progress, SinkIsCalledEveryIntervalAndOnFinish)
{
    std::vector<std::pair<std::string, bool>> calls;
    const auto sink = [&](const std::string& line, bool final) { calls.emplace_back(line, final); };
    {
        gf::Progress often("often", 3, sink, 0.0);
        often.advance();
        often.advance();
        often.advance();
        often.finish();
    }
    ASSERT_EQ(calls.size(), 4u);
    EXPECT_FALSE(calls[0].second);
    EXPECT_TEXT(calls[0].first, HasSubstr("often: 1/3 (33%)"));
    EXPECT_TRUE(calls[3].second);
    EXPECT_TEXT(calls[3].first, HasSubstr("often: 3/3 (100%)"));

    calls.clear();
    gf::Progress rarely("rarely", 100, sink, 3600.0);
    for (int k = 0; k < 100; ++k) rarely.advance();
    EXPECT_TRUE(calls.empty());
    rarely.finish();
    ASSERT_EQ(calls.size(), 1u);
    EXPECT_TRUE(calls[0].second);
    EXPECT_TEXT(calls[0].first, HasSubstr("rarely: 100/100 (100%)"));
}

TEST(Progress, AdvanceIsThreadSafe)
{
    long sinkCalls = 0;
    gf::Progress progress("threads", 40000, [&](const std::string&, bool) { ++sinkCalls; }, 0.0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
    {
        threads.emplace_back([&] { for (int k = 0; k < 10000; ++k) progress.advance(); });
    }
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(progress.done(), 40000);
    // a thread whose clock reading is older than the last report skips its report, so
    // only an upper bound holds; the count is consistent because the sink runs under the lock
    EXPECT_GT(sinkCalls, 0);
    EXPECT_LE(sinkCalls, 40000);
}


// * * * * * * * * * * * * * * * * * ArgList * * * * * * * * * * * * * * * * //

namespace
{

gf::ArgSpec pivSpec()
{
    gf::ArgSpec spec("pivFoam", "Multi-pass window-deformation PIV of a case's images");
    spec.addOption("view", "NAME", "process only this view (default: all)");
    spec.addOption("shift", "PX", "a shift in pixels");
    spec.addOption("passes", "N", "number of passes");
    spec.addBoolOption("overwrite", "recompute pairs whose output exists");
    spec.addDictionary("system/pivDict");
    spec.addExample("pivFoam -case cases/chuteFixed38 -view SV1");
    return spec;
}

} // namespace

TEST(ArgList, CaseOptionsAndBoolOptions)
{
    const gf::ArgSpec spec = pivSpec();
    {
        Argv a{"pivFoam"};
        const gf::ArgList args(spec, a.argc(), a.argv());
        EXPECT_EQ(args.caseDir(), ".");
        EXPECT_FALSE(args.found("view"));
        EXPECT_FALSE(args.found("overwrite"));
        EXPECT_FALSE(args.helpRequested());
        EXPECT_FALSE(args.versionRequested());
        EXPECT_FALSE(args.parallel());
        EXPECT_EQ(args.optionOrDefault("view", "all"), "all");
        EXPECT_GF_ERROR(args.option("view"), Eq("option -view was not given"));
    }
    {
        Argv a{"pivFoam", "-case", "cases/chuteFixed38", "-view", "SV1", "-overwrite",
               "-shift", "-3.5", "--passes", "4"};
        const gf::ArgList args(spec, a.argc(), a.argv());
        EXPECT_EQ(args.caseDir(), "cases/chuteFixed38");
        EXPECT_EQ(args.option("view"), "SV1");
        EXPECT_EQ(args.optionOrDefault("view", "all"), "SV1");
        EXPECT_TRUE(args.found("overwrite"));
        EXPECT_DOUBLE_EQ(args.optionDouble("shift"), -3.5);
        EXPECT_EQ(args.optionInt("passes"), 4);
        EXPECT_TRUE(args.arguments().empty());
        EXPECT_EQ(args.commandLine(),
                  "pivFoam -case cases/chuteFixed38 -view SV1 -overwrite -shift -3.5 --passes 4");
    }
    {
        Argv a{"pivFoam", "-shift", "abc", "-passes", "4.5"};
        const gf::ArgList args(spec, a.argc(), a.argv());
        EXPECT_GF_ERROR(args.optionDouble("shift"), Eq("option -shift expects a number, got 'abc'"));
        EXPECT_GF_ERROR(args.optionInt("passes"), Eq("option -passes expects an integer, got '4.5'"));
    }
}

TEST(ArgList, UnknownOptionAndMissingValues)
{
    const gf::ArgSpec spec = pivSpec();
    {
        Argv a{"pivFoam", "-veiw", "SV1"};
        EXPECT_GF_ERROR(gf::ArgList(spec, a.argc(), a.argv()),
                        Eq("unknown option '-veiw' (see pivFoam -help)"));
    }
    {
        Argv a{"pivFoam", "-view"};
        EXPECT_GF_ERROR(gf::ArgList(spec, a.argc(), a.argv()), Eq("option -view needs a value NAME"));
    }
    {
        Argv a{"pivFoam", "-case"};
        EXPECT_GF_ERROR(gf::ArgList(spec, a.argc(), a.argv()), Eq("option -case needs a directory"));
    }
    {
        // -parallel exists only where the executable allows it
        Argv a{"pivFoam", "-parallel"};
        EXPECT_GF_ERROR(gf::ArgList(spec, a.argc(), a.argv()),
                        Eq("unknown option '-parallel' (see pivFoam -help)"));
        gf::ArgSpec parallelSpec = pivSpec();
        parallelSpec.allowParallel();
        EXPECT_TRUE(gf::ArgList(parallelSpec, a.argc(), a.argv()).parallel());
    }
    {
        gf::ArgSpec noCaseSpec("gfDictionary", "edit a dictionary");
        noCaseSpec.noCase();
        Argv a{"gfDictionary", "-case", "x"};
        EXPECT_GF_ERROR(gf::ArgList(noCaseSpec, a.argc(), a.argv()),
                        Eq("unknown option '-case' (see gfDictionary -help)"));
    }
}

TEST(ArgList, ArgumentCounts)
{
    gf::ArgSpec spec("gfDictionary", "query and edit a dictionary");
    spec.addArgument("dictionary", "the dictionary file");
    spec.addOption("entry", "PATH", "the entry");
    {
        Argv a{"gfDictionary"};
        EXPECT_GF_ERROR(gf::ArgList(spec, a.argc(), a.argv()),
                        Eq("gfDictionary takes 1 argument(s), got 0 (see gfDictionary -help)"));
    }
    {
        Argv a{"gfDictionary", "a", "b"};
        EXPECT_GF_ERROR(gf::ArgList(spec, a.argc(), a.argv()),
                        Eq("gfDictionary takes 1 argument(s), got 2 (see gfDictionary -help)"));
    }
    {
        Argv a{"gfDictionary", "system/pivDict", "-entry", "passes/windowSize"};
        const gf::ArgList args(spec, a.argc(), a.argv());
        EXPECT_EQ(args.arguments(), std::vector<std::string>{"system/pivDict"});
        EXPECT_EQ(args.option("entry"), "passes/windowSize");
    }
    {
        // a negative number is an argument, not an option
        gf::ArgSpec numberSpec("scale", "scale by a factor");
        numberSpec.addArgument("factor", "the factor");
        Argv a{"scale", "-2.5"};
        EXPECT_EQ(gf::ArgList(numberSpec, a.argc(), a.argv()).arguments(), std::vector<std::string>{"-2.5"});
        Argv b{"scale", "-.5"};
        EXPECT_EQ(gf::ArgList(numberSpec, b.argc(), b.argv()).arguments(), std::vector<std::string>{"-.5"});
    }
}

// Any number of arguments after the required ones (caseVariant's changes)
TEST(ArgList, RemainingArguments)
{
    gf::ArgSpec spec("caseVariant", "make a variant");
    spec.addArgument("first", "one that is required");
    spec.addRemainingArguments("FILE/ENTRY=VALUE", "the changes");
    {
        Argv a{"caseVariant"};
        EXPECT_GF_ERROR(gf::ArgList(spec, a.argc(), a.argv()),
                        Eq("caseVariant takes at least 1 argument(s), got 0 (see caseVariant -help)"));
    }
    for (std::size_t n : {1u, 2u, 4u})
    {
        std::vector<std::string> words{"caseVariant"};
        for (std::size_t i = 0; i < n; ++i) words.push_back("a/b/c=" + std::to_string(i));
        std::vector<char*> argv;
        for (std::string& w : words) argv.push_back(w.data());
        EXPECT_EQ(gf::ArgList(spec, int(argv.size()), argv.data()).arguments().size(), n);
    }
    EXPECT_NE(spec.usage().find("Usage: caseVariant [OPTIONS] <first> [<FILE/ENTRY=VALUE>...]"),
              std::string::npos) << spec.usage();
}

TEST(ArgList, HelpAndVersionSkipTheArgumentCount)
{
    gf::ArgSpec spec = pivSpec();
    spec.addArgument("view", "the view");
    for (const std::string flag : {"-help", "--help", "-h"})
    {
        Argv a{"pivFoam", flag};
        const gf::ArgList args(spec, a.argc(), a.argv());
        EXPECT_TRUE(args.helpRequested()) << flag;
    }
    Argv v{"pivFoam", "-version"};
    EXPECT_TRUE(gf::ArgList(spec, v.argc(), v.argv()).versionRequested());
}

TEST(ArgList, Usage)
{
    gf::ArgSpec spec = pivSpec();
    spec.addArgument("view", "the view to process");
    spec.allowParallel();
    const std::string usage = spec.usage();
    EXPECT_EQ(usage.substr(0, usage.find('\n')), "Usage: pivFoam [OPTIONS] <view>");
    EXPECT_TEXT(usage, HasSubstr("\nMulti-pass window-deformation PIV of a case's images\n"));
    EXPECT_TEXT(usage, HasSubstr("\n  <view>"));
    EXPECT_TEXT(usage, HasSubstr("\n  -case DIR             case directory (default: .)\n"));
    EXPECT_TEXT(usage, HasSubstr("\n  -parallel "));
    EXPECT_TEXT(usage, HasSubstr("\n  -view NAME            process only this view (default: all)\n"));
    EXPECT_TEXT(usage, HasSubstr("\n  -overwrite            recompute pairs whose output exists\n"));
    EXPECT_TEXT(usage, HasSubstr("\n  -help "));
    EXPECT_TEXT(usage, HasSubstr("\n  -version "));
    EXPECT_TEXT(usage, HasSubstr("\nReads (relative to the case):\n  system/pivDict\n"));
    EXPECT_TEXT(usage, HasSubstr("\nExamples:\n  pivFoam -case cases/chuteFixed38 -view SV1\n"));
    gf::ArgSpec noCase("gfDictionary", "d");
    noCase.noCase();
    EXPECT_EQ(noCase.usage().find("-case"), std::string::npos);
}


// * * * * * * * * * * * * * * * runApplication * * * * * * * * * * * * * * * //

TEST(Application, ErrorBecomesOneLineAndExitStatusOne)
{
    const gf::ArgSpec spec = pivSpec();
    Argv a{"pivFoam", "-view", "SV1"};
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    const int status = gf::runApplication(spec, a.argc(), a.argv(), [](const gf::ArgList& args, gf::Log&)
    {
        throw gf::Error::undefinedKeyword("cases/chuteFixed38/system/pivDict", 12, "pivDict/passes",
                                          "windowSizes");
        return 0;
    });
    const std::string out = testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(status, 1);
    EXPECT_EQ(out, "");
    EXPECT_EQ(err, "pivFoam: file: cases/chuteFixed38/system/pivDict at line 12: keyword 'windowSizes'"
                   " is undefined in dictionary 'pivDict/passes'\n");
}

TEST(Application, OtherExceptionsAndBadCommandLines)
{
    const gf::ArgSpec spec = pivSpec();
    {
        Argv a{"pivFoam"};
        testing::internal::CaptureStderr();
        const int status = gf::runApplication(spec, a.argc(), a.argv(), [](const gf::ArgList&, gf::Log&) -> int
        {
            throw std::runtime_error("out of memory");
        });
        EXPECT_EQ(status, 1);
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "pivFoam: error: out of memory\n");
    }
    {
        Argv a{"pivFoam", "-bogus"};
        bool ran = false;
        testing::internal::CaptureStderr();
        const int status = gf::runApplication(spec, a.argc(), a.argv(), [&](const gf::ArgList&, gf::Log&)
        {
            ran = true;
            return 0;
        });
        EXPECT_EQ(status, 1);
        EXPECT_FALSE(ran);
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "pivFoam: unknown option '-bogus' (see pivFoam -help)\n");
    }
}

TEST(Application, HelpVersionAndBody)
{
    const gf::ArgSpec spec = pivSpec();
    bool ran = false;
    const auto body = [&](const gf::ArgList& args, gf::Log& log)
    {
        ran = true;
        log.info("processing " + args.option("view"));
        log.warning("view SV2 has no images");
        return 7;
    };
    {
        Argv a{"pivFoam", "-help"};
        testing::internal::CaptureStdout();
        EXPECT_EQ(gf::runApplication(spec, a.argc(), a.argv(), body), 0);
        const std::string out = testing::internal::GetCapturedStdout();
        EXPECT_EQ(out, spec.usage());
        EXPECT_EQ(out.rfind("Usage: pivFoam", 0), 0u);
        EXPECT_FALSE(ran);
    }
    {
        Argv a{"pivFoam", "-version"};
        testing::internal::CaptureStdout();
        EXPECT_EQ(gf::runApplication(spec, a.argc(), a.argv(), body), 0);
        EXPECT_EQ(testing::internal::GetCapturedStdout(), "pivFoam (" + gf::versionString() + ")\n");
        EXPECT_FALSE(ran);
    }
    {
        Argv a{"pivFoam", "-view", "SV1"};
        testing::internal::CaptureStdout();
        testing::internal::CaptureStderr();
        EXPECT_EQ(gf::runApplication(spec, a.argc(), a.argv(), body), 7);   // the body's status
        EXPECT_EQ(testing::internal::GetCapturedStdout(), "processing SV1\n");
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "pivFoam: warning: view SV2 has no images\n");
        EXPECT_TRUE(ran);
    }
}

TEST(Application, ProgressSinkWritesLinesInALog)
{
    gf::Log log("pivFoam");
    testing::internal::CaptureStdout();   // not a terminal: one line per report
    {
        gf::Progress progress("SV1", 2, log.progressSink(), 0.0);
        progress.advance();
        progress.advance();
        progress.finish();
    }
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_TEXT(out, MatchesRegex("SV1: 1/2 \\(50%\\)[^\n]*\nSV1: 2/2 \\(100%\\)[^\n]*\nSV1: 2/2 \\(100%\\)[^\n]*\n"));
    EXPECT_EQ(out.find('\r'), std::string::npos);

    gf::Log quiet("pivFoam");
    quiet.quiet = true;
    testing::internal::CaptureStdout();
    quiet.info("hidden");
    quiet.progressSink()("hidden too", true);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}
