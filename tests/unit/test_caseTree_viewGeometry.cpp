/*---------------------------------------------------------------------------*\
Description
    Unit tests of caseTree/ViewGeometry: the one precedence for a view's
    pixel size, frame rate, origin, wall, depth of field and d43 (viewInfo,
    then cameraProperties views/<view>, then its top level; d43 from the
    stage's override, dem/chuteGeometry, viewInfo, cameraProperties), [d43]
    values in the resolved d43, and errors naming the file and keyword.
\*---------------------------------------------------------------------------*/
#include "caseTree/ViewGeometry.hpp"

#include "caseDict/Error.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

using namespace gf;

namespace
{

const char* header = "FoamFile { format ascii; class dictionary; object x; }\n";

void write(const fs::path& file, const std::string& body)
{
    test::writeFile(file, std::string(header) + body);
}

} // namespace


TEST(ViewGeometry, PerViewCameraValuesOverrideTheTopLevel)
{
    const fs::path dir = test::testDir("caseTree");
    write(dir / "constant/cameraProperties",
          "pixelSize 4e-5 [m];\nframeRate 600 [Hz];\nd43 1 [mm];\n"
          "views\n{\n    SV1 { wall yLow; pixelSize 5e-5 [m]; }\n    SV2 { wall yHigh; frameRate 300 [Hz]; }\n}\n");
    const CaseTree tree(dir);
    const ViewGeometry sv1 = ViewGeometry::resolve(tree, "SV1");
    const ViewGeometry sv2 = ViewGeometry::resolve(tree, "SV2");
    EXPECT_DOUBLE_EQ(sv1.pixelSize, 5e-5);
    EXPECT_DOUBLE_EQ(sv1.frameRate, 600.0);
    EXPECT_DOUBLE_EQ(sv2.pixelSize, 4e-5);
    EXPECT_DOUBLE_EQ(sv2.frameRate, 300.0);
    EXPECT_DOUBLE_EQ(sv1.velocityScale(), 5e-5*600.0);
    EXPECT_EQ(sv1.wall, "yLow");
    EXPECT_EQ(sv2.wall, "yHigh");
    EXPECT_EQ(sv1.pixelSizeFrom.line, 7);
    EXPECT_EQ(sv1.frameRateFrom.line, 3);
    EXPECT_DOUBLE_EQ(sv1.d43, 1e-3);
    // a view cameraProperties does not list takes the top level
    const ViewGeometry other = ViewGeometry::resolve(tree, "SV3");
    EXPECT_DOUBLE_EQ(other.pixelSize, 4e-5);
    EXPECT_TRUE(other.wall.empty());
}


TEST(ViewGeometry, ViewInfoComesFirstAndD43UnitsUseTheResolvedD43)
{
    const fs::path dir = test::testDir("caseTree");
    write(dir / "constant/cameraProperties",
          "pixelSize 4e-5 [m];\nframeRate 600 [Hz];\ndepthOfField 3 [d43];\n"
          "views { SV1 { wall yHigh; pixelSize 5e-5 [m]; } }\n");
    write(dir / "images/SV1/viewInfo",
          "pixelSize 2e-5 [m];\nframeRate 1800 [Hz];\norigin (1e-3 2e-3) [m];\nwall yLow;\n"
          "flowD43 0.5 [mm];\n");
    const CaseTree tree(dir);
    const ViewGeometry g = ViewGeometry::resolve(tree, "SV1");
    EXPECT_DOUBLE_EQ(g.pixelSize, 2e-5);
    EXPECT_DOUBLE_EQ(g.frameRate, 1800.0);
    EXPECT_EQ(g.wall, "yLow");
    EXPECT_DOUBLE_EQ(g.d43, 5e-4);
    EXPECT_DOUBLE_EQ(g.depthOfField, 3*5e-4);       // cameraProperties' [d43] in viewInfo's d43
    EXPECT_NE(g.pixelSizeFrom.file.find("viewInfo"), std::string::npos);
}


