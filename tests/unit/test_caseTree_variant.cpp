/*---------------------------------------------------------------------------*\
Description
    Unit tests of gf::CaseVariant (src/caseTree/CaseVariant.hpp): a variant
    holds the source's inputs (not its logs, hidden files or what it leaves
    out), links, the changes with the file's comments kept, its record; it
    is kept while up to date, made again when the source or the changes
    differ; a bad change names the source's file and line and writes
    nothing; a folder that is not a variant is never touched. Files under
    GF_TEST_TMP/caseTree/<test>.

Usage
    build/tests/test_caseTree_variant
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/CaseVariant.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace gf::test;

namespace
{

const char* pivDict = R"(FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }
// the paper's best configuration
windowSizes     (4 2 1 0.5) [d43];  // first window 4 d43, halving
overlap         0.5;
)";

//- A source case: dictionaries, a log, a lock, a calibration, footage
fs::path makeSource(const fs::path& dir)
{
    const fs::path source = dir / "source";
    writeFile(source / "system" / "pivDict", pivDict);
    writeFile(source / "constant" / "cameraProperties", "pixelSize 4e-05 [m];\n");
    writeFile(source / "constant" / "pivCalibration", "temperatureFactor 2.9;\n");
    writeFile(source / "Allrun", "#!/bin/sh\n");
    writeFile(source / "log.pivFoam", "a log\n");
    writeFile(source / ".pivFoam.lock", "pid 1\n");
    writeFile(source / "images" / "SV1" / "img_000000.png", "png");
    writeFile(source / "piv" / "SV1" / "000000.vti", "vti");
    return source;
}

gf::CaseVariant windows(const fs::path& source, const std::string& value = "(4 2 1) [d43]")
{
    return gf::CaseVariant(source, {{"system/pivDict/windowSizes", value}}, {"images"},
                           {"constant/pivCalibration"});
}

// Two changes of one file land both, each in its place
TEST(CaseVariant, twoChangesOfOneFileLandBoth)
{
    const fs::path dir = testDir("caseTree");
    const fs::path source = makeSource(dir), variant = dir / "two";
    const gf::CaseVariant v(source, {{"system/pivDict/windowSizes", "(4 2) [d43]"},
                                     {"system/pivDict/overlap", "0.75"}});
    ASSERT_EQ(v.make(variant), gf::CaseVariant::State::made);
    const gf::Dictionary d = gf::Dictionary::read((variant / "system" / "pivDict").string());
    EXPECT_EQ(d.lookupEntry("windowSizes").valueText(), "(4 2) [d43]");
    EXPECT_EQ(d.lookup<double>("overlap"), 0.75);
    EXPECT_NE(gf::readTextFile(variant / "system" / "pivDict").find("// the paper's best configuration"),
              std::string::npos);
}

} // namespace


TEST(CaseVariant, holdsTheInputsTheLinksAndTheChangesWithTheFilesComments)
{
    const fs::path dir = testDir("caseTree");
    const fs::path source = makeSource(dir), variant = dir / "w421";
    EXPECT_EQ(windows(source).make(variant), gf::CaseVariant::State::made);

    const std::string text = gf::readTextFile(variant / "system" / "pivDict");
    EXPECT_NE(text.find("windowSizes     (4 2 1) [d43];  // first window 4 d43, halving"),
              std::string::npos) << text;
    EXPECT_NE(text.find("// the paper's best configuration"), std::string::npos);
    EXPECT_EQ(gf::readTextFile(variant / "constant" / "cameraProperties"), "pixelSize 4e-05 [m];\n");
    EXPECT_TRUE(fs::exists(variant / "Allrun"));
    // not the logs, the locks, what it leaves out, nor what it does not link
    EXPECT_FALSE(fs::exists(variant / "log.pivFoam"));
    EXPECT_FALSE(fs::exists(variant / ".pivFoam.lock"));
    EXPECT_FALSE(fs::exists(variant / "constant" / "pivCalibration"));
    EXPECT_FALSE(fs::exists(variant / "piv"));
    EXPECT_TRUE(fs::is_symlink(variant / "images"));
    EXPECT_TRUE(fs::exists(variant / "images" / "SV1" / "img_000000.png"));
    EXPECT_FALSE(fs::exists(dir / "w421.tmp"));
    const std::string record = gf::readTextFile(variant / "variantOf");
    EXPECT_NE(record.find("\"system/pivDict/windowSizes\" (4 2 1) [d43];"), std::string::npos) << record;
    EXPECT_NE(record.find("==> system/pivDict ("), std::string::npos);
    EXPECT_EQ(record.find("pivCalibration ("), std::string::npos);   // left out of the record too
}


TEST(CaseVariant, isKeptWhileUpToDateAndMadeAgainWhenTheSourceOrTheChangesDiffer)
{
    const fs::path dir = testDir("caseTree");
    const fs::path source = makeSource(dir), variant = dir / "w421";
    ASSERT_EQ(windows(source).make(variant), gf::CaseVariant::State::made);
    writeFile(variant / "log.pivFoam.SV1", "its run\n");

    // the same: kept with its outputs (a study resumes); a calibration written into the
    // source (left out) or a new log there do not count
    writeFile(source / "constant" / "pivCalibration", "temperatureFactor 3.1;\n");
    writeFile(source / "log.renderSideViews", "another log\n");
    EXPECT_EQ(windows(source).make(variant), gf::CaseVariant::State::upToDate);
    EXPECT_TRUE(fs::exists(variant / "log.pivFoam.SV1"));

    // an input of the source edited: made again, its stale outputs gone
    writeFile(source / "constant" / "cameraProperties", "pixelSize 2e-05 [m];\n");
    EXPECT_EQ(windows(source).make(variant), gf::CaseVariant::State::madeAgain);
    EXPECT_FALSE(fs::exists(variant / "log.pivFoam.SV1"));
    EXPECT_EQ(gf::readTextFile(variant / "constant" / "cameraProperties"), "pixelSize 2e-05 [m];\n");

    // other changes: made again with them
    EXPECT_EQ(windows(source, "(4 2) [d43]").make(variant), gf::CaseVariant::State::madeAgain);
    EXPECT_NE(gf::readTextFile(variant / "system" / "pivDict").find("(4 2) [d43];"), std::string::npos);
    EXPECT_TRUE(fs::exists(source / "images" / "SV1" / "img_000000.png"));   // links, not targets
}


TEST(CaseVariant, aBadChangeNamesTheSourcesFileAndWritesNothing)
{
    const fs::path dir = testDir("caseTree");
    const fs::path source = makeSource(dir), variant = dir / "w421";
    ASSERT_EQ(windows(source).make(variant), gf::CaseVariant::State::made);
    const std::string before = gf::readTextFile(variant / "variantOf");

    // a value that breaks the file: its line, in the source
    expectErrorMatching([&] { windows(source, "(4 2 1").make(variant); },
                        "source/system/pivDict at line 3: .*windowSizes");
    expectErrorMatching([&] { gf::CaseVariant(source, {{"system/noDict/x", "1"}}).make(dir / "x"); },
                        "source/system/noDict: no dictionary system/noDict for the change of 'x'");
    expectErrorMatching([&] { gf::CaseVariant(source, {{"pivDict", "1"}}).make(dir / "x"); },
                        "'pivDict' is not a dictionary path");
    expectErrorMatching([&] { gf::CaseVariant(source, {}, {"dem"}).make(dir / "x"); },
                        "has no dem to link");
    expectErrorMatching([&] { gf::CaseVariant(dir / "nowhere", {}).make(dir / "x"); },
                        "no source case .*nowhere");
    // not the source itself, nor inside what it copies
    expectErrorMatching([&] { windows(source).make(source); }, "is the source case itself");
    expectErrorMatching([&] { windows(source).make(source / "system" / "x"); },
                        "is inside the source's system/, which it copies");
    EXPECT_FALSE(fs::exists(source / "system" / "x.tmp"));
    EXPECT_FALSE(fs::exists(dir / "x"));
    EXPECT_FALSE(fs::exists(dir / "x.tmp"));
    EXPECT_FALSE(fs::exists(dir / "w421.tmp"));
    EXPECT_EQ(gf::readTextFile(variant / "variantOf"), before);   // the variant as it was

    // a folder that is not a variant is not touched
    writeFile(dir / "mine" / "notes.txt", "keep\n");
    expectErrorMatching([&] { windows(source).make(dir / "mine"); },
                        "mine exists and is not a variant of a case \\(no variantOf\\)");
    EXPECT_EQ(gf::readTextFile(dir / "mine" / "notes.txt"), "keep\n");
}
