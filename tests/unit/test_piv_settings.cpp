/*---------------------------------------------------------------------------*\
Description
    pivDict reading (window sizes in px and d43, choices, validation), image
    pre-processing (CLAHE, high-pass, capping, background) and masks (static
    image, dynamic intensity threshold).
\*---------------------------------------------------------------------------*/
#include "piv/ImagePreprocessor.hpp"
#include "piv/PivFoamCase.hpp"
#include "piv/PivMaskBuilder.hpp"
#include "piv/PivSettings.hpp"
#include "caseDict/Dictionary.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <regex>

using namespace gf;

using gf::test::expectErrorMatching;

namespace
{

Dictionary parse(const std::string& text)
{
    return Dictionary::parse("FoamFile { object pivDict; }\n" + text, "system/pivDict");
}

} // namespace

TEST(PivSettingsRead, WindowSizesInPixelsAndD43)
{
    const PivSettings px = PivSettings::read(parse("windowSizes (64 32 16) [px];"), 4e-5, 0.0);
    EXPECT_EQ(px.windowSizes, (std::vector<int>{64, 32, 16}));
    EXPECT_DOUBLE_EQ(px.overlap, 0.5);
    EXPECT_EQ(px.interpolation, ImageDeformer::Interpolation::spline);
    EXPECT_FALSE(px.symmetricDeformation);
    // the paper: 4/2/1/0.5 d43 with d43 = 0.8754 mm at 0.04 mm/px = 21.885 px per d43
    const PivSettings d43 = PivSettings::read(parse("windowSizes (4 2 1 0.5) [d43];"), 4e-5, 0.8754e-3);
    EXPECT_EQ(d43.windowSizes, (std::vector<int>{88, 44, 22, 10}));
    const PivSettings mm = PivSettings::read(parse("windowSizes (2.56 1.28) [mm];"), 4e-5, 0.0);
    EXPECT_EQ(mm.windowSizes, (std::vector<int>{64, 32}));
}

// quarterRule adapt: the first window enlarged, the passes between halving from it, the last
// two (the resolution) as configured; never smaller than configured
TEST(PivSettings, EnlargeFirstWindowKeepsTheLastTwoPasses)
{
    PivSettings s;
    s.windowSizes = {88, 44, 22, 10};
    s.enlargeFirstWindow(140);
    EXPECT_EQ(s.windowSizes, (std::vector<int>{140, 70, 22, 10}));
    s.windowSizes = {88, 44, 22, 10};
    s.enlargeFirstWindow(142);                     // half of 142 rounded up to even
    EXPECT_EQ(s.windowSizes, (std::vector<int>{142, 72, 22, 10}));
    s.windowSizes = {88, 44, 22, 10};
    s.enlargeFirstWindow(60);                      // already large enough
    EXPECT_EQ(s.windowSizes, (std::vector<int>{88, 44, 22, 10}));
    s.windowSizes = {64, 32, 16};
    s.enlargeFirstWindow(100);
    EXPECT_EQ(s.windowSizes, (std::vector<int>{100, 32, 16}));
    s.windowSizes = {24};
    s.enlargeFirstWindow(36);
    EXPECT_EQ(s.windowSizes, (std::vector<int>{36}));
    EXPECT_NO_THROW(s.check());
    // the even window at least a size: 4x a displacement of 8.6 px -> 36, of 9 px -> 36 exactly
    EXPECT_EQ(PivSettings::evenAtLeast(34.4), 36);
    EXPECT_EQ(PivSettings::evenAtLeast(36.0), 36);
    EXPECT_EQ(PivSettings::evenAtLeast(36.1), 38);
    EXPECT_EQ(PivSettings::evenAtLeast(71.0), 72);
}

