/*---------------------------------------------------------------------------*\
Description
    Unit tests of the side-view renderer (src/imaging/SideViewRenderer,
    CameraView, GrainTexture): sub-pixel centroid of one grain, the depth of
    field cut at 2 d43, occlusion by the grain nearer the wall, and a
    translated frame set recovered by phase correlation.
\*---------------------------------------------------------------------------*/
#include "frames/FrameFile.hpp"
#include "imaging/CameraView.hpp"
#include "imaging/GrainTexture.hpp"
#include "imaging/SideViewRenderer.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <random>

using namespace gf;

namespace
{

constexpr double d43 = 8.754e-4;     // m, flow sand of the paper
constexpr double pixel = 4e-5;       // m/px

CameraView makeView(CameraView::Wall wall, int nx, int nz)
{
    CameraView v;
    v.name = wall == CameraView::Wall::yLow ? "SV1" : "SV2";
    v.wall = wall;
    v.wallY = wall == CameraView::Wall::yLow ? 0.0 : 8.75e-3;
    v.depthOfField = 2.0*d43;
    v.pixelSize = pixel;
    v.x0 = 0.5*pixel;
    v.z0 = 0.5*pixel;
    v.nx = nx;
    v.nz = nz;
    v.frameRate = 1800.0;
    v.d43 = d43;
    return v;
}

void addGrain(Frame& f, float id, double x, double y, double z, double d,
              double vx = 0.0, double vz = 0.0)
{
    f.id.push_back(id);
    f.type.push_back(1.0f);
    f.d.push_back(static_cast<float>(d));
    f.x.push_back(static_cast<float>(x));
    f.y.push_back(static_cast<float>(y));
    f.z.push_back(static_cast<float>(z));
    f.vx.push_back(static_cast<float>(vx));
    f.vy.push_back(0.0f);
    f.vz.push_back(static_cast<float>(vz));
}

//- Intensity-weighted centroid above the background: (column, row)
cv::Point2d centroid(const cv::Mat1f& image, double background)
{
    double sum = 0.0, sc = 0.0, sr = 0.0;
    for (int r = 0; r < image.rows; ++r)
    {
        for (int c = 0; c < image.cols; ++c)
        {
            const double w = image(r, c) - background;
            sum += w;
            sc += w*c;
            sr += w*r;
        }
    }
    return {sc/sum, sr/sum};
}

//- Shift of b relative to a: the peak of their circular cross-correlation
//  c(s) = sum_x a(x) b(x + s), found on the integer grid and then refined on a
//  0.005 px grid by evaluating the DFT-interpolated correlation directly
//  (matrix-multiply DFT upsampling, Guizar-Sicairos et al. 2008). Unlike a
//  3-point fit this has no peak-locking bias, so the test measures the renderer.
cv::Point2d correlationPeak(const cv::Mat& a, const cv::Mat& b)
{
    using Complex = std::complex<double>;
    cv::Mat fa, fb, spectrum, correlation;
    cv::dft(a - cv::mean(a)[0], fa, cv::DFT_COMPLEX_OUTPUT);
    cv::dft(b - cv::mean(b)[0], fb, cv::DFT_COMPLEX_OUTPUT);
    cv::mulSpectrums(fb, fa, spectrum, 0, true);             // FB * conj(FA)
    cv::idft(spectrum, correlation, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
    cv::Point best;
    cv::minMaxLoc(correlation, nullptr, nullptr, nullptr, &best);
    const int rows = a.rows, cols = a.cols;
    const double sx0 = best.x > cols/2 ? best.x - cols : best.x;
    const double sy0 = best.y > rows/2 ? best.y - rows : best.y;

    auto signedFrequency = [](int k, int n) { return k < (n + 1)/2 ? k : k - n; };
    const double step = 0.005;
    const int half = 200;                                    // +-1 px around the integer peak
    const int fine = 2*half + 1;
    std::vector<Complex> partial(static_cast<std::size_t>(rows)*fine);
    for (int ky = 0; ky < rows; ++ky)
    {
        const cv::Vec2d* row = spectrum.ptr<cv::Vec2d>(ky);
        for (int i = 0; i < fine; ++i)
        {
            const double sx = sx0 + (i - half)*step;
            Complex sum = 0.0;
            for (int kx = 0; kx < cols; ++kx)
            {
                const double phase = 2.0*M_PI*signedFrequency(kx, cols)*sx/cols;
                sum += Complex(row[kx][0], row[kx][1])*std::polar(1.0, phase);
            }
            partial[static_cast<std::size_t>(ky)*fine + i] = sum;
        }
    }
    double bestValue = -1e300, bestX = sx0, bestY = sy0;
    for (int j = 0; j < fine; ++j)
    {
        const double sy = sy0 + (j - half)*step;
        std::vector<Complex> factor(rows);
        for (int ky = 0; ky < rows; ++ky)
        {
            factor[ky] = std::polar(1.0, 2.0*M_PI*signedFrequency(ky, rows)*sy/rows);
        }
        for (int i = 0; i < fine; ++i)
        {
            double value = 0.0;
            for (int ky = 0; ky < rows; ++ky)
            {
                value += (factor[ky]*partial[static_cast<std::size_t>(ky)*fine + i]).real();
            }
            if (value > bestValue)
            {
                bestValue = value;
                bestX = sx0 + (i - half)*step;
                bestY = sy;
            }
        }
    }
    return {bestX, bestY};
}

} // namespace


TEST(CameraView, PixelGridMatchesViewInfoConvention)
{
    const CameraView v = makeView(CameraView::Wall::yLow, 100, 50);
    // centre of the bottom-left pixel is the origin; row 0 is the top
    EXPECT_NEAR(v.column(v.x0), 0.0, 1e-12);
    EXPECT_NEAR(v.row(v.z0), 49.0, 1e-12);
    EXPECT_NEAR(v.zOfRow(0.0), v.z0 + 49*pixel, 1e-15);
    EXPECT_NEAR(v.xOfColumn(v.column(1.234e-3)), 1.234e-3, 1e-15);
    const CameraView w = makeView(CameraView::Wall::yHigh, 100, 50);
    EXPECT_NEAR(w.distanceFromWall(8.75e-3 - 1e-3), 1e-3, 1e-15);
    EXPECT_NEAR(v.distanceFromWall(1e-3), 1e-3, 1e-15);
    EXPECT_NE(w.viewInfoText().find("wall            yHigh 0.00875 [m];"), std::string::npos)
        << w.viewInfoText();
}


TEST(SideViewRenderer, SingleGrainCentroidAtSubPixelPosition)
{
    const CameraView view = makeView(CameraView::Wall::yLow, 64, 56);
    const RenderOptions options;
    const SideViewRenderer renderer(options);
    const double positions[][2] = {{30.37, 20.81}, {25.5, 33.5}, {33.13, 27.02}, {29.0, 25.0}};
    for (const auto& pos : positions)
    {
        const double column = pos[0], row = pos[1];
        Frame f;
        addGrain(f, 7, view.xOfColumn(column), 0.6*d43, view.zOfRow(row), d43);
        const SideViewImage image = renderer.render(f, view, 0.0, 0, false);
        ASSERT_EQ(image.drawn, 1);
        const cv::Point2d c = centroid(image.intensity, options.background);
        EXPECT_NEAR(c.x, column, 0.05) << "column " << column;
        EXPECT_NEAR(c.y, row, 0.05) << "row " << row;
        // quantised to 8 bits it still holds
        cv::Mat1f back;
        SideViewRenderer::quantise(image.intensity, 8).convertTo(back, CV_32F, 1.0/255.0);
        const cv::Point2d q = centroid(back, std::round(options.background*255.0)/255.0);
        EXPECT_NEAR(q.x, column, 0.05);
        EXPECT_NEAR(q.y, row, 0.05);
    }
}


TEST(SideViewRenderer, ShadingIsAmbientPlusLambertFromTheCamera)
{
    const CameraView view = makeView(CameraView::Wall::yLow, 64, 64);
    RenderOptions options;
    options.supersampling = 1;
    const SideViewRenderer renderer(options);
    Frame f;
    addGrain(f, 1, view.xOfColumn(32.0), 0.5*d43, view.zOfRow(32.0), 40*pixel);   // radius 20 px
    const SideViewImage image = renderer.render(f, view, 0.0, 0, false);
    EXPECT_NEAR(image.intensity(32, 32), options.ambient + options.diffuse, 1e-5);
    // 12 px from the centre: n.L = sqrt(1 - (12/20)^2) = 0.8
    EXPECT_NEAR(image.intensity(32, 44), options.ambient + 0.8*options.diffuse, 1e-5);
    EXPECT_NEAR(image.intensity(20, 32), options.ambient + 0.8*options.diffuse, 1e-5);
    EXPECT_NEAR(image.intensity(2, 2), options.background, 1e-6);
}


TEST(SideViewRenderer, DepthOfFieldCutAtTwoD43)
{
    const RenderOptions options;
    const SideViewRenderer renderer(options);
    for (CameraView::Wall wall : {CameraView::Wall::yLow, CameraView::Wall::yHigh})
    {
        const CameraView view = makeView(wall, 48, 48);
        const double sign = wall == CameraView::Wall::yLow ? 1.0 : -1.0;
        for (double distance : {1.9, 2.1})
        {
            Frame f;
            addGrain(f, 3, view.xOfColumn(24.0), view.wallY + sign*distance*d43, view.zOfRow(24.0), d43);
            const SideViewImage image = renderer.render(f, view, 0.0, 0, false);
            double maxValue = 0.0;
            cv::minMaxLoc(image.intensity, nullptr, &maxValue);
            if (distance < 2.0)
            {
                EXPECT_EQ(image.drawn, 1) << CameraView::wallName(wall);
                EXPECT_GT(maxValue, options.background + 0.5) << CameraView::wallName(wall);
            }
            else
            {
                EXPECT_EQ(image.drawn, 0) << CameraView::wallName(wall);
                EXPECT_NEAR(maxValue, options.background, 1e-6) << CameraView::wallName(wall);
            }
        }
    }
}


TEST(SideViewRenderer, GrainNearerTheWallIsOnTop)
{
    const RenderOptions options;
    const SideViewRenderer renderer(options);
    const CameraView view = makeView(CameraView::Wall::yLow, 64, 48);
    const double radiusPx = 0.5*d43/pixel;          // ~10.9 px
    const double colA = 20.0, colB = 26.0, row = 24.0;
    const int probe = 24;                           // 4 px from A, 2 px from B
    const double shadeA = options.ambient + options.diffuse*std::sqrt(1.0 - 16.0/(radiusPx*radiusPx));
    const double shadeB = options.ambient + options.diffuse*std::sqrt(1.0 - 4.0/(radiusPx*radiusPx));
    ASSERT_GT(shadeB - shadeA, 0.03);

    for (bool aNearer : {true, false})
    {
        Frame f;
        addGrain(f, 1, view.xOfColumn(colA), (aNearer ? 0.55 : 1.6)*d43, view.zOfRow(row), d43, 0.1, 0.0);
        addGrain(f, 2, view.xOfColumn(colB), (aNearer ? 1.6 : 0.55)*d43, view.zOfRow(row), d43, 0.2, 0.0);
        const SideViewImage image = renderer.render(f, view, 0.0, 0, true);
        const std::size_t k = static_cast<std::size_t>(row)*view.nx + probe;
        EXPECT_EQ(image.truthId[k], aNearer ? 1.0f : 2.0f);
        EXPECT_FLOAT_EQ(image.truthVx[k], aNearer ? 0.1f : 0.2f);
        EXPECT_NEAR(image.intensity(static_cast<int>(row), probe), aNearer ? shadeA : shadeB, 0.01);
    }
}


TEST(SideViewRenderer, TruthIsNanOutsideGrains)
{
    const CameraView view = makeView(CameraView::Wall::yLow, 40, 40);
    const SideViewRenderer renderer{RenderOptions()};
    Frame f;
    addGrain(f, 5, view.xOfColumn(20.0), 0.5*d43, view.zOfRow(20.0), d43, 0.3, -0.1);
    const SideViewImage image = renderer.render(f, view, 0.0, 0, true);
    EXPECT_TRUE(std::isnan(image.truthVx[0]));
    EXPECT_EQ(image.truthId[0], -1.0f);
    const std::size_t centre = 20*40 + 20;
    EXPECT_FLOAT_EQ(image.truthVx[centre], 0.3f);
    EXPECT_FLOAT_EQ(image.truthVz[centre], -0.1f);
}


TEST(SideViewRenderer, NonFiniteGrainsAreSkipped)
{
    const CameraView view = makeView(CameraView::Wall::yLow, 40, 40);
    const SideViewRenderer renderer{RenderOptions()};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Frame f;
    addGrain(f, 1, nan, 0.5*d43, view.zOfRow(20.0), d43);
    addGrain(f, 2, view.xOfColumn(20.0), nan, view.zOfRow(20.0), d43);
    addGrain(f, 3, view.xOfColumn(20.0), 0.5*d43, nan, d43);
    addGrain(f, 4, view.xOfColumn(20.0), 0.5*d43, view.zOfRow(20.0), nan);
    addGrain(f, 5, view.xOfColumn(20.0), 0.5*d43, view.zOfRow(20.0), d43, nan, 0.0);
    const SideViewImage image = renderer.render(f, view, 40*pixel, 0, true);
    EXPECT_EQ(image.drawn, 0);
    double maxValue = 0.0;
    cv::minMaxLoc(image.intensity, nullptr, &maxValue);
    EXPECT_NEAR(maxValue, RenderOptions().background, 1e-6);
}


TEST(SideViewRenderer, PeriodicGrainDrawnAtBothEnds)
{
    CameraView view = makeView(CameraView::Wall::yLow, 50, 40);
    const double period = 50*pixel;
    const SideViewRenderer renderer{RenderOptions()};
    Frame f;
    addGrain(f, 1, 0.5*pixel, 0.5*d43, view.zOfRow(20.0), d43);   // centre on column 0
    const SideViewImage periodic = renderer.render(f, view, period, 0, false);
    const SideViewImage open = renderer.render(f, view, 0.0, 0, false);
    EXPECT_GT(periodic.intensity(20, 49), 0.5);      // the copy one period to the right
    EXPECT_NEAR(open.intensity(20, 49), RenderOptions().background, 1e-6);
    EXPECT_EQ(periodic.drawn, 1);

    // unwrapped coordinates, several periods away, give the same picture
    Frame far = f;
    far.x[0] = static_cast<float>(f.x[0] + 3*period);
    EXPECT_LT(cv::norm(renderer.render(far, view, period, 0, false).intensity, periodic.intensity,
                       cv::NORM_INF), 1e-3);
    far.x[0] = static_cast<float>(f.x[0] - 2*period);
    EXPECT_LT(cv::norm(renderer.render(far, view, period, 0, false).intensity, periodic.intensity,
                       cv::NORM_INF), 1e-3);
}


TEST(SideViewRenderer, TranslatedFrameRecoveredByPhaseCorrelation)
{
    const CameraView view = makeView(CameraView::Wall::yLow, 160, 128);
    const SideViewRenderer renderer{RenderOptions()};
    // grains kept 30 px inside the picture, so both images hold the whole scene and
    // the circular cross-correlation peaks exactly at the shift for an ideal renderer
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> ux(30*pixel, 130*pixel), uz(30*pixel, 98*pixel),
        uy(0.5*d43, 1.9*d43), ud(0.6*d43, 1.2*d43);
    Frame a;
    for (int i = 0; i < 150; ++i)
    {
        addGrain(a, static_cast<float>(i), ux(rng), uy(rng), uz(rng), ud(rng));
    }
    const double shifts[][2] = {{3.3, 1.7}, {-2.45, 0.6}, {0.0, -4.2}};   // (dx, dz) px
    for (const auto& shift : shifts)
    {
        Frame b = a;
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            b.x[i] = static_cast<float>(a.x[i] + shift[0]*pixel);
            b.z[i] = static_cast<float>(a.z[i] + shift[1]*pixel);
        }
        cv::Mat imageA, imageB;
        renderer.render(a, view, 0.0, 0, false).intensity.convertTo(imageA, CV_64F);
        renderer.render(b, view, 0.0, 1, false).intensity.convertTo(imageB, CV_64F);
        // z up is row down: a +dz shift moves the picture up by dz rows
        const cv::Point2d found = correlationPeak(imageA, imageB);
        EXPECT_NEAR(found.x, shift[0], 0.05) << "dx " << shift[0];
        EXPECT_NEAR(found.y, -shift[1], 0.05) << "dz " << shift[1];
        // OpenCV's phase correlation agrees, within its own peak-locking bias (~0.06 px here)
        const cv::Point2d phase = cv::phaseCorrelate(imageA, imageB);
        EXPECT_NEAR(phase.x, shift[0], 0.15);
        EXPECT_NEAR(phase.y, -shift[1], 0.15);
    }
}


