/*---------------------------------------------------------------------------*\
Description
    Unit tests of caseTree/Gnuplot: scripts run in their own folder, the PNGs
    they name and write are reported, a failing script is named with
    gnuplot's error line, and script discovery is recursive and sorted.
\*---------------------------------------------------------------------------*/
#include "caseTree/Gnuplot.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace gf;
using namespace gf::test;

namespace
{

bool isPng(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    return in && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G';
}

} // namespace

TEST(Gnuplot, OutputsAreParsedFromSetOutputLines)
{
    const fs::path dir = test::testDir("caseTree");
    test::writeFile(dir / "a.gp", "set terminal pngcairo\nset output 'first.png'\nplot x\n"
                                  "  set out \"sub/second.png\"\n# set output 'comment.png'\nset outline\n");
    const std::vector<fs::path> outs = gnuplotOutputs(dir / "a.gp");
    ASSERT_EQ(outs.size(), 2u);
    EXPECT_EQ(outs[0], fs::path("first.png"));
    EXPECT_EQ(outs[1], fs::path("sub/second.png"));
}

TEST(Gnuplot, ScriptsAreFoundRecursivelySortedAndHiddenOnesSkipped)
{
    const fs::path dir = test::testDir("caseTree");
    for (const char* name : {"b/profiles.gp", "a/z.gp", "a/.tmp.gp", "a/data.dat", "c/d/e.gp"})
    {
        test::writeFile(dir / name, "\n");
    }
    const std::vector<fs::path> found = findGnuplotScripts(dir);
    ASSERT_EQ(found.size(), 3u);
    EXPECT_EQ(found[0], dir / "a/z.gp");
    EXPECT_EQ(found[1], dir / "b/profiles.gp");
    EXPECT_EQ(found[2], dir / "c/d/e.gp");
    EXPECT_TRUE(findGnuplotScripts(dir / "missing").empty());
}

TEST(Gnuplot, RunsInTheScriptsFolderAndReportsTheImageItWrote)
{
    if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    const fs::path dir = test::testDir("caseTree") / "postProcessing" / "x";
    test::writeFile(dir / "data.dat", "# z [m] v [m/s]\n0 0\n1 1\n2 4\n");
    test::writeFile(dir / "plot.gp", "set terminal png size 200,150\nset output 'plot.png'\n"
                                     "plot 'data.dat' using 1:2 with lines\n");
    const GnuplotRun r = runGnuplot(dir / "plot.gp");
    EXPECT_TRUE(r.ok) << r.message;
    ASSERT_EQ(r.images.size(), 1u);
    EXPECT_EQ(r.images[0], dir / "plot.png");
    EXPECT_TRUE(isPng(dir / "plot.png"));
}

TEST(Gnuplot, AFailingScriptIsNamedWithGnuplotsErrorAndStaleImagesAreNotReported)
{
    if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    const fs::path dir = test::testDir("caseTree");
    test::writeFile(dir / "old.png", "stale");
    fs::last_write_time(dir / "old.png", fs::file_time_type::clock::now() - std::chrono::hours(1));
    test::writeFile(dir / "bad.gp", "set terminal png\nset output 'old.png'\nplot 'noSuchData.dat' using 1:2\n");
    const GnuplotRun r = runGnuplot(dir / "bad.gp");
    EXPECT_FALSE(r.ok);
    EXPECT_TEXT(r.message, AllOf(HasSubstr("bad.gp"), HasSubstr("noSuchData.dat")));
    // gnuplot draws into a temporary, renamed only when it succeeds: the earlier image is left
    // as it was (it truncated it before), nothing is reported, no temporary is left
    EXPECT_TRUE(r.images.empty());
    std::ifstream old(dir / "old.png");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(old), {}), "stale");
    for (const auto& e : fs::directory_iterator(dir))
    {
        EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
    }
    // and a script that works replaces it
    test::writeFile(dir / "good.gp", "set terminal png\nset output 'old.png'\nplot x\n");
    const GnuplotRun g = runGnuplot(dir / "good.gp");
    ASSERT_TRUE(g.ok) << g.message;
    ASSERT_EQ(g.images.size(), 1u);
    EXPECT_TRUE(isPng(dir / "old.png"));
}

TEST(Gnuplot, AMissingScriptIsAnErrorNamingIt)
{
    const GnuplotRun r = runGnuplot(test::testDir("caseTree") / "none.gp");
    EXPECT_FALSE(r.ok);
    EXPECT_TEXT(r.message, HasSubstr("none.gp"));
}