TEST(PivSettingsRead, ChoicesAndValidation)
{
    const PivSettings s = PivSettings::read(parse(
        "windowSizes (32 16) [px]; overlap 0.75; correlation linear; subPixel gauss2D;\n"
        "deformation { interpolation bicubic; images symmetric; }\n"
        "disableAutocorrelation yes;\n"
        "validation { normalisedMedian { threshold 3; epsilon 0.2 [px]; neighbourhood 5; }\n"
        "             stdThreshold 5; peakRatioThreshold 1.2; }\n"
        "mask { maskedFraction 0.3; }\n"), 4e-5, 0.0);
    EXPECT_DOUBLE_EQ(s.overlap, 0.75);
    EXPECT_EQ(s.correlation, FftCorrelator::Mode::linear);
    EXPECT_EQ(s.subPixel, SubPixelFit::Method::gauss2D);
    EXPECT_EQ(s.interpolation, ImageDeformer::Interpolation::bicubic);
    EXPECT_TRUE(s.symmetricDeformation);
    EXPECT_TRUE(s.disableAutocorrelation);
    EXPECT_DOUBLE_EQ(s.medianThreshold, 3.0);
    EXPECT_DOUBLE_EQ(s.medianEpsilon, 0.2);
    EXPECT_EQ(s.medianNeighbourhood, 5);
    EXPECT_DOUBLE_EQ(s.stdThreshold, 5.0);
    EXPECT_DOUBLE_EQ(s.peakRatioThreshold, 1.2);
    EXPECT_DOUBLE_EQ(s.maskedFractionLimit, 0.3);
    const PivSettings off = PivSettings::read(parse("windowSizes (32) [px]; validation { normalisedMedian no; }"), 4e-5, 0.0);
    EXPECT_FALSE(off.medianTest);
}

TEST(PivSettingsRead, ValidationOffIsTheRawMode)
{
    EXPECT_TRUE(PivSettings::read(parse("windowSizes (32) [px];"), 4e-5, 0.0).validateLastPass);
    EXPECT_TRUE(PivSettings::read(parse("windowSizes (32) [px]; validation { stdThreshold 5; }"), 4e-5, 0.0)
                    .validateLastPass);
    const PivSettings raw = PivSettings::read(parse("windowSizes (32) [px]; validation off;"), 4e-5, 0.0);
    EXPECT_FALSE(raw.validateLastPass);
    EXPECT_TRUE(raw.medianTest);          // the passes before the last keep their validation
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (32) [px];\nvalidation sometimes;"), 4e-5, 0.0); },
                        "line 3: keyword .validation. expects a switch");
}

TEST(PivSettingsRead, ErrorsNameTheDictionary)
{
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (64 32);"), 4e-5, 0.0); },
                        "system/pivDict.*needs a unit");
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (4 2) [d43];"), 4e-5, 0.0); },
                        "system/pivDict.*need d43");
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (32 64) [px];"), 4e-5, 0.0); },
                        "system/pivDict.*pass list grows");
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (64 32 16 8 8) [px];"), 4e-5, 0.0); },
                        "at most 4");
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (32) [px]; subPixel parabola;"), 4e-5, 0.0); },
                        "centroid.*gauss2D.*gauss2x3");
}

