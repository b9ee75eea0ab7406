/*---------------------------------------------------------------------------*\
Description
    src/profiles against the case tree, in temporary cases under GF_TEST_TMP:
    PivField reads a hand-made .vti back (grid, flags), PivSeries times and
    its "no PIV output" error, ProfileSettings units and defaults, profile
    tables (nan bins, trimming), WindowedProfiles pooling, PivCalibration
    pairing (nan bins skipped, mismatched bins refused).
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/PivSetup.hpp"
#include "caseTree/VtkWriter.hpp"
#include "profiles/PivCalibration.hpp"
#include "profiles/PivSurfaceLayer.hpp"
#include "profiles/PivBaseTop.hpp"
#include "profiles/PivField.hpp"
#include "profiles/PivSeries.hpp"
#include "profiles/ProfileSettings.hpp"
#include "profiles/ProfileTables.hpp"
#include "profiles/WindowedProfiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>

using namespace gf;

namespace
{

fs::path freshCase(const std::string& name)
{
    const fs::path dir = fs::path(GF_TEST_TMP)/"profilesIo"/name;
    fs::remove_all(dir);
    fs::create_directories(dir/"dem");
    fs::create_directories(dir/"system");
    fs::create_directories(dir/"constant");
    return dir;
}

const char* geometry =
    "FoamFile { object chuteGeometry; }\n"
    "xLength 8.75e-3 [m]; yLow 0 [m]; yHigh 8.75e-3 [m]; baseTop 1.2 [mm];\n"
    "periodic yes; flowD43 8.754e-4 [m];\n";

std::string expectError(const std::function<void()>& f)
{
    try { f(); }
    catch (const Error& e) { return e.what(); }
    return "(no error)";
}

} // namespace


TEST(PivField, readsGridAndFlagsOfAVti)
{
    const fs::path dir = freshCase("vti");
    VtiImage img(3, 2, {1e-3, 2e-3}, {5e-4, 4e-4});
    img.addField("u", {1, 2, 3, 4, 5, 6});
    img.addField("w", {0, 0, 0, 1, 1, 1});
    img.addField("flag", {0, 1, 2, 0, 0, 0});
    img.write(dir/"000007.vti");
    PivField f = PivField::read(dir/"000007.vti");
    EXPECT_EQ(f.nx, 3);
    EXPECT_EQ(f.nz, 2);
    EXPECT_NEAR(f.x0, 1e-3, 1e-12);
    EXPECT_NEAR(f.z0, 2e-3, 1e-12);
    EXPECT_NEAR(f.dx, 5e-4, 1e-12);
    EXPECT_NEAR(f.dz, 4e-4, 1e-12);
    const auto s = f.validSamples();
    ASSERT_EQ(s.size(), 4u);                    // flags 1 and 2 left out
    EXPECT_DOUBLE_EQ(s[0].vx, 1);
    EXPECT_DOUBLE_EQ(s[1].vx, 4);
    EXPECT_NEAR(s[1].z, 2.4e-3, 1e-12);         // row j = 1 is higher
    EXPECT_NEAR(s[3].x, 2e-3, 1e-12);
}

// issue 17: a vector flagged valid with a NaN velocity is a damaged field: an error naming the file
// (profiles were rewritten without it silently); NaN with flag 2 (no data) is as pivFoam writes
TEST(PivField, nanFlaggedValidIsAnErrorNamingTheFile)
{
    const fs::path dir = freshCase("vtiNan");
    const float nan = std::nanf("");
    VtiImage noData(2, 2, {0, 0}, {1e-3, 1e-3});
    noData.addField("u", {1, nan, 3, 4});
    noData.addField("w", {0, nan, 0, 0});
    noData.addField("flag", {0, 2, 0, 0});
    noData.write(dir/"000001.vti");
    EXPECT_EQ(PivField::read(dir/"000001.vti").validSamples().size(), 3u);

    VtiImage damaged(2, 2, {0, 0}, {1e-3, 1e-3});
    damaged.addField("u", {1, 2, 3, 4});
    damaged.addField("w", {0, 0, nan, 0});
    damaged.addField("flag", {0, 0, 0, 0});
    damaged.write(dir/"000002.vti");
    EXPECT_EQ(expectError([&] { PivField::read(dir/"000002.vti"); }),
              "file: " + (dir/"000002.vti").string() + ": 1 of 4 vectors are flagged valid (0) but have a"
              " non-finite u or w, the first at i = 0, j = 1: a damaged field (rerun pivFoam -overwrite on"
              " its pair)");
}

TEST(PivSeries, timesFromTimesDatAndClearErrors)
{
    const fs::path dir = freshCase("series");
    CaseTree tree(dir);
    EXPECT_NE(expectError([&] { PivSeries::list(tree, "SV1", 1800); }).find("no PIV output for view SV1"),
              std::string::npos);
    fs::create_directories(dir/"piv"/"SV1");
    EXPECT_NE(expectError([&] { PivSeries::list(tree, "SV1", 1800); }).find("no NNNNNN.vti"),
              std::string::npos);
    VtiImage img(2, 2, {0, 0}, {1, 1});
    img.addField("u", {1, 1, 1, 1});
    img.write(dir/"piv"/"SV1"/"000010.vti");
    img.write(dir/"piv"/"SV1"/"000004.vti");
    atomicWriteText(dir/"piv"/"SV1"/"piv.pvd", "<VTKFile/>");
    PivSeries byRate = PivSeries::list(tree, "SV1", 200);
    ASSERT_EQ(byRate.items.size(), 2u);
    EXPECT_EQ(byRate.items[0].index, 4u);
    EXPECT_NEAR(byRate.items[1].time, 0.05, 1e-12);
    fs::create_directories(dir/"images"/"SV1");
    atomicWriteText(dir/"images"/"SV1"/"times.dat", "# index time [s]\n4 1.25\n10 1.5\n");
    PivSeries byFile = PivSeries::list(tree, "SV1", 200);
    EXPECT_TRUE(byFile.timesFromFile);
    EXPECT_NEAR(byFile.items[0].time, 1.25, 1e-12);
    atomicWriteText(dir/"images"/"SV1"/"times.dat", "# index time [s]\n4 1.25\n");
    EXPECT_NE(expectError([&] { PivSeries::list(tree, "SV1", 200); }).find("not listed"),
              std::string::npos);
}

TEST(ProfileSettings, unitsDefaultsAndSlices)
{
    const fs::path dir = freshCase("settings");
    atomicWriteText(dir/"dem"/"chuteGeometry", geometry);
    CaseTree tree(dir);
    ProfileSettings s = ProfileSettings::read(tree, "dem");
    EXPECT_NEAR(s.baseTop, 1.2e-3, 1e-15);
    EXPECT_NEAR(s.binHeight, 8.754e-4, 1e-15);
    EXPECT_NEAR(s.columnWidth, 23*8.754e-4, 1e-12);
    EXPECT_NEAR(s.regionWidth, 10*8.754e-4, 1e-12);
    EXPECT_NEAR(s.steadyState.tolerance, 0.05, 1e-15);
    EXPECT_NEAR(ProfileSettings::read(tree, "piv").steadyState.tolerance, 0.10, 1e-15);
    EXPECT_FALSE(s.steadyWindow.has_value());
    const auto sv2 = s.viewSlice("SV2");
    EXPECT_EQ(sv2.name, "demSV2");
    EXPECT_EQ(s.viewNames(), (std::vector<std::string>{"SV1", "SV2"}));   // no cameraProperties
    EXPECT_NEAR(sv2.yMin, 8.75e-3 - 2*8.754e-4, 1e-12);

    atomicWriteText(dir/"system"/"postProcessDict",
        "FoamFile { object postProcessDict; }\nbinHeight 0.5 [d43];\nsteadyWindow (1 4) [s];\n"
        "transient { columnWidth 20 [mm]; }\nsteadyState { tolerance 0.08; duration 3 [s]; }\n");
    atomicWriteText(dir/"constant"/"cameraProperties",
        "FoamFile { object cameraProperties; }\ndepthOfField 3 [d43];\n"
        "views { SV1 { wall yHigh; } }\npixelSize 0.04 [mm];\nframeRate 1.8 [kHz];\n");
    atomicWriteText(dir/"constant"/"pivCalibration", "FoamFile { object pivCalibration; }\ntemperatureFactor 1.3;\n");
    s = ProfileSettings::read(tree, "dem");
    EXPECT_NEAR(s.binHeight, 0.5*8.754e-4, 1e-15);
    ASSERT_TRUE(s.steadyWindow.has_value());
    EXPECT_DOUBLE_EQ(s.steadyWindow->second, 4.0);
    EXPECT_NEAR(s.columnWidth, 0.02, 1e-15);
    EXPECT_NEAR(s.steadyState.tolerance, 0.08, 1e-15);
    EXPECT_NEAR(s.steadyState.maximumDuration, 3.0, 1e-15);
    EXPECT_NEAR(s.pixelSize("SV1"), 4e-5, 1e-15);
    EXPECT_NEAR(s.frameRate("SV1"), 1800, 1e-9);
    ASSERT_TRUE(s.temperatureFactor.has_value());
    EXPECT_DOUBLE_EQ(*s.temperatureFactor, 1.3);
    EXPECT_EQ(s.viewNames(), std::vector<std::string>{"SV1"});   // the views of cameraProperties
    const auto sv1 = s.viewSlice("SV1");                  // wall moved to yHigh
    EXPECT_NEAR(sv1.yMax, 8.75e-3, 1e-15);
    EXPECT_NEAR(sv1.yMin, 8.75e-3 - 3*8.754e-4, 1e-12);

    atomicWriteText(dir/"system"/"postProcessDict", "FoamFile { object postProcessDict; }\nsteadyWindow all;\n");
    s = ProfileSettings::read(tree, "dem");
    ASSERT_TRUE(s.steadyWindow.has_value());
    EXPECT_TRUE(std::isinf(s.steadyWindow->first) && std::isinf(s.steadyWindow->second));

    atomicWriteText(dir/"system"/"postProcessDict", "FoamFile { object postProcessDict; }\nbinHeight 1 [s];\n");
    EXPECT_NE(expectError([&] { ProfileSettings::read(tree, "dem"); }).find("binHeight"), std::string::npos);
    // a bin far below a grain: 1e-12 [m] asked for 1e9 bins (std::bad_alloc), 1e-9 [d43] for a
    // negative count; now an error at the line of binHeight
    for (const char* tiny : {"1e-12 [m]", "1e-9 [d43]", "0.005 [d43]"})
    {
        atomicWriteText(dir/"system"/"postProcessDict",
                        std::string("FoamFile { object postProcessDict; }\nbinHeight ") + tiny + ";\n");
        const std::string e = expectError([&] { ProfileSettings::read(tree, "dem"); });
        EXPECT_NE(e.find("postProcessDict at line 2: binHeight"), std::string::npos) << e;
        EXPECT_NE(e.find("below 0.01 d43"), std::string::npos) << e;
    }
    atomicWriteText(dir/"system"/"postProcessDict", "FoamFile { object postProcessDict; }\nbinHeight 0.01 [d43];\n");
    EXPECT_NEAR(ProfileSettings::read(tree, "dem").binHeight, 0.01*8.754e-4, 1e-15);
}

TEST(ProfileTables, nanBinsStayNanAndEmptyTopIsTrimmed)
{
    HeightBins bins(1e-3, 1e-3, 5);
    ProfileAccumulator acc(bins);
    acc.addFrame();
    acc.add({0, 0, 1.5e-3, 2, 0, 0, 1});
    acc.add({0, 0, 1.5e-3, 4, 0, 0, 1});
    acc.add({0, 0, 3.5e-3, 1, 0, 0, 1});     // bin 2; bin 1 empty; bins 3, 4 empty
    const Profile p = acc.profile();
    DatTable t = ProfileTables::pivTable(p, 1e-3, 0.5, 1.5);
    ASSERT_EQ(t.rows(), 3u);
    EXPECT_TRUE(std::isnan(t.column("T")[1]));
    EXPECT_NEAR(t.column("u")[0], 1.5, 1e-12);                 // 3 px/frame * 0.5
    EXPECT_NEAR(t.column("TPx")[0], 0.5, 1e-12);               // var 1 / 2
    EXPECT_NEAR(t.column("T")[0], 0.5*0.25, 1e-12);
    EXPECT_NEAR(t.column("Tcorrected")[0], 1.5*0.125, 1e-12);
    EXPECT_NEAR(t.column("zD43")[2], 2.5, 1e-12);
    const fs::path dir = freshCase("tables");
    t.write(dir/"profiles.dat");
    DatTable back = DatTable::read(dir/"profiles.dat");
    EXPECT_TRUE(std::isnan(back.column("u")[1]));
    EXPECT_EQ(ProfileTables::column(back, "T"), 8);
}

TEST(WindowedProfiles, givenWindowPoolsOnlyItsFrames)
{
    HeightBins bins(0, 1, 1);
    WindowedProfiles w(bins, 2, SteadyWindowDetector::Options{}, std::make_pair(1.0, 2.0));
    for (int k = 0; k < 40; ++k)
    {
        const double t = 0.1*k;
        ProfileAccumulator a(bins);
        a.addFrame();
        a.add({0, 0, 0.5, t < 1.0 ? 100.0 : (k % 2 ? 1.0 : 3.0), 0, 0, 1});
        // flow height per subset; outside the window far off, so that it must not count
        const double h = t < 1.0 ? 100.0 : (k % 2 ? 2.0 : 4.0);
        w.addFrame(t, {a, a}, {t, 1, 0.1, 7.0}, {h, 0.5*h});
    }
    const auto r = w.finish();
    EXPECT_EQ(r.frames, 11);           // t = 1.0 ... 2.0
    const Profile p = r.profiles[0].profile();
    EXPECT_NEAR(p.meanX[0], (5*1.0 + 6*3.0)/11.0, 1e-12);
    ASSERT_EQ(r.flowHeight.size(), 2u);
    EXPECT_NEAR(r.flowHeight[0], (5*2.0 + 6*4.0)/11.0, 1e-12);
    EXPECT_NEAR(r.flowHeight[1], 0.5*(5*2.0 + 6*4.0)/11.0, 1e-12);
}

TEST(WindowedProfiles, allFramesIsReportedAsTheRecord)
{
    HeightBins bins(0, 1, 1);
    WindowedProfiles w(bins, 1, SteadyWindowDetector::Options{}, ProfileSettings::allFrames());
    for (int k = 0; k < 10; ++k)
    {
        ProfileAccumulator a(bins);
        a.addFrame();
        a.add({0, 0, 0.5, double(k), 0, 0, 1});
        w.addFrame(2.0 + 0.01*k, {a}, {0, 1, 0.1, 1});
    }
    const auto r = w.finish();
    EXPECT_EQ(r.frames, 10);
    EXPECT_NEAR(r.window.start, 2.0, 1e-12);
    EXPECT_NEAR(r.window.end, 2.10, 1e-12);      // last frame + one frame spacing
}

TEST(WindowedProfiles, detectedWindowExcludesTheRamp)
{
    HeightBins bins(0, 1, 1);
    WindowedProfiles w(bins, 1, SteadyWindowDetector::Options{});
    for (int k = 0; k < 300; ++k)
    {
        const double t = k/100.0;
        const double u = t < 1.0 ? 2*t : 2.0;
        ProfileAccumulator a(bins);
        a.addFrame();
        a.add({0, 0, 0.5, u, 0, 0, 1});
        // no per-subset flow heights: the steady sample's, rising with the ramp
        w.addFrame(t, {a}, {t, u, 0.1*u, t < 1.0 ? 10*t : 3.0});
    }
    const auto r = w.finish();
    EXPECT_NEAR(r.window.start, 1.0, 1e-9);
    EXPECT_NEAR(r.profiles[0].profile().meanX[0], 2.0, 1e-12);
    EXPECT_NEAR(r.profiles[0].profile().varX[0], 0.0, 1e-20);
    EXPECT_NEAR(r.flowHeight[0], 3.0, 1e-12);          // the ramp's heights do not count

    WindowedProfiles never(bins, 1, SteadyWindowDetector::Options{});
    for (int k = 0; k < 300; ++k)
    {
        const double t = k/100.0;
        ProfileAccumulator a(bins);
        never.addFrame(t, {a}, {t, 1 + t, 0.1*(1 + t), 1});
    }
    EXPECT_NE(expectError([&] { never.finish(); }).find("no steady window"), std::string::npos);
}

TEST(PivCalibration, pairsSkipNanAndRefuseMismatchedBins)
{
    const fs::path dir = freshCase("calibration");
    auto table = [](double binHeight, double offset, const std::vector<std::string>& names,
                    const std::vector<std::vector<double>>& rows)
    {
        std::vector<DatColumn> c;
        for (const auto& n : names) c.push_back({n, ""});
        DatTable t(c);
        t.addComment("binHeight " + std::to_string(binHeight) + " [m]");
        for (auto row : rows) { row[0] += offset; t.addRow(row); }
        return t;
    };
    const std::vector<std::string> demNames{"z", "zD43", "vx", "T2D", "solidFraction"};
    const std::vector<std::string> pivNames{"z", "zD43", "u", "T"};
    table(1, 0, demNames, {{0.5, 0.5, 1, 2, 0.5}, {1.5, 1.5, 2, 4, 0.5}, {2.5, 2.5, 3, NAN, 0.5},
                           {3.5, 3.5, 4, 8, 0.01}}).write(dir/"dem.dat");
    table(1, 0, pivNames, {{0.5, 0.5, 1, 1}, {1.5, 1.5, 2, 2}, {2.5, 2.5, 3, 3}, {3.5, 3.5, 4, 4},
                           {4.5, 4.5, 5, 5}}).write(dir/"piv.dat");
    PivCalibration c;
    EXPECT_EQ(c.addTables(0, "SV1", dir/"dem.dat", dir/"piv.dat"), 2);
    EXPECT_EQ(c.skippedBins, 3);       // nan T2D, solid fraction 0.01, no DEM bin at 4.5
    c.fit();
    EXPECT_NEAR(c.temperature.slope, 2.0, 1e-12);
    EXPECT_NEAR(c.velocity.slope, 1.0, 1e-12);

    table(2, 0, pivNames, {{1, 0.5, 1, 1}}).write(dir/"piv2.dat");
    EXPECT_NE(expectError([&] { c.addTables(0, "SV1", dir/"dem.dat", dir/"piv2.dat"); })
              .find("mismatched bin heights"), std::string::npos);
    table(1, 0.3, pivNames, {{0.5, 0.5, 1, 1}}).write(dir/"piv3.dat");
    EXPECT_NE(expectError([&] { c.addTables(0, "SV1", dir/"dem.dat", dir/"piv3.dat"); })
              .find("does not line up"), std::string::npos);
    EXPECT_NE(expectError([&] { PivCalibration().addCase(dir); }).find("no granularProfiles output"),
              std::string::npos);
    const std::string text = c.dictionaryText();
    const Dictionary d = Dictionary::parse(text, "pivCalibration");
    EXPECT_NEAR(d.lookup<double>("temperatureFactor"), 2.0, 1e-9);
    EXPECT_EQ(d.lookup<int>("points"), 2);
}

TEST(PivSurfaceLayer, halfTheLargestWindowBelowPivsFreeSurfaceOrBeyondItsQuarterRule)
{
    // 40 um pixels, windows 140/70/22/10 px: the top 70 px = 2.8 mm below the free surface
    // (baseTop 1 mm, flowHeight 13 mm: z = 14 mm), and |u| > 35 px per frame
    const PivSurfaceLayer l = PivSurfaceLayer::of(1e-3, 13e-3, 40e-6, {140, 70, 22, 10});
    EXPECT_EQ(l.largestWindow, 140);
    EXPECT_NEAR(l.from, 14e-3 - 2.8e-3, 1e-12);
    EXPECT_NEAR(l.quarterLimit(), 35.0, 1e-12);
    EXPECT_FALSE(l.contains(11.1e-3, 20.0));
    EXPECT_TRUE(l.contains(11.3e-3, 20.0));
    EXPECT_TRUE(l.contains(5e-3, -36.0));          // the quarter rule, either direction
    EXPECT_FALSE(l.contains(5e-3, NAN));
    // an unknown free surface: the quarter rule alone
    const PivSurfaceLayer q = PivSurfaceLayer::of(1e-3, NAN, 40e-6, {88, 44});
    EXPECT_FALSE(q.contains(1.0, 21.0));
    EXPECT_TRUE(q.contains(0.0, 23.0));
    EXPECT_NE(l.comment().find("140 px"), std::string::npos) << l.comment();
    EXPECT_NE(q.comment().find("the quarter rule alone"), std::string::npos) << q.comment();
    EXPECT_NE(expectError([] { PivSurfaceLayer::of(0, 1, 40e-6, {}); }).find("window sequence"),
              std::string::npos);
}

TEST(ProfileTables, pivSurfaceLayerIsFlaggedAndHasNoCorrectedTemperature)
{
    HeightBins bins(1e-3, 1e-3, 4);
    ProfileAccumulator acc(bins);
    acc.addFrame();
    for (double z : {1.5e-3, 2.5e-3, 3.5e-3, 4.5e-3})
    {
        acc.add({0, 0, z, 2, 0, 0, 1});
        acc.add({0, 0, z, 4, 0, 0, 1});
    }
    const Profile p = acc.profile();
    // free surface 3.4 mm above baseTop 1 mm, largest window 20 px of 0.1 mm: from 3.4 mm
    // (bins 3.5 and 4.5 mm); the 3 px per frame are within its quarter rule (5 px)
    const PivSurfaceLayer layer = PivSurfaceLayer::of(1e-3, 3.4e-3, 1e-4, {20, 10});
    const DatTable t = ProfileTables::pivTable(p, 1e-3, 0.5, 1.5, layer);
    ASSERT_EQ(t.rows(), 4u);
    const auto flag = t.column("surfaceLayer"), corrected = t.column("Tcorrected");
    EXPECT_EQ(flag, (std::vector<double>{0, 0, 1, 1}));
    EXPECT_NEAR(corrected[1], 1.5*t.column("T")[1], 1e-15);
    EXPECT_TRUE(std::isnan(corrected[2]));
    EXPECT_TRUE(std::isnan(corrected[3]));
    EXPECT_EQ(ProfileTables::column(t, "Tcorrected"), 14);   // the plots' column stays
    EXPECT_FALSE(ProfileTables::pivTable(p, 1e-3, 0.5, 1.5).hasColumn("surfaceLayer"));
}

TEST(PivCalibration, pivsSurfaceLayerIsLeftOutUnlessKept)
{
    const fs::path dir = freshCase("calibrationSurface");
    auto table = [](const std::vector<std::string>& names, const std::vector<std::vector<double>>& rows)
    {
        std::vector<DatColumn> c;
        for (const auto& n : names) c.push_back({n, ""});
        DatTable t(c);
        t.addComment("binHeight 1 [m]");
        for (const auto& row : rows) t.addRow(row);
        return t;
    };
    table({"z", "zD43", "vx", "T2D", "solidFraction"},
          {{0.5, 0.5, 1, 2, 0.5}, {1.5, 1.5, 2, 4, 0.5}, {2.5, 2.5, 3, 6, 0.5}}).write(dir/"dem.dat");
    // the top bin PIV's surface layer, with an inflated T (k would fall to 1.3 with it)
    table({"z", "zD43", "u", "T", "surfaceLayer"},
          {{0.5, 0.5, 1, 1, 0}, {1.5, 1.5, 2, 2, 0}, {2.5, 2.5, 3, 6, 1}}).write(dir/"piv.dat");
    PivCalibration c;
    EXPECT_EQ(c.addTables(0, "SV1", dir/"dem.dat", dir/"piv.dat"), 2);
    EXPECT_EQ(c.surfaceBins, 1);
    EXPECT_EQ(c.skippedBins, 0);
    c.fit();
    EXPECT_NEAR(c.temperature.slope, 2.0, 1e-12);
    const Dictionary d = Dictionary::parse(c.dictionaryText(), "pivCalibration");
    EXPECT_EQ(d.lookup<int>("surfaceBins"), 1);
    EXPECT_EQ(d.lookup<std::string>("surfaceLayer"), "leftOut");

    PivCalibration kept;
    kept.keepSurfaceLayer = true;
    EXPECT_EQ(kept.addTables(0, "SV1", dir/"dem.dat", dir/"piv.dat"), 3);
    EXPECT_EQ(kept.surfaceBins, 0);
    kept.fit();
    EXPECT_LT(kept.temperature.slope, 1.5);
}

TEST(ProfileTables, plotScriptsUseTheRightColumns)
{
    // z zD43 samples vx ...: vx is column 4, zD43 column 2; T2D column 10
    const std::string dem = ProfileTables::demPlot({"../dem/profiles.dat"}, {"dem"}, "p.png");
    EXPECT_NE(dem.find("'../dem/profiles.dat' using 4:2"), std::string::npos) << dem;
    EXPECT_NE(dem.find("using 10:2"), std::string::npos);
    EXPECT_NE(dem.find("set output 'p.png'"), std::string::npos);
    // PIV: u column 4, T column 8, Tcorrected column 14
    const std::string piv = ProfileTables::pivPlot("profiles.dat", "../demSV1/profiles.dat", true,
                                                   "p.png", "SV1");
    EXPECT_NE(piv.find("'profiles.dat' using 4:2"), std::string::npos) << piv;
    EXPECT_NE(piv.find("'profiles.dat' using 8:2"), std::string::npos);
    EXPECT_NE(piv.find("'profiles.dat' using 14:2"), std::string::npos);
    EXPECT_NE(piv.find("'../demSV1/profiles.dat' using 10:2"), std::string::npos);
    const std::string map = ProfileTables::transientPlot("transient.dat", "t.png", "title");
    EXPECT_NE(map.find("set logscale cb"), std::string::npos);
    EXPECT_NE(map.find("using 1:3:($6 > 0 ? $6 : 1/0)"), std::string::npos);
}

TEST(ProfileTables, surfaceVelocityIsTheWeightedMeanOfTheTopBinsBelowTheFlowHeight)
{
    HeightBins bins(1e-3, 1e-3, 6);                    // centres 0.5 ... 5.5 mm above baseTop
    ProfileAccumulator acc(bins);
    acc.addFrame();
    const double velocity[] = {0.1, 0.2, 0.3, 0.4, 0.5, 9.0};
    for (int i = 0; i < 6; ++i)
    {
        acc.add({0, 0, bins.centre(i), velocity[i], 0, 0, 1.0 + i});   // weight 1 + i
    }
    const Profile p = acc.profile();
    // flow height 4.6 mm: the bins centred at 3.5 and 4.5 mm (2.6 <= centre < 4.6)
    EXPECT_NEAR(ProfileTables::surfaceVelocity(p, 4.6e-3), (4*0.4 + 5*0.5)/9.0, 1e-12);
    // exactly on a centre: that bin is above the surface, the two below count
    EXPECT_NEAR(ProfileTables::surfaceVelocity(p, 4.5e-3), (3*0.3 + 4*0.4)/7.0, 1e-12);
    EXPECT_TRUE(std::isnan(ProfileTables::surfaceVelocity(p, 0.4e-3)));      // no bin below
    EXPECT_TRUE(std::isnan(ProfileTables::surfaceVelocity(p, NAN)));

    ProfileAccumulator gap(bins);                      // an empty (nan) bin is skipped, not 0
    gap.addFrame();
    gap.add({0, 0, bins.centre(3), 0.4, 0, 0, 1});
    EXPECT_NEAR(ProfileTables::surfaceVelocity(gap.profile(), 5.0e-3), 0.4, 1e-12);
}

TEST(WindowedProfiles, oneFlowHeightPerSubsetOrNone)
{
    HeightBins bins(0, 1, 1);
    WindowedProfiles wrong(bins, 2, SteadyWindowDetector::Options{});
    ProfileAccumulator a(bins);
    EXPECT_NE(expectError([&] { wrong.addFrame(0, {a, a}, {0, 1, 0.1, 1}, {1.0}); })
              .find("flow heights"), std::string::npos);
}

TEST(PivCalibration, varianceFitWhenBothTablesHaveVariances)
{
    const fs::path dir = freshCase("calibrationVariance");
    DatTable dem({{"z", "m"}, {"zD43", ""}, {"vx", "m/s"}, {"varX", "m^2/s^2"}, {"T2D", "m^2/s^2"},
                  {"solidFraction", ""}});
    DatTable piv({{"z", "m"}, {"zD43", ""}, {"u", "m/s"}, {"varU", "m^2/s^2"}, {"T", "m^2/s^2"}});
    for (DatTable* t : {&dem, &piv}) t->addComment("binHeight 1 [m]");
    for (int i = 0; i < 4; ++i)
    {
        const double z = i + 0.5;
        dem.addRow({z, z, 1.0 + i, 3.0*(1 + i), 2.0*(1 + i), 0.5});
        piv.addRow({z, z, 1.0 + i, i == 2 ? NAN : 1.0 + i, 1.0 + i});    // one nan variance
    }
    dem.write(dir/"dem.dat");
    piv.write(dir/"piv.dat");
    PivCalibration c;
    c.resamples = 200;
    EXPECT_EQ(c.addTables(0, "SV1", dir/"dem.dat", dir/"piv.dat"), 4);   // nan variance: kept
    c.fit();
    EXPECT_NEAR(c.temperature.slope, 2.0, 1e-12);
    EXPECT_NEAR(c.variance.slope, 3.0, 1e-12);
    EXPECT_EQ(c.variance.points, 3u);
    const Dictionary d = Dictionary::parse(c.dictionaryText(), "pivCalibration");
    EXPECT_NEAR(d.lookup<double>("varianceFactor"), 3.0, 1e-9);
    const DatTable pairs = c.pairTable();
    EXPECT_NEAR(pairs.column("varXDEM")[0], 3.0, 1e-12);
    EXPECT_TRUE(std::isnan(pairs.column("varUPIV")[2]));

    // tables without variance columns: no variance fit, no entry
    DatTable demOnly({{"z", "m"}, {"zD43", ""}, {"vx", "m/s"}, {"T2D", "m^2/s^2"},
                      {"solidFraction", ""}});
    demOnly.addComment("binHeight 1 [m]");
    for (int i = 0; i < 3; ++i) demOnly.addRow({i + 0.5, i + 0.5, 1.0 + i, 2.0 + i, 0.5});
    demOnly.write(dir/"demOnly.dat");
    PivCalibration plain;
    plain.resamples = 50;
    plain.addTables(0, "SV1", dir/"demOnly.dat", dir/"piv.dat");
    plain.fit();
    EXPECT_TRUE(std::isnan(plain.variance.slope));
    EXPECT_EQ(plain.dictionaryText().find("varianceFactor"), std::string::npos);
}

TEST(PivSetup, roundTripAndWhatDiffersFromACalibration)
{
    // what pivFoam writes beside the fields, read back as calibratePIV and granularProfiles do
    const PivSetup sv1{4e-5, 8.754e-4, 1.0/1800.0, {64, 32, 16}};
    const fs::path dir = freshCase("pivSetup");
    atomicWriteText(dir/"pivSetup", sv1.dictionaryText());
    const PivSetup back = PivSetup::read((dir/"pivSetup").string());
    EXPECT_DOUBLE_EQ(back.pixelSize, 4e-5);
    EXPECT_NEAR(back.pairInterval, 1.0/1800.0, 1e-12);   // 10 digits written
    EXPECT_EQ(back.windowSizes, (std::vector<int>{64, 32, 16}));
    EXPECT_NEAR(back.pixelsPerD43(), 21.885, 1e-3);
    EXPECT_TRUE(sv1.mismatches(back, "a", "b").empty());

    // within 2 %: the same; beyond: one line each, naming both values
    PivSetup near = sv1;
    near.pixelSize *= 1.015;
    EXPECT_TRUE(sv1.mismatches(near, "a", "b").empty());
    PivSetup other{5e-5, 8.754e-4, 1.0/600.0, {88, 44, 22}};
    const auto m = sv1.mismatches(other, "the calibration", "view SV1");
    ASSERT_EQ(m.size(), 3u);
    EXPECT_NE(m[0].find("21.88 px per d43 in the calibration, 17.51 in view SV1"), std::string::npos) << m[0];
    EXPECT_NE(m[1].find("0.0005556 s in the calibration, 0.001667 s in view SV1"), std::string::npos) << m[1];
    EXPECT_NE(m[2].find("windows (64 32 16) px in the calibration, (88 44 22) px in view SV1"),
              std::string::npos) << m[2];
    // an unknown d43 is not compared
    PivSetup noD43 = other;
    noD43.d43 = 0.0;
    EXPECT_EQ(sv1.mismatches(noD43, "a", "b").size(), 2u);

    // the calibration's `setup`, as calibratePIV writes it, reaches granularProfiles' settings
    const fs::path c = freshCase("pivSetupCase");
    atomicWriteText(c/"system/postProcessDict", "FoamFile { object postProcessDict; }\nd43 0.8754 [mm];\nbaseTop 0 [m];\n");
    atomicWriteText(c/"constant/pivCalibration", "FoamFile { object pivCalibration; }\ntemperatureFactor 1.4;\n"
              "setup\n{\n" + sv1.entriesText(4) + "}\n");
    const ProfileSettings s = ProfileSettings::read(CaseTree(c), "piv");
    ASSERT_TRUE(s.calibrationSetup.has_value());
    EXPECT_EQ(s.calibrationSetup->windowSizes, sv1.windowSizes);
    EXPECT_NE(expectError([] { PivSetup::fromDict(Dictionary::parse("pixelSize 0 [m]; pairInterval 1 [s];"
                                                                    " windowSizes (32);", "x")); })
              .find("pixelSize > 0"), std::string::npos);
}


// issue 19: baseTop auto. Rows of vectors 0.2 mm apart from z = 0.1 mm; a static band (noise
// ±0.01 px/frame) up to 1 mm, then u = 0.05 (z - 0.9 mm)/0.1 mm px/frame: the threshold 0.025
// px/frame is crossed at 0.95 mm, linearly between the rows at 0.9 and 1.1 mm; half a window
// above it is the base; rows without a valid vector (masked) are skipped
TEST(PivBaseTop, TheStaticBandEndsWhereTheMeanCrossesThePivErrorFloor)
{
    const fs::path dir = freshCase("baseTop");
    std::vector<fs::path> paths;
    const int nx = 4, nz = 12;
    for (int t = 0; t < 5; ++t)
    {
        std::vector<float> u, w(nx*nz, 0.0f), flag;
        for (int j = 0; j < nz; ++j)
        {
            const double z = 1e-4 + j*2e-4;
            for (int i = 0; i < nx; ++i)
            {
                const double noise = 0.01*(((i + j + t) % 2) ? 1 : -1);
                u.push_back(float(z < 1e-3 ? noise : 0.05*(z - 0.9e-3)/1e-4));
                flag.push_back(j == 2 ? 2.0f : 0.0f);    // a masked row inside the band
            }
        }
        VtiImage img(nx, nz, {0.0, 1e-4}, {2e-4, 2e-4});
        img.addField("u", u);
        img.addField("w", w);
        img.addField("flag", flag);
        char name[16];
        std::snprintf(name, sizeof(name), "%06d.vti", t);
        img.write(dir/name);
        paths.push_back(dir/name);
    }
    // rows at 0.9 mm (u 0, static: z < 1 mm) and 1.1 mm (u 0.1): 0.025 is crossed a quarter of the way
    const PivBaseTop b = pivBaseTop(paths, 0.025, 1e-4);
    EXPECT_NEAR(b.crossing, 0.9e-3 + 0.25*2e-4, 1e-9);
    EXPECT_NEAR(b.z, b.crossing + 1e-4, 1e-12);
    EXPECT_EQ(b.fields, 5u);
    EXPECT_EQ(b.rowZ.size(), std::size_t(nz - 1));   // the masked row left out
    // nothing moves: an error naming the first field
    const std::string none = expectError([&] { pivBaseTop(paths, 100.0); });
    EXPECT_NE(none.find("nothing flows"), std::string::npos) << none;
    EXPECT_NE(none.find("000000.vti"), std::string::npos) << none;
    // everything moves: no static band
    VtiImage sliding(nx, nz, {0.0, 1e-4}, {2e-4, 2e-4});
    sliding.addField("u", std::vector<float>(nx*nz, 0.5f));
    sliding.addField("w", std::vector<float>(nx*nz, 0.0f));
    sliding.addField("flag", std::vector<float>(nx*nz, 0.0f));
    sliding.write(dir/"sliding.vti");
    const std::string moving = expectError([&] { pivBaseTop({dir/"sliding.vti"}, 0.025); });
    EXPECT_NE(moving.find("no static band"), std::string::npos) << moving;
}


// a DEM record's top bins come and go: a map whose scan lines hold nan must still draw (gnuplot
// skipped them as missing data and stopped: "Unexpected line of data in matrix encountered",
// on every DEM -transient map of chuteFixed38; this grid of 450 times fails so too without the mend)
TEST(ProfileTables, aTransientMapWithEmptyBinsDraws)
{
    if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
    const fs::path dir = freshCase("transientMap");
    std::ofstream dat(dir/"transient.dat");
    dat << "# t [s] z [m] zD43 [] u [m/s] w [m/s] T [m^2/s^2] columnSamples [] regionSamples []\n";
    dat << std::setprecision(8);
    for (int t = 0; t < 450; ++t)
    {
        for (int b = 0; b < 22; ++b)
        {
            // as a DEM record at 1800 Hz: empty bins above 18-21 d43, their number changing,
            // and T = 0 where one grain is in a bin
            const int top = 18 + (t*7 % 11) % 4;
            const bool empty = b > top;
            dat << 1.0 + t/1800.0 << " " << 1e-3*(b + 0.5) << " " << b + 0.5 << " ";
            if (empty) dat << "nan nan nan 0 0\n";
            else dat << 0.05*(b + 1) << " 0.001 " << (b == top ? 0.0 : 0.001) << " 5 5\n";
        }
        dat << "\n";
    }
    dat.close();
    std::ofstream(dir/"transient.gp") << ProfileTables::transientPlot("transient.dat", "transient.png", "map");
    const std::string run = "cd '" + dir.string() + "' && gnuplot transient.gp > gnuplot.log 2>&1";
    EXPECT_EQ(std::system(run.c_str()), 0) << std::ifstream(dir/"gnuplot.log").rdbuf();
    EXPECT_TRUE(fs::exists(dir/"transient.png"));
}


// the row of vectors at the image's edge may read above the floor (0.027 px/frame on a blind lab
// footage, the rows above it 0.022): the band starts at the lowest static row; two moving rows at
// the bottom are no static band
TEST(PivBaseTop, TheEdgeRowMayReadAboveTheFloor)
{
    const fs::path dir = freshCase("baseTopEdge");
    auto write = [&](const std::string& name, double row0, double row1)
    {
        const int nx = 3, nz = 8;
        std::vector<float> u, w(nx*nz, 0.0f), flag(nx*nz, 0.0f);
        for (int j = 0; j < nz; ++j)
            for (int i = 0; i < nx; ++i)
                u.push_back(float(j == 0 ? row0 : j == 1 ? row1 : j < 4 ? 0.01 : 0.2*(j - 3)));
        VtiImage img(nx, nz, {0.0, 1e-4}, {2e-4, 2e-4});
        img.addField("u", u);
        img.addField("w", w);
        img.addField("flag", flag);
        img.write(dir/name);
        return dir/name;
    };
    // rows 2-3 static at 0.01, row 4 at 0.2: the crossing of 0.025 lies 0.075 of the way from row 3
    const PivBaseTop b = pivBaseTop({write("edge.vti", 0.03, 0.01)}, 0.025);
    EXPECT_NEAR(b.crossing, 1e-4 + 3*2e-4 + (0.015/0.19)*2e-4, 1e-9);
    EXPECT_NEAR(pivBaseTop({write("plain.vti", 0.01, 0.01)}, 0.025).crossing, b.crossing, 1e-12);
    const std::string moving = expectError([&] { pivBaseTop({write("moving.vti", 0.03, 0.04)}, 0.025); });
    EXPECT_NE(moving.find("no static band"), std::string::npos) << moving;
}
