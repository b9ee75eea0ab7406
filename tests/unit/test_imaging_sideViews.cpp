/*---------------------------------------------------------------------------*\
Description
    Unit tests of the renderSideViews stage on hand-made cases under
    GF_TEST_TMP (src/imaging/RenderSideViewsCase, CameraProperties, ChuteWalls):
    the images/<view>/ interface (img_NNNNNN.png, times.dat, viewInfo,
    truth/NNNNNN.vti), the frame-rate divisor rule, and bad input (missing frames
    folder, truncated frame, unknown view) giving a gf::Error that names the
    file and leaving no partial image behind.
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/VtkWriter.hpp"
#include "frames/FrameFile.hpp"
#include "imaging/SideViewOutput.hpp"
#include "imaging/RenderSideViewsCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace gf;

namespace
{

constexpr double d43 = 8.754e-4;
constexpr double pixel = 4e-5;
constexpr double xLength = 4e-3;     // 100 px
constexpr double width = 8.75e-3;

const char* geometryText =
    "FoamFile { version 2.0; format ascii; class dictionary; object chuteGeometry; }\n"
    "xLength 4e-3 [m];\nyLow 0 [m];\nyHigh 8.75e-3 [m];\nbaseTop 1.2e-3 [m];\nperiodic yes;\n"
    "flowD43 8.754e-4 [m];\nflowD32 8.147e-4 [m];\nbaseD43 1.0635e-3 [m];\ndensity 2650 [kg/m^3];\n";

const char* cameraText =
    "FoamFile { version 2.0; format ascii; class dictionary; object cameraProperties; }\n"
    "pixelSize 0.04 [mm];\ndepthOfField 2 [d43];\n"
    "views\n{\n    SV1 { wall yLow; }\n    SV2 { wall yHigh; }\n}\n";

Progress::Sink silent()
{
    return [](const std::string&, bool) {};
}

//- A case folder with chuteGeometry, cameraProperties and `frames` frames at `rate` Hz:
//  one grain near each wall moving at (vx, vz), and one grain in the middle of the chute
fs::path makeCase(const std::string& name, int frames, double rate,
                  const std::string& camera = cameraText)
{
    const fs::path dir = fs::path(GF_TEST_TMP) / "imaging" / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "constant");
    fs::create_directories(dir / "dem" / "frames");
    atomicWriteText(dir / "dem" / "chuteGeometry", geometryText);
    atomicWriteText(dir / "constant" / "cameraProperties", camera);
    for (int k = 0; k < frames; ++k)
    {
        Frame f;
        f.index = static_cast<std::uint64_t>(100 + 10*k);
        f.time = 2.0 + k/rate;
        f.box = {{0.0, xLength, 0.0, width, 0.0, 0.02}};
        f.resize(3);
        const float ys[] = {static_cast<float>(0.6*d43), static_cast<float>(width - 0.6*d43),
                            static_cast<float>(0.5*width)};
        for (int i = 0; i < 3; ++i)
        {
            f.id[i] = static_cast<float>(i + 1);
            f.type[i] = 1.0f;
            f.d[i] = static_cast<float>(d43);
            f.x[i] = static_cast<float>(1e-3 + 0.5*(k/rate) + i*1e-3);
            f.y[i] = ys[i];
            f.z[i] = static_cast<float>(2e-3 + 0.1*(k/rate));
            f.vx[i] = 0.5f;
            f.vy[i] = 0.0f;
            f.vz[i] = 0.1f;
        }
        writeFrame(dir / "dem" / "frames" / frameFileName(f.index), f);
    }
    return dir;
}

//- Every file below dir whose name matches `pattern`
std::vector<fs::path> filesMatching(const fs::path& dir, const std::string& pattern)
{
    std::vector<fs::path> found;
    if (!fs::exists(dir)) return found;
    const std::regex re(pattern);
    for (const auto& e : fs::recursive_directory_iterator(dir))
    {
        if (std::regex_search(e.path().filename().string(), re)) found.push_back(e.path());
    }
    return found;
}

//- Run and return the error text ("" when it succeeds)
std::string runError(const fs::path& dir, const std::vector<std::string>& views = {})
{
    RenderSideViewsCase sequence{CaseTree(dir)};
    sequence.selectViews(views);
    try
    {
        sequence.run(silent());
    }
    catch (const Error& e)
    {
        return e.what();
    }
    return "";
}

} // namespace


TEST(RenderSideViewsCase, WritesImagesTimesAndViewInfo)
{
    const fs::path dir = makeCase("good", 6, 1800.0);
    RenderSideViewsCase sequence{CaseTree(dir)};
    sequence.forceTruth(true);
    const RenderSideViewsCase::Summary s = sequence.run(silent());
    EXPECT_EQ(s.images, 6);
    EXPECT_EQ(s.stride, 1);
    EXPECT_NEAR(s.samplingRate, 1800.0, 1e-6);
    ASSERT_EQ(s.views.size(), 2u);
    EXPECT_NEAR(s.meanDrawn, 1.0, 1e-12);   // the middle grain is out of both depths of field

    for (const std::string view : {"SV1", "SV2"})
    {
        const fs::path images = dir / "images" / view;
        ASSERT_TRUE(fs::is_regular_file(images / "img_000000.png")) << view;
        ASSERT_TRUE(fs::is_regular_file(images / "img_000005.png")) << view;
        EXPECT_FALSE(fs::exists(images / "img_000006.png"));
        EXPECT_TRUE(filesMatching(dir / "images", "tmp").empty());

        const cv::Mat img = cv::imread((images / "img_000000.png").string(), cv::IMREAD_UNCHANGED);
        ASSERT_EQ(img.type(), CV_8UC1);
        EXPECT_EQ(img.cols, 100);                       // xLength / pixelSize
        // height: highest grain top over the frames (the last: z = 2e-3 + 0.1*5/1800) + 4 d43
        const double top = 2e-3 + 0.1*5/1800.0 + 0.5*d43 + 4*d43;
        EXPECT_EQ(img.rows, static_cast<int>(std::ceil(top/pixel - 1e-6)));

        const DatTable times = DatTable::read(images / "times.dat");
        ASSERT_EQ(times.rows(), 6u);
        EXPECT_EQ(times.columns()[0].name, "index");
        EXPECT_EQ(times.columns()[1].name, "time");
        EXPECT_EQ(times.columns()[1].units, "s");
        EXPECT_NEAR(times.row(5)[1], 2.0 + 5/1800.0, 1e-12);

        Dictionary info = Dictionary::read((images / "viewInfo").string());
        EXPECT_NEAR(info.lookup<double>("pixelSize", "m"), pixel, 1e-15);
        const auto origin = info.lookup<std::vector<double>>("origin", "m");
        ASSERT_EQ(origin.size(), 2u);
        EXPECT_NEAR(origin[0], 0.5*pixel, 1e-15);
        EXPECT_NEAR(origin[1], 0.5*pixel, 1e-15);
        EXPECT_EQ(info.lookup<int>("nx"), img.cols);
        EXPECT_EQ(info.lookup<int>("nz"), img.rows);
        EXPECT_NEAR(info.lookup<double>("frameRate", "Hz"), 1800.0, 1e-9);
        EXPECT_NEAR(info.lookup<double>("depthOfField", "m"), 2*d43, 1e-12);
        EXPECT_EQ(info.lookupEntry("wall").tokens[0].text, view == "SV1" ? "yLow" : "yHigh");

        // the grain sits where viewInfo says: column (x - x0)/p, row nz-1-(z - z0)/p
        const double x = view == "SV1" ? 1e-3 : 2e-3;   // grain 1 near yLow, grain 2 near yHigh
        const int column = static_cast<int>(std::lround((x - origin[0])/pixel));
        const int row = img.rows - 1 - static_cast<int>(std::lround((2e-3 - origin[1])/pixel));
        EXPECT_GT(img.at<unsigned char>(row, column), 200);
        EXPECT_LT(img.at<unsigned char>(row, column + 15), 20);

        // truth: u = vx/(p*frameRate) px/frame where the grain is, NaN elsewhere
        int nx = 0, nz = 0;
        const std::vector<float> u = readVtiField(images / "truth" / "000000.vti", "u", &nx, &nz);
        ASSERT_EQ(nx, img.cols);
        ASSERT_EQ(nz, img.rows);
        const int j = img.rows - 1 - row;      // VTK j = 0 is the lowest z
        EXPECT_NEAR(u[static_cast<std::size_t>(j)*nx + column], 0.5/(pixel*1800.0), 1e-4);
        EXPECT_TRUE(std::isnan(u[static_cast<std::size_t>(j)*nx + column + 15]));
    }
}


TEST(RenderSideViewsCase, FrameRateMustDivideTheSamplingRate)
{
    std::string camera = cameraText;
    const fs::path half = makeCase("halfRate", 6, 1800.0, camera + "frameRate 900 [Hz];\n");
    RenderSideViewsCase sequence{CaseTree(half)};
    const RenderSideViewsCase::Summary s = sequence.run(silent());
    EXPECT_EQ(s.stride, 2);
    EXPECT_EQ(s.images, 3);
    const DatTable times = DatTable::read(half / "images" / "SV1" / "times.dat");
    ASSERT_EQ(times.rows(), 3u);
    EXPECT_NEAR(times.row(1)[1], 2.0 + 2/1800.0, 1e-12);

    const fs::path bad = makeCase("badRate", 6, 1800.0, camera + "frameRate 700 [Hz];\n");
    const std::string error = runError(bad);
    EXPECT_NE(error.find("cameraProperties"), std::string::npos) << error;
    // at the line of frameRate (the error gave the file only)
    const int line = int(std::count(camera.begin(), camera.end(), '\n')) + 1;
    EXPECT_NE(error.find("cameraProperties at line " + std::to_string(line)), std::string::npos) << error;
    EXPECT_NE(error.find("frameRate 700 Hz does not divide the DEM sampling rate 1800 Hz"),
              std::string::npos) << error;
    EXPECT_FALSE(fs::exists(bad / "images"));
}


TEST(RenderSideViewsCase, SixteenBitTiffAndExplicitGrid)
{
    std::string camera = cameraText;
    camera += "imageFormat tiff16;\norigin (1e-3 1e-3) [m];\nresolution (64 48);\n";
    const fs::path dir = makeCase("tiff", 2, 1800.0, camera);
    RenderSideViewsCase sequence{CaseTree(dir)};
    sequence.selectViews({"SV2"});
    sequence.run(silent());
    EXPECT_FALSE(fs::exists(dir / "images" / "SV1"));
    const cv::Mat img = cv::imread((dir / "images" / "SV2" / "img_000001.tif").string(),
                                   cv::IMREAD_UNCHANGED);
    ASSERT_EQ(img.type(), CV_16UC1);
    EXPECT_EQ(img.cols, 64);
    EXPECT_EQ(img.rows, 48);
    double maxValue = 0.0;
    cv::minMaxLoc(img, nullptr, &maxValue);
    EXPECT_GT(maxValue, 50000.0);
}


TEST(RenderSideViewsCase, MissingFramesFolderNamesIt)
{
    const fs::path dir = makeCase("noFrames", 1, 1800.0);
    fs::remove_all(dir / "dem" / "frames");
    const std::string error = runError(dir);
    EXPECT_NE(error.find("dem/frames"), std::string::npos) << error;
    EXPECT_NE(error.find("frames folder does not exist"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(dir / "images"));
}


TEST(RenderSideViewsCase, TruncatedFrameNamesTheFileAndLeavesNoImage)
{
    const fs::path dir = makeCase("truncated", 8, 1800.0);
    // a good earlier run must survive the failed one untouched
    RenderSideViewsCase{CaseTree(dir)}.run(silent());
    const auto before = fs::last_write_time(dir / "images" / "SV1" / "img_000007.png");

    const fs::path victim = dir / "dem" / "frames" / frameFileName(150);
    fs::resize_file(victim, fs::file_size(victim) - 10);
    const std::string error = runError(dir);
    EXPECT_NE(error.find("frame_000150.gfr"), std::string::npos) << error;
    EXPECT_NE(error.find("truncated"), std::string::npos) << error;
    EXPECT_TRUE(filesMatching(dir / "images", "tmp").empty());
    EXPECT_EQ(filesMatching(dir / "images" / "SV1", "^img_").size(), 8u);
    EXPECT_EQ(fs::last_write_time(dir / "images" / "SV1" / "img_000007.png"), before);

    fs::remove_all(dir / "images");
    EXPECT_NE(runError(dir).find("frame_000150.gfr"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "images" / "SV1"));
    EXPECT_TRUE(filesMatching(dir / "images", "img_").empty());
}


TEST(RenderSideViewsCase, ACommitAKillInterruptedIsUndoneByTheNextRun)
{
    const fs::path dir = makeCase("killedCommit", 8, 1800.0);
    RenderSideViewsCase{CaseTree(dir)}.run(silent());
    const fs::path sv1 = dir / "images" / "SV1", sv2 = dir / "images" / "SV2";
    const auto earlier = fs::file_size(sv1 / "img_000003.png");
    // the state a kill inside commitFolders leaves: both earlier views set aside, the new SV1
    // already in place (here: a stand-in), SV2's staging not yet renamed
    const fs::path held = EarlierOutputs(dir, "renderSideViews", {}).folder() / "images";
    fs::create_directories(held);
    fs::rename(sv1, held / "SV1");
    fs::rename(sv2, held / "SV2");
    fs::create_directories(sv1);
    std::ofstream(sv1 / "img_000003.png") << "the killed run's";
    EXPECT_EQ(sideViewRun::recoverInterruptedCommit(dir, {"SV1", "SV2"}), 2u);
    EXPECT_FALSE(fs::exists(held.parent_path()));
    EXPECT_EQ(fs::file_size(sv1 / "img_000003.png"), earlier);
    EXPECT_EQ(filesMatching(sv2, "^img_").size(), 8u);
    // and a held view the present camera no longer lists is put back as well
    fs::create_directories(held);
    fs::rename(sv2, held / "SV2");
    EXPECT_EQ(sideViewRun::recoverInterruptedCommit(dir, {"SV1"}), 1u);
    EXPECT_EQ(filesMatching(sv2, "^img_").size(), 8u);
    // a run after the recovery commits over the earlier views and leaves nothing aside
    RenderSideViewsCase{CaseTree(dir)}.run(silent());
    EXPECT_FALSE(fs::exists(held.parent_path()));
    EXPECT_EQ(filesMatching(sv1, "^img_").size(), 8u);
    EXPECT_TRUE(filesMatching(dir / "images", "tmp").empty());
}


TEST(RenderSideViewsCase, UnknownViewNamesTheDictionaryAndListsViews)
{
    const fs::path dir = makeCase("unknownView", 2, 1800.0);
    const std::string error = runError(dir, {"SV3"});
    EXPECT_NE(error.find("constant/cameraProperties"), std::string::npos) << error;
    EXPECT_NE(error.find("view 'SV3' is not defined in views (valid: SV1 SV2)"), std::string::npos)
        << error;
    EXPECT_FALSE(fs::exists(dir / "images"));
}


TEST(RenderSideViewsCase, BadDictionaryValuesAreErrors)
{
    std::string camera = cameraText;
    const fs::path noUnit = makeCase("noUnit", 2, 1800.0, camera + "pixelSize 0.04;\n");
    EXPECT_NE(runError(noUnit).find("pixelSize"), std::string::npos) << runError(noUnit);

    const fs::path badWall = makeCase("badWall", 2, 1800.0,
        "views { SV1 { wall yMiddle; } }\n");
    const std::string error = runError(badWall);
    EXPECT_NE(error.find("yHigh"), std::string::npos) << error;
    EXPECT_NE(error.find("yMiddle"), std::string::npos) << error;

    const fs::path noGeometry = makeCase("noGeometry", 2, 1800.0);
    fs::remove(noGeometry / "dem" / "chuteGeometry");
    EXPECT_NE(runError(noGeometry).find("dem/chuteGeometry"), std::string::npos);
}


TEST(RenderSideViewsCase, ImagesDoNotDependOnTheThreadCount)
{
    std::string camera = cameraText;
    camera += "render { noise { sigma 0.02; seed 5; } albedoSpread 0.1; }\n";
    const fs::path dir = makeCase("threads", 8, 1800.0, camera);
    std::vector<std::string> first;
    for (int threads : {1, 2})
    {
#ifdef _OPENMP
        omp_set_num_threads(threads);
#endif
        RenderSideViewsCase{CaseTree(dir)}.run(silent());
        for (long k = 0; k < 8; ++k)
        {
            char name[32];
            std::snprintf(name, sizeof(name), "img_%06ld.png", k);
            const std::string bytes = readTextFile(dir / "images" / "SV1" / name);
            if (threads == 1) first.push_back(bytes);
            else EXPECT_EQ(bytes, first[static_cast<std::size_t>(k)]) << name;
        }
    }
}


TEST(RenderSideViewsCase, MissingCameraPropertiesMeansThePapersDefaults)
{
    const fs::path dir = makeCase("defaults", 2, 1800.0);
    fs::remove(dir / "constant" / "cameraProperties");
    const RenderSideViewsCase::Summary s = RenderSideViewsCase{CaseTree(dir)}.run(silent());
    ASSERT_EQ(s.views.size(), 2u);
    EXPECT_EQ(s.views[0].name, "SV1");
    EXPECT_EQ(s.views[0].wall, CameraView::Wall::yLow);
    EXPECT_EQ(s.views[1].name, "SV2");
    EXPECT_EQ(s.views[1].wall, CameraView::Wall::yHigh);
    EXPECT_NEAR(s.views[1].wallY, width, 1e-15);
    EXPECT_NEAR(s.views[0].pixelSize, 4e-5, 1e-15);       // paper 2.3: 0.04 mm/px
    EXPECT_NEAR(s.views[0].depthOfField, 2*d43, 1e-15);   // paper 2.4: 2 d43
    EXPECT_EQ(s.views[0].nz, s.views[1].nz);
    EXPECT_TRUE(fs::is_regular_file(dir / "images" / "SV2" / "img_000001.png"));

    // one view alone gets the same height as when rendered with the others
    RenderSideViewsCase alone{CaseTree(dir)};
    alone.selectViews({"SV2"});
    const RenderSideViewsCase::Summary a = alone.run(silent());
    ASSERT_EQ(a.views.size(), 1u);
    EXPECT_EQ(a.views[0].nz, s.views[1].nz);
}