// issue 17: an unknown unit of windowSizes is an error at its line, naming the keyword
// (it was "unit [furlong]: unknown unit 'furlong'" with no file, line or keyword)
TEST(PivSettingsRead, UnknownWindowUnitNamesFileLineAndKeyword)
{
    expectErrorMatching([] { PivSettings::read(parse("overlap 0.5;\nwindowSizes (32 16) [furlong];"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 3: keyword 'windowSizes': unit \\[furlong\\]: "
                        "unknown unit 'furlong' \\(known units: ");
}

// issue 17: the validation values the chain would refuse at the first pair (an error that
// named the image) are errors of pivDict at their own line, found when pivDict is read
TEST(PivSettingsRead, ValidationValuesAreCheckedWhenPivDictIsRead)
{
    const std::string sizes = "windowSizes (32 16) [px];\n";
    expectErrorMatching([&] { PivSettings::read(parse(sizes + "validation { normalisedMedian { threshold -1; } }"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 3: .*'threshold' = -1 is outside \\(0, 100\\]$");
    expectErrorMatching([&] { PivSettings::read(parse(sizes + "validation\n{\n normalisedMedian\n {\n  epsilon -0.1 [px];\n }\n}"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 7: .*'epsilon' = -0.1 px is outside \\[0, 100\\] px$");
    PivSettings filled;                          // settings filled in code: the keyword is named
    filled.stdThreshold = std::nan("");
    try
    {
        filled.check();
        ADD_FAILURE() << "a NaN stdThreshold passed check()";
    }
    catch (const Error& e)
    {
        EXPECT_EQ(e.keyword(), "validation/stdThreshold");
    }
    // the median test switched off: its threshold is not used
    EXPECT_NO_THROW(PivSettings::read(parse(sizes + "validation { normalisedMedian { enabled no; threshold -1; } }"), 4e-5, 0.0));
}

// issue 17: each settings error at its own keyword and line, numbers printed compactly
TEST(PivSettingsRead, EachErrorNamesItsOwnKeywordAndLine)
{
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (64 32) [px];\noverlap 1e308;"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 3: .*'overlap' = 1e\\+308 is outside \\[0, 1\\)$");
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (64 32) [px];\n\noverlap -0.25;"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 4: .*'overlap' = -0.25 is outside");
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (64 32) [px];\nvalidation\n{\n"
                                                     "normalisedMedian { neighbourhood 4; }\n}"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 5: keyword 'neighbourhood': median neighbourhood 4 is not"
                        " one of 3, 5");
    expectErrorMatching([] { PivSettings::read(parse("overlap 0.5;\nwindowSizes (32 64) [px];"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 3: keyword 'windowSizes': the pass list grows");
}

TEST(PivSettingsRead, OddWindowsInPixelsAreAnErrorWhileD43WindowsRoundToEven)
{
    expectErrorMatching([] { PivSettings::read(parse("overlap 0.5;\nwindowSizes (64 33 16) [px];"), 4e-5, 0.0); },
                        "^file: system/pivDict at line 3: keyword 'windowSizes': the window of pass 2, 33 px,"
                        " is not an even number of pixels$");
    expectErrorMatching([] { PivSettings::read(parse("windowSizes (64 32.5) [px];"), 4e-5, 0.0); },
                        "pass 2, 32.5 px, is not an even");
    // 2 d43 of 0.875 mm at 0.04 mm/px = 43.75 px -> 44 (documented rounding)
    const PivSettings d43 = PivSettings::read(parse("windowSizes (2 1) [d43];"), 4e-5, 0.875e-3);
    EXPECT_EQ(d43.windowSizes, (std::vector<int>{44, 22}));
}

TEST(PivSettings, WindowLargerThanTheImageIsLocatedAtWindowSizes)
{
    const Dictionary dict = parse("overlap 0.5;\nwindowSizes (128 64) [px];");
    const PivSettings s = PivSettings::read(dict, 4e-5, 0.0);
    try
    {
        s.check(96, 200);
        ADD_FAILURE() << "no error";
    }
    catch (const Error& e)
    {
        EXPECT_EQ(std::string(PivSettings::located(e, dict).what()),
                  "file: system/pivDict at line 3: keyword 'windowSizes': window size 128 px is larger than"
                  " the image (96x200 px)");
    }
}

// issue 17: unknown and misplaced pivDict keywords are errors; every pivDict of the project passes
TEST(PivDictKeywords, UnknownAndMisplacedKeywordsAreErrorsWithTheNearestValidOne)
{
    const std::vector<std::string> known = PivFoamCase::pivDictKeywords();
    expectErrorMatching([&] { parse("windowSize (64 32) [px];").checkKeywords(known); },
                        "^file: system/pivDict at line 2: unknown keyword 'windowSize' in dictionary 'pivDict'"
                        " \\(did you mean 'windowSizes'\\?\\)$");
    expectErrorMatching([&] { parse("windowSizes (64 32) [px];\ninterpolation bicubic;").checkKeywords(known); },
                        "at line 3: unknown keyword 'interpolation' .*did you mean 'deformation/interpolation'");
    expectErrorMatching([&] { parse("windowSizes (64 32) [px];\nfooBar 3;").checkKeywords(known); },
                        "at line 3: unknown keyword 'fooBar' in dictionary 'pivDict' \\(known: .*windowSizes");
    expectErrorMatching([&] { parse("mask { dynamic { treshold 0.1; } }").checkKeywords(known); },
                        "unknown keyword 'treshold' in dictionary 'pivDict/mask/dynamic' .*'threshold'");
    EXPECT_NO_THROW(parse("windowSizes (4 2) [d43]; frames { start 0; end -1; stride 2; }\n"
                          "validation { normalisedMedian no; stdThreshold 0; }\n"
                          "preprocessing { clahe { tileSize 4 [d43]; } highPass yes; }\n"
                          "mask { static \"m.png\"; maskedFraction 0.4; }").checkKeywords(known));
}

TEST(PivDictKeywords, EveryPivDictOfTheProjectIsValid)
{
    const std::filesystem::path top = GF_SOURCE_DIR;
    int checked = 0;
    for (const char* folder : {"cases", "tests"})
    {
        for (const auto& e : std::filesystem::recursive_directory_iterator(top / folder))
        {
            if (e.path().filename() != "pivDict") continue;
            EXPECT_NO_THROW(Dictionary::read(e.path().string()).checkKeywords(PivFoamCase::pivDictKeywords()))
                << e.path();
            ++checked;
        }
    }
    EXPECT_GE(checked, 4);
}

TEST(PivPreprocessing, ClaheHighPassCapAndBackground)
{
    // a dim, low-contrast image with a strong left-right gradient
    cv::Mat img(128, 128, CV_32F);
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x)
            img.at<float>(y, x) = 0.1f + 0.3f * x / 127.0f + 0.02f * ((x / 4 + y / 4) % 2);
    ImagePreprocessor::Settings s;
    s.highPass = true;
    s.highPassSize = 4.0;
    const cv::Mat hp = ImagePreprocessor(s).apply(img);
    // the gradient is gone: left and right halves have the same mean
    EXPECT_NEAR(cv::mean(hp(cv::Rect(16, 16, 32, 96)))[0], cv::mean(hp(cv::Rect(80, 16, 32, 96)))[0], 2e-3);

    ImagePreprocessor::Settings c;
    c.clahe = true;
    c.claheTile = 32;
    const cv::Mat eq = ImagePreprocessor(c).apply(img);
    cv::Scalar m0, s0, m1, s1;
    cv::meanStdDev(img(cv::Rect(40, 40, 32, 32)), m0, s0);
    cv::meanStdDev(eq(cv::Rect(40, 40, 32, 32)), m1, s1);
    EXPECT_GT(s1[0], 3.0 * s0[0]);   // local contrast stretched

    cv::Mat spikes = img.clone();
    spikes.at<float>(10, 10) = 50.0f;
    ImagePreprocessor::Settings k;
    k.intensityCap = true;
    double lo, hi;
    cv::minMaxLoc(ImagePreprocessor(k).apply(spikes), &lo, &hi);
    EXPECT_LT(hi, 1.5);   // median + 2 std (the spike itself inflates the std)
    EXPECT_GT(hi, 0.42);  // the ordinary pixels are untouched

    ImagePreprocessor::Settings b;
    b.background = true;
    ImagePreprocessor bg(b);
    bg.setBackground(img);
    cv::minMaxLoc(bg.apply(img), &lo, &hi);
    EXPECT_EQ(hi, 0.0);

    const Dictionary d = parse("clahe { tileSize 1 [d43]; clipLimit 3; } highPass yes; intensityCap { enabled no; }");
    const ImagePreprocessor r = ImagePreprocessor::read(d, 4e-5, 0.8e-3);
    EXPECT_TRUE(r.settings().clahe);
    EXPECT_EQ(r.settings().claheTile, 20);
    EXPECT_DOUBLE_EQ(r.settings().claheClipLimit, 3.0);
    EXPECT_TRUE(r.settings().highPass);
    EXPECT_FALSE(r.settings().intensityCap);
}

TEST(PivMasks, DynamicThresholdAndStaticImage)
{
    // bright grains below row 40, black above (free surface)
    cv::Mat a(96, 64, CV_32F, cv::Scalar(0.0f));
    for (int y = 40; y < 96; ++y)
        for (int x = 0; x < 64; ++x) a.at<float>(y, x) = ((x / 3 + y / 3) % 2) ? 0.8f : 0.2f;
    PivMaskBuilder::Settings s;
    s.dynamic = true;
    s.threshold = 0.1;
    s.kernel = 5;
    const PivMask m = PivMaskBuilder(s).build(a, a);
    ASSERT_EQ(m.size(), 96u * 64u);
    EXPECT_EQ(m[10 * 64 + 20], 1);      // above the surface
    EXPECT_EQ(m[70 * 64 + 20], 0);      // in the grains, dark gaps included
    EXPECT_EQ(m[70 * 64 + 21], 0);
    EXPECT_TRUE(PivMaskBuilder().build(a, a).empty());

    const auto dir = std::filesystem::path(GF_TEST_TMP) / "pivMasks";
    std::filesystem::create_directories(dir);
    cv::Mat roi(96, 64, CV_8U, cv::Scalar(255));
    roi(cv::Rect(0, 0, 10, 96)).setTo(0);
    cv::imwrite((dir / "roi.png").string(), roi);
    const PivMaskBuilder st = PivMaskBuilder::read(
        parse("static \"roi.png\";"), dir, 4e-5, 0.0);
    const PivMask sm = st.build(a, a);
    EXPECT_EQ(sm[50 * 64 + 5], 1);
    EXPECT_EQ(sm[50 * 64 + 30], 0);
    cv::Mat small(48, 64, CV_32F, cv::Scalar(0.5f));
    expectErrorMatching([&] { st.build(small, small); }, "roi.png.*static mask is 64x96 px");
    expectErrorMatching([&] { PivMaskBuilder::read(parse("static \"none.png\";"), dir, 4e-5, 0.0); },
                        "none.png.*cannot read");
}
