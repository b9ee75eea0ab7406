/*---------------------------------------------------------------------------*\
Description
    gf::ImageSequence: folders sorted by the number in the name, 8/16-bit
    scaling to [0, 1], multi-page TIFF, video, times.dat, and the errors
    (unreadable/truncated file, a frame of another size) naming the file.
    gf::LensCalibration: a synthetic distorted chessboard is recovered.
\*---------------------------------------------------------------------------*/
#include "footage/ChessboardViews.hpp"
#include "footage/ImageSequence.hpp"
#include "footage/LabFootage.hpp"
#include "footage/LensCalibration.hpp"
#include "footage/PngCheck.hpp"
#include "caseDict/Error.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using namespace gf;

using gf::test::expectErrorMatching;

namespace
{

fs::path freshDir(const std::string& name)
{
    const fs::path d = fs::path(GF_TEST_TMP) / "imagingSequence" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

cv::Mat ramp(int w, int h, int depth, int offset)
{
    cv::Mat m(h, w, depth);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            if (depth == CV_8U) m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((x + y + offset) % 256);
            else m.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(((x + y + offset) * 257) % 65536);
        }
    return m;
}

} // namespace

TEST(ImagingSequence, FolderSortedByNumberAndScaled)
{
    const fs::path d = freshDir("folder");
    // written out of order, numbers of different widths
    cv::imwrite((d / "img_10.png").string(), ramp(16, 8, CV_8U, 10));
    cv::imwrite((d / "img_2.png").string(), ramp(16, 8, CV_8U, 2));
    cv::imwrite((d / "img_000001.tif").string(), ramp(16, 8, CV_16U, 1));
    std::ofstream(d / "notes.txt") << "ignored";
    ImageSequence seq = ImageSequence::open(d);
    ASSERT_EQ(seq.size(), 3u);
    EXPECT_EQ(seq.index(0), 1);
    EXPECT_EQ(seq.index(1), 2);
    EXPECT_EQ(seq.index(2), 10);
    const cv::Mat a = seq.read(0);
    EXPECT_EQ(a.type(), CV_32FC1);
    EXPECT_EQ(seq.bits(), 16);
    EXPECT_NEAR(a.at<float>(0, 3), 4 * 257 / 65535.0, 1e-6);
    const cv::Mat c = seq.read(2);
    EXPECT_NEAR(c.at<float>(1, 2), 13 / 255.0, 1e-6);

    std::ofstream(d / "times.dat") << "# index time [s]\n1 0.5\n2 0.75\n10 2.75\n";
    const auto t = seq.times();
    ASSERT_EQ(t.size(), 3u);
    EXPECT_DOUBLE_EQ(t[2], 2.75);
    fs::remove(d / "times.dat");
    EXPECT_DOUBLE_EQ(seq.times(4.0)[1], 0.5);
    EXPECT_TRUE(seq.times().empty());
}