TEST(SideViewRenderer, RealismOptionsAreDeterministicAndOffByDefault)
{
    const CameraView view = makeView(CameraView::Wall::yLow, 48, 48);
    Frame f;
    addGrain(f, 11, view.xOfColumn(24.0), 0.5*d43, view.zOfRow(24.0), d43, 0.5, 0.0);
    const SideViewImage plain = SideViewRenderer(RenderOptions()).render(f, view, 0.0, 0, false);

    RenderOptions rich;
    rich.albedoSpread = 0.2;
    rich.textureAmplitude = 0.4;
    rich.textureSize = 0.15*d43;
    rich.noiseSigma = 0.01;
    rich.exposureTime = 1e-4;   // 0.5 m/s * 1e-4 s = 1.25 px of blur
    const SideViewRenderer richRenderer(rich);
    const SideViewImage r1 = richRenderer.render(f, view, 0.0, 3, false);
    const SideViewImage r2 = richRenderer.render(f, view, 0.0, 3, false);
    const SideViewImage r3 = richRenderer.render(f, view, 0.0, 4, false);
    EXPECT_EQ(cv::norm(r1.intensity, r2.intensity, cv::NORM_INF), 0.0);   // reproducible
    EXPECT_GT(cv::norm(r1.intensity, r3.intensity, cv::NORM_INF), 0.0);   // noise differs per image
    EXPECT_GT(cv::norm(plain.intensity, r1.intensity, cv::NORM_L2), 0.1);

    // background noise has the requested standard deviation
    cv::Scalar mean, stddev;
    cv::meanStdDev(r1.intensity(cv::Rect(0, 0, 48, 6)), mean, stddev);
    EXPECT_NEAR(stddev[0], 0.01, 0.002);
    EXPECT_NEAR(mean[0], rich.background, 0.003);

    // the texture moves with the grain: a grain shifted by whole pixels gives the same picture shifted
    RenderOptions textured;
    textured.textureAmplitude = 0.5;
    textured.textureSize = 0.1*d43;
    const SideViewRenderer texRenderer(textured);
    Frame g = f;
    g.x[0] = static_cast<float>(g.x[0] + 5*pixel);
    const cv::Mat1f t0 = texRenderer.render(f, view, 0.0, 0, false).intensity;
    const cv::Mat1f t1 = texRenderer.render(g, view, 0.0, 0, false).intensity;
    EXPECT_LT(cv::norm(t0(cv::Rect(0, 0, 40, 48)), t1(cv::Rect(5, 0, 40, 48)), cv::NORM_INF), 2e-3);
    const cv::Mat1f flat = SideViewRenderer(RenderOptions()).render(f, view, 0.0, 0, false).intensity;
    EXPECT_GT(cv::norm(t0, flat, cv::NORM_INF), 0.05);
}


TEST(GrainTexture, AlbedoSpreadHasTheRequestedStandardDeviation)
{
    RenderOptions options;
    options.albedoSpread = 0.1;
    const GrainTexture texture(options);
    double sum = 0.0, sum2 = 0.0;
    const int n = 20000;
    for (int id = 0; id < n; ++id)
    {
        const double a = texture.albedo(static_cast<std::uint64_t>(id));
        sum += a;
        sum2 += a*a;
    }
    const double mean = sum/n, sd = std::sqrt(sum2/n - mean*mean);
    EXPECT_NEAR(mean, 1.0, 0.005);
    EXPECT_NEAR(sd, 0.1, 0.005);
    EXPECT_EQ(texture.albedo(17), texture.albedo(17));
    EXPECT_EQ(GrainTexture(RenderOptions()).albedo(17), 1.0);
}