TEST(ViewGeometry, D43PrecedenceStageThenDemThenViewInfoThenCamera)
{
    const fs::path dir = test::testDir("caseTree");
    write(dir / "constant/cameraProperties", "d43 4 [mm];\nviews { SV1 { wall yLow; d43 3 [mm]; } }\n");
    const CaseTree tree(dir);
    EXPECT_DOUBLE_EQ(ViewGeometry::resolve(tree, "SV1").d43, 3e-3);
    EXPECT_DOUBLE_EQ(ViewGeometry::resolve(tree, "SV2").d43, 4e-3);
    write(dir / "images/SV1/viewInfo", "flowD43 2 [mm];\n");
    EXPECT_DOUBLE_EQ(ViewGeometry::resolve(tree, "SV1").d43, 2e-3);
    write(dir / "dem/chuteGeometry", "flowD43 1 [mm];\n");
    EXPECT_DOUBLE_EQ(ViewGeometry::resolve(tree, "SV1").d43, 1e-3);
    const Dictionary stage = Dictionary::parse("d43 0.9 [mm];", "system/pivDict");
    const Dictionary none = Dictionary::parse("", "system/postProcessDict");
    EXPECT_DOUBLE_EQ(ViewGeometry::resolve(tree, "SV1", {&none, &stage}).d43, 9e-4);
    EXPECT_EQ(ViewGeometry::resolve(tree, "SV1", {&none, &stage}).d43From.file, "system/pivDict");
    EXPECT_DOUBLE_EQ(ViewGeometry::resolveD43(tree, "").first, 1e-3);
}


TEST(ViewGeometry, WallAsACoordinate)
{
    const fs::path dir = test::testDir("caseTree");
    write(dir / "constant/cameraProperties", "views { SV1 { wall 0.01; } SV2 { wall 12 [mm]; } }\n");
    const CaseTree tree(dir);
    const ViewGeometry a = ViewGeometry::resolve(tree, "SV1");
    const ViewGeometry b = ViewGeometry::resolve(tree, "SV2");
    ASSERT_TRUE(a.wallY && b.wallY);
    EXPECT_DOUBLE_EQ(*a.wallY, 0.01);
    EXPECT_DOUBLE_EQ(*b.wallY, 0.012);
}


TEST(ViewGeometry, MissingAndBadValuesNameTheFileAndKeyword)
{
    const fs::path dir = test::testDir("caseTree");
    write(dir / "constant/cameraProperties", "frameRate 600 [Hz];\nviews { SV1 { wall yLow; } }\n");
    const CaseTree tree(dir);
    const ViewGeometry g = ViewGeometry::resolve(tree, "SV1");
    EXPECT_DOUBLE_EQ(g.requireFrameRate(), 600.0);
    test::expectErrorMatching([&] { g.requirePixelSize(); },
                              "cameraProperties.*no pixel size for view SV1.*pixelSize.*viewInfo");
    test::expectErrorMatching([&] { g.requireD43(); }, "flow d43 of view SV1 is unknown");

    write(dir / "constant/cameraProperties", "frameRate 600 [Hz];\nviews { SV1 { pixelSize -1 [m]; } }\n");
    test::expectErrorMatching([&] { ViewGeometry::resolve(tree, "SV1"); },
                              "cameraProperties at line 3: .*'pixelSize' = -1 m is outside \\[1e-09, 1\\] m");
    write(dir / "constant/cameraProperties", "views { SV1 { wall left; } }\n");
    test::expectErrorMatching([&] { ViewGeometry::resolve(tree, "SV1"); },
                              "cameraProperties at line 2: wall of view SV1 must be yLow or yHigh, found 'left'");
    write(dir / "constant/cameraProperties", "views { SV1 { origin (1 2 3) [mm]; } }\n");
    test::expectErrorMatching([&] { ViewGeometry::resolve(tree, "SV1"); }, "origin must be \\(x0 z0\\)");
}