TEST(ImagingSequence, BadFilesAreErrorsNamingTheFile)
{
    const fs::path d = freshDir("bad");
    cv::imwrite((d / "img_000000.png").string(), ramp(16, 8, CV_8U, 0));
    cv::imwrite((d / "img_000001.png").string(), ramp(20, 8, CV_8U, 0));
    {
        std::ifstream in(d / "img_000000.png", std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        std::ofstream(d / "img_000002.png", std::ios::binary) << bytes.substr(0, bytes.size() / 3);
    }
    ImageSequence seq = ImageSequence::open(d);
    seq.read(0);
    expectErrorMatching([&] { seq.read(1); }, "img_000001.png.*20x8 px in a sequence of 16x8 px");
    expectErrorMatching([&] { seq.read(2); }, "img_000002.png: truncated PNG");
    expectErrorMatching([&] { ImageSequence::open(d / "missing"); }, "does not exist");
    const fs::path empty = freshDir("empty");
    expectErrorMatching([&] { ImageSequence::open(empty); }, "no images");
}

// issue 17: an image listed in times.dat but missing from the folder is an error naming the
// file and the line of times.dat (img_000000 and img_000002 were paired as consecutive images)
TEST(ImagingSequence, AnImageListedInTimesDatMustExist)
{
    const fs::path d = freshDir("missingListed");
    cv::imwrite((d / "img_000000.png").string(), ramp(16, 8, CV_8U, 0));
    cv::imwrite((d / "img_000002.png").string(), ramp(16, 8, CV_8U, 2));
    std::ofstream(d / "times.dat") << "# index time [s]\n0 0\n1 0.001\n2 0.002\n";
    const ImageSequence seq = ImageSequence::open(d);
    ASSERT_EQ(seq.size(), 2u);
    expectErrorMatching([&] { seq.times(); },
                        "^file: .*imagingSequence/missingListed/times.dat at line 3: image 1 is listed here"
                        " but .*imagingSequence/missingListed/img_000001.png is missing$");
    // the last one missing: named after the last file
    std::ofstream(d / "times.dat") << "# index time [s]\n0 0\n2 0.002\n3 0.003\n";
    expectErrorMatching([&] { seq.times(); }, "times.dat at line 4: image 3 is listed here but .*/img_000003.png is missing$");
    // every listed image present: the times, gaps in the numbering allowed
    std::ofstream(d / "times.dat") << "# index time [s]\n0 0\n2 0.002\n";
    EXPECT_EQ(seq.times(), (std::vector<double>{0.0, 0.002}));
}

TEST(ImagingSequence, MultiPageTiffAndVideo)
{
    const fs::path d = freshDir("multi");
    std::vector<cv::Mat> pages{ramp(16, 8, CV_16U, 0), ramp(16, 8, CV_16U, 5), ramp(16, 8, CV_16U, 9)};
    ASSERT_TRUE(cv::imwritemulti((d / "stack.tif").string(), pages));
    ImageSequence seq = ImageSequence::open(d);   // a folder with one TIFF: its pages
    EXPECT_EQ(seq.kind(), ImageSequence::Kind::multiPage);
    ASSERT_EQ(seq.size(), 3u);
    EXPECT_NEAR(seq.read(2).at<float>(0, 0), 9 * 257 / 65535.0, 1e-6);

    const fs::path v = freshDir("video") / "clip.avi";
    cv::VideoWriter writer(v.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(32, 16), false);
    if (!writer.isOpened()) GTEST_SKIP() << "no MJPG encoder in this OpenCV";
    for (int k = 0; k < 4; ++k) writer.write(cv::Mat(16, 32, CV_8U, cv::Scalar(40 * k + 20)));
    writer.release();
    ImageSequence video = ImageSequence::open(v);
    EXPECT_EQ(video.kind(), ImageSequence::Kind::video);
    ASSERT_EQ(video.size(), 4u);
    EXPECT_NEAR(video.read(3).at<float>(8, 16), 140 / 255.0, 4 / 255.0);   // lossy codec
    EXPECT_NEAR(video.read(1).at<float>(8, 16), 60 / 255.0, 4 / 255.0);    // random access back
}

TEST(ImagingLens, RecoversASyntheticDistortedChessboard)
{
    // A chessboard of 10x7 inner corners (11x8 squares) seen by a camera with known barrel
    // distortion, from several poses; calibration must recover k1 and the scale.
    const cv::Size size(640, 480);
    const double fx = 600, k1 = -0.25;
    const double square = 0.02;   // m
    LensCalibration truth;
    truth.imageSize = size;
    truth.camera = {{fx, fx, 320, 240}};
    truth.distortion = {{k1, 0.05, 0, 0, 0}};
    const std::vector<cv::Vec3d> rotations{{0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}, {-0.25, 0.2, 0.1}, {0.2, -0.3, -0.1}};
    const std::vector<cv::Mat> images = chessboardViews(truth, cv::Size(10, 7), square, rotations, {-0.11, -0.08, 0.36});
    const LensCalibration::Result r = LensCalibration::fromChessboards(images, cv::Size(10, 7), square);
    EXPECT_EQ(r.imagesUsed, 5) << r.rejected.size() << " rejected";
    // k1, k2, k3 trade off against each other (and against fx), so the test is what
    // the model is for: undistorted images have straight lines (below)
    EXPECT_LT(r.lens.distortion[0], -0.1);   // barrel, clearly
    EXPECT_NEAR(r.lens.camera[0], fx, 15.0);
    EXPECT_LT(r.lens.rms, 0.5);
    // scale on the (tilted, 0.36 m away) board: about 0.36/fx m per px
    EXPECT_NEAR(r.pixelSize, 0.36 / fx, 0.15 * 0.36 / fx);

    // undistorting a frame straightens the board: the corners of each row lie on a line
    auto bow = [](const cv::Mat& img)
    {
        std::vector<cv::Point2f> corners;
        if (!cv::findChessboardCorners(img, cv::Size(10, 7), corners)) return 1e9;
        double worst = 0.0;
        for (int row = 0; row < 7; ++row)
        {
            const cv::Point2f p = corners[row * 10], q = corners[row * 10 + 9];
            for (int c = 1; c < 9; ++c)
            {
                const cv::Point2f m = corners[row * 10 + c];
                worst = std::max(worst, std::abs((q - p).cross(m - p)) / cv::norm(q - p));
            }
        }
        return worst;
    };
    const double before = bow(images[0]), after = bow(r.lens.undistort(images[0]));
    EXPECT_GT(before, 1.0) << "px: the distorted board is bowed";
    EXPECT_LT(after, 0.3 * before) << "px from straight after undistortion (before: " << before << ")";
}

TEST(ImagingSequence, ADamagedPngIsOneMessageNamingWhere)
{
    // libpng printed "libpng error: Read Error" before our message; gf::pngDamage says what and
    // where first, so a truncated or corrupt PNG gives one line
    cv::Mat image(16, 24, CV_16U, cv::Scalar(1000));
    std::vector<unsigned char> png;
    ASSERT_TRUE(cv::imencode(".png", image, png));
    EXPECT_EQ(gf::pngDamage(png), "");
    std::vector<unsigned char> truncated(png.begin(), png.begin() + long(png.size()) / 2);
    EXPECT_NE(gf::pngDamage(truncated).find("truncated PNG: chunk IDAT"), std::string::npos)
        << gf::pngDamage(truncated);
    std::vector<unsigned char> flipped = png;
    flipped[png.size() / 2] ^= 0x55;                                  // inside IDAT
    EXPECT_NE(gf::pngDamage(flipped).find("corrupt PNG: the CRC of chunk IDAT"), std::string::npos)
        << gf::pngDamage(flipped);
    EXPECT_EQ(gf::pngDamage({'G', 'I', 'F', '8'}), "not a PNG file (no PNG signature)");

    const fs::path dir = test::testDir("footage");
    fs::create_directories(dir / "SV1");
    for (int k = 0; k < 2; ++k) ASSERT_TRUE(cv::imwrite((dir / "SV1" / ("img_00000" + std::to_string(k) + ".png")).string(), image));
    std::ofstream(dir / "SV1" / "img_000001.png", std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(truncated.data()), std::streamsize(truncated.size()));
    const ImageSequence seq = ImageSequence::open(dir / "SV1");
    EXPECT_NO_THROW(seq.read(0));
    test::expectErrorMatching([&] { seq.read(1); }, "img_000001.png: truncated PNG: chunk IDAT at byte");
}


TEST(LabFootage, TheLensIsUndoneByACalibrationOnItsBoards)
{
    // a textured ideal frame (random dots) seen through the lab lens; the chessboards of
    // makeLabFootage through the same lens calibrate it back: undistorting the camera's frame
    // gives the ideal frame again (to interpolation), and the board flat in the wall plane
    // gives the scale of the ideal frame within 1 % (issue 19's acceptance)
    const cv::Size size(218, 510);
    LabFootageSettings s;
    s.lens.imageSize = size;
    s.lens.camera = {{700, 700, 108.5, 254.5}};
    s.lens.distortion = {{-0.25, 0.08, 0, 0, 0}};
    s.lightGradient = s.vignetting = s.flicker = s.haze = s.readNoise = s.shotNoise = 0.0;
    s.bits = 16;
    const LabFootage lab(s, size);
    cv::Mat ideal(size, CV_32F);
    cv::randu(ideal, 0.0, 1.0);
    cv::GaussianBlur(ideal, ideal, cv::Size(0, 0), 2.0);
    const cv::Mat seen = lab.frame(ideal, 0, 0.0);
    const double pixelSize = 4e-5;
    const std::vector<cv::Vec3d> rotations{{0, 0, 0}, {0.12, 0, 0}, {-0.12, 0, 0}, {0, 0.12, 0},
                                           {0, -0.12, 0}, {0.08, -0.08, 0.04}, {-0.08, 0.08, -0.04}};
    const std::vector<cv::Mat> boards = chessboardViews(s.lens, {6, 14}, 1e-3, rotations,
                                                        {-3.5e-3, -7.5e-3, 700*pixelSize});
    const LensCalibration::Result r = LensCalibration::fromChessboards(boards, {6, 14}, 1e-3);
    EXPECT_EQ(r.imagesUsed, 7);
    EXPECT_LT(r.lens.rms, 0.5);
    EXPECT_NEAR(r.pixelSize, pixelSize, 0.01*pixelSize);
    const cv::Mat back = r.lens.undistort(seen);
    // inside a margin (the corners see beyond the ideal frame): mean error, and the raw
    // distorted frame for comparison
    const cv::Rect inner(20, 40, size.width - 40, size.height - 80);
    const double restored = cv::norm(back(inner), ideal(inner), cv::NORM_L1)/inner.area();
    const double distorted = cv::norm(seen(inner), ideal(inner), cv::NORM_L1)/inner.area();
    EXPECT_LT(restored, 0.2*distorted) << restored << " against " << distorted;
}


TEST(LabFootage, TwelveBitCountsFlickerAndNoise)
{
    const cv::Size size(64, 48);
    LabFootageSettings s;
    s.lens.imageSize = size;
    s.lens.camera = {{500, 500, 31.5, 23.5}};
    s.lightGradient = s.vignetting = s.haze = 0.0;
    s.flicker = 0.1;
    const LabFootage lab(s, size);
    const cv::Mat grey(size, CV_32F, cv::Scalar(0.5));
    const cv::Mat peak = lab.frame(grey, 0, 0.0025);     // sin(2π 100 Hz t) = 1
    const cv::Mat trough = lab.frame(grey, 1, 0.0075);   // = -1
    EXPECT_NEAR(cv::mean(peak)[0], 0.55, 0.003);
    EXPECT_NEAR(cv::mean(trough)[0], 0.45, 0.003);
    // σ² = read² + shot² s: at s = 0.55, √(0.008² + 0.015² 0.55) = 0.0135
    cv::Scalar mean, sd;
    cv::meanStdDev(peak, mean, sd);
    EXPECT_NEAR(sd[0], 0.0135, 0.0015);
    const cv::Mat c = lab.counts(peak);
    double lo = 0, hi = 0;
    cv::minMaxLoc(c, &lo, &hi);
    EXPECT_EQ(c.type(), CV_16U);
    EXPECT_LE(hi, 4095.0);
    EXPECT_GT(hi, 2000.0);
    // the same index, the same noise
    EXPECT_EQ(cv::norm(lab.frame(grey, 0, 0.0025), peak, cv::NORM_INF), 0.0);
}


TEST(ImagingSequence, TwelveBitDataInSixteenBitContainers)
{
    const fs::path d = freshDir("twelveBit");
    cv::Mat a(8, 8, CV_16U, cv::Scalar(4095)), b(8, 8, CV_16U, cv::Scalar(2048));
    ASSERT_TRUE(cv::imwrite((d / "img_000000.tif").string(), a));
    ASSERT_TRUE(cv::imwrite((d / "img_000001.tif").string(), b));
    ImageSequence seq = ImageSequence::open(d);
    EXPECT_NEAR(cv::mean(seq.read(0))[0], 4095.0/65535.0, 1e-9);
    EXPECT_EQ(seq.largestCount(), 4095.0);
    seq.setDataBits(12);
    EXPECT_NEAR(cv::mean(seq.read(0))[0], 1.0, 1e-9);
    EXPECT_NEAR(cv::mean(seq.read(1))[0], 2048.0/4095.0, 1e-6);   // float
    seq.setDataBits(10);
    expectErrorMatching([&] { seq.read(0); }, "img_000000.tif.*4095 is above the 10-bit full scale 1023.*bitDepth");
    expectErrorMatching([&] { seq.setDataBits(20); }, "data bits must be in \\[8, 16\\]");
}
