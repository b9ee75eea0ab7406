/*---------------------------------------------------------------------------*\
Description
    Case-level tests of the trackBoundary stage (src/boundary/TrackBoundary)
    on hand-made cases under GF_TEST_TMP: PIV fields written with gf::VtiImage
    whose column profile has known zone tops that move with time (erosion then
    deposition), a quiescent first field with the air masked (flag 2) that
    gives the initial bed level; zones.dat, the map data and the gnuplot
    script; DEM-truth frames; a column wider than the field and a threshold
    <= 0 as errors. Also BoundaryTracker's erosion depth and flow thickness.
\*---------------------------------------------------------------------------*/
#include "boundary/BoundaryTracker.hpp"
#include "boundary/DemColumn.hpp"
#include "boundary/PivColumn.hpp"
#include "boundary/TrackBoundary.hpp"
#include "boundary/ZoneClassifier.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/VtkWriter.hpp"
#include "frames/FrameFile.hpp"

#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <random>

using namespace gf;

namespace
{
constexpr double d43 = 8.754e-4;           // m
constexpr double pixelSize = 4e-5;         // m
constexpr double frameRate = 1800.0;       // Hz
constexpr double scale = pixelSize*frameRate;
constexpr double spacing = 0.25*d43;
constexpr int nx = 100;                    // 25 d43 wide
constexpr int nz = 100;                    // 25 d43 high
constexpr double bedLevel = 16.0*d43;      // initial bed surface

// px/frame: creeping substrate, exponential buffer 4 d43 thick, Bagnold-like flow, gaseous decay
double velocity(double z, double substrateTop, double flowTop)
{
    const double z1 = substrateTop, z2 = substrateTop + 4*d43, H = flowTop;
    if (z < z1) return 0.001;
    const double amplitude = 0.2, length = 1.5*d43;
    if (z < z2) return 0.001 + amplitude*(std::exp((z - z1)/length) - 1.0);
    const double u2 = 0.001 + amplitude*(std::exp((z2 - z1)/length) - 1.0);
    const double slope = amplitude*std::exp((z2 - z1)/length)/length, depth = H - z2;
    if (z <= H) return u2 + slope*(2.0/3.0)*depth*(1.0 - std::pow(1.0 - (z - z2)/depth, 1.5));
    return (u2 + slope*(2.0/3.0)*depth)*std::exp(-(z - H)/d43);
}

struct Frame0
{
    double time, substrateTop, flowTop;   // flowTop <= 0: no flow (quiescent bed)
};

void writeField(const fs::path& file, const Frame0& f, std::mt19937& rng)
{
    std::normal_distribution<double> noise(0.0, 0.02);   // px/frame per vector (Thielicke & Stamhuis 2014)
    std::vector<float> u(nx*nz), w(nx*nz), flag(nx*nz), Ux(nx*nz), Uz(nx*nz);
    for (int j = 0; j < nz; ++j)
    {
        const double z = 0.5*spacing + j*spacing;
        for (int i = 0; i < nx; ++i)
        {
            const std::size_t k = std::size_t(j)*nx + i;
            const bool air = f.flowTop <= 0 ? z > bedLevel : z > f.flowTop + 3*d43;
            const double v = air ? 0.0 : (f.flowTop <= 0 ? 0.0 : velocity(z, f.substrateTop, f.flowTop)) + noise(rng);
            u[k] = float(v); w[k] = float(air ? 0.0 : noise(rng));
            flag[k] = air ? 2.0f : 0.0f;
            Ux[k] = float(v*scale); Uz[k] = float(w[k]*scale);
        }
    }
    VtiImage image(nx, nz, {0.5*spacing, 0.5*spacing}, {spacing, spacing});
    image.addField("u", u);
    image.addField("w", w);
    image.addVectorField("U", Ux, Uz);
    image.addField("flag", flag);
    image.write(file);
}

const std::vector<Frame0> history
{
    {0.00, bedLevel, 0.0},            // before the front
    {0.05, 15.0*d43, 21.0*d43},
    {0.10, 12.5*d43, 20.0*d43},       // deepest scour
    {0.15, 13.5*d43, 20.5*d43},
    {0.20, 15.0*d43, 21.5*d43},       // redeposition
};

fs::path makeCase(const std::string& name, const std::string& postProcessDict)
{
    const fs::path dir = fs::path(GF_TEST_TMP) / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "dem");
    fs::create_directories(dir / "images" / "SV1");
    fs::create_directories(dir / "piv" / "SV1");
    atomicWriteText(dir / "dem" / "chuteGeometry",
                    "xLength 8.75e-3 [m]; yLow 0 [m]; yHigh 8.75e-3 [m]; baseTop 1.2e-3 [m];\n"
                    "periodic no; flowD43 8.754e-4 [m];\n");
    atomicWriteText(dir / "images" / "SV1" / "viewInfo",
                    "pixelSize 4e-5 [m]; origin (0 0) [m]; nx 547; nz 547; frameRate 1800 [Hz];\n");
    atomicWriteText(dir / "system" / "postProcessDict", postProcessDict);
    std::mt19937 rng(11);
    std::vector<std::pair<double, std::string>> pvd;
    for (std::size_t n = 0; n < history.size(); ++n)
    {
        char file[32];
        std::snprintf(file, sizeof file, "%06zu.vti", n*90);
        writeField(dir / "piv" / "SV1" / file, history[n], rng);
        pvd.emplace_back(history[n].time, file);
    }
    writePvd(dir / "piv" / "SV1" / "piv.pvd", pvd);
    return dir;
}

} // namespace


TEST(BoundaryTracker, erosionDepthAndFlowThickness)
{
    BoundaryTracker tracker(0.02);
    ZoneProfile a;
    a.hasFlow = true; a.substrateTop = 0.015; a.bufferTop = 0.017; a.flowTop = 0.03;
    ZoneProfile b = a;
    b.substrateTop = 0.021;
    tracker.add(1.0, a);
    tracker.add(2.0, b);
    EXPECT_NEAR(tracker.erosionDepth(0), 0.005, 1e-15);
    EXPECT_NEAR(tracker.erosionDepth(1), -0.001, 1e-15);   // deposition above the initial level
    EXPECT_NEAR(tracker.maxErosionDepth(), 0.005, 1e-15);
    const DatTable t = tracker.table();
    EXPECT_NEAR(t.column("flowThickness")[0], 0.015, 1e-15);
    EXPECT_NEAR(t.column("flowThickness")[1], 0.009, 1e-15);
    EXPECT_EQ(t.commentValue("initialBedLevel"), "0.02 [m]");
    EXPECT_THROW(tracker.add(2.0, a), Error);   // time must increase
}

TEST(TrackBoundary, pivCaseZonesFollowTheKnownBoundary)
{
    const fs::path dir = makeCase("trackBoundaryPiv",
        "boundary { threshold 0.025 [px/frame]; columnWidth 23 [d43]; }\n");
    CaseTree tree(dir);
    const TrackBoundary stage(tree);
    EXPECT_EQ(stage.frames(), history.size());
    EXPECT_NEAR(stage.columnWidth(), 23*d43, 1e-12);
    EXPECT_NEAR(stage.threshold(), 0.025*scale, 1e-15);
    const BoundaryTracker tracker = stage.run();

    // initial bed level: the substrate top of the quiescent first field, the top row of data
    EXPECT_NEAR(tracker.initialBedLevel(), bedLevel, 0.5*d43);
    const DatTable zones = DatTable::read(dir / "postProcessing" / "trackBoundary" / "zones.dat");
    ASSERT_EQ(zones.rows(), history.size());
    const auto substrate = zones.column("substrateTop"), buffer = zones.column("bufferTop");
    const auto flowTop = zones.column("flowTop"), erosion = zones.column("erosionDepth");
    const auto hasFlow = zones.column("hasFlow"), hasBuffer = zones.column("hasBuffer");
    const auto thickness = zones.column("flowThickness"), vf = zones.column("flowVelocity");
    EXPECT_EQ(hasFlow[0], 0.0);
    EXPECT_EQ(thickness[0], 0.0);
    for (std::size_t n = 1; n < history.size(); ++n)
    {
        SCOPED_TRACE("frame " + std::to_string(n));
        EXPECT_EQ(hasFlow[n], 1.0);
        EXPECT_EQ(hasBuffer[n], 1.0);
        EXPECT_NEAR(zones.column("time")[n], history[n].time, 1e-9);
        EXPECT_NEAR(substrate[n]/d43, history[n].substrateTop/d43, 0.5);
        EXPECT_NEAR(buffer[n]/d43, history[n].substrateTop/d43 + 4.0, 0.5);
        EXPECT_NEAR(flowTop[n]/d43, history[n].flowTop/d43, 0.5);
        EXPECT_NEAR(erosion[n], tracker.initialBedLevel() - substrate[n], 1e-12);
        EXPECT_NEAR(thickness[n], flowTop[n] - substrate[n], 1e-12);
        EXPECT_GT(vf[n], 1.0*scale);   // several px/frame in the flow
    }
    EXPECT_NEAR(tracker.maxErosionDepth()/d43, (bedLevel - 12.5*d43)/d43, 0.75);
    EXPECT_GT(tracker.bufferFraction(0.9), 0.99);

    const std::string map = readTextFile(dir / "postProcessing" / "trackBoundary" / "velocityMap.dat");
    EXPECT_NE(map.find("# time [s]   z [m]   u [m/s]   T [m^2/s^2]"), std::string::npos);
    const std::string script = readTextFile(dir / "postProcessing" / "trackBoundary" / "trackBoundary.gp");
    EXPECT_NE(script.find("set logscale cb"), std::string::npos);
    EXPECT_NE(script.find("lc rgb 'blue'"), std::string::npos);
    EXPECT_NE(script.find("lc rgb 'yellow'"), std::string::npos);
    EXPECT_NE(script.find("dt 2"), std::string::npos);
}

TEST(TrackBoundary, givenInitialBedLevelIsTheErosionDatum)
{
    const fs::path dir = makeCase("trackBoundaryBed", "boundary { initialBedLevel 0.02 [m]; }\n");
    CaseTree tree(dir);
    const BoundaryTracker tracker = TrackBoundary(tree).run();
    EXPECT_DOUBLE_EQ(tracker.initialBedLevel(), 0.02);
    EXPECT_NEAR(tracker.erosionDepth(2)/d43, (0.02 - 12.5*d43)/d43, 0.5);
}

TEST(TrackBoundary, pivColumnProfileAveragesTheValidVectorsOfTheColumn)
{
    const fs::path dir = fs::path(GF_TEST_TMP) / "pivColumn";
    fs::create_directories(dir);
    // u = i (column index) in px/frame; row 3 masked except at i = 50
    std::vector<float> u(nx*nz), flag(nx*nz, 0.0f);
    for (int j = 0; j < nz; ++j) for (int i = 0; i < nx; ++i) u[std::size_t(j)*nx + i] = float(i);
    for (int i = 0; i < nx; ++i) if (i != 50) flag[3*nx + i] = 2.0f;
    VtiImage image(nx, nz, {0.5*spacing, 0.5*spacing}, {spacing, spacing});
    image.addField("u", u);
    image.addField("w", std::vector<float>(nx*nz, 0.0f));
    image.addField("flag", flag);
    image.write(dir / "f.vti");
    // 11 vectors (i = 45..55) around x = 50.5 spacing
    const PivColumn column(10.5*spacing, 50.5*spacing, scale);
    const VelocityProfile p = column.sample(dir / "f.vti");
    ASSERT_EQ(p.size(), std::size_t(nz));
    EXPECT_NEAR(p.z[0], 0.5*spacing, 1e-12);
    EXPECT_NEAR(p.z[10] - p.z[9], spacing, 1e-12);
    EXPECT_NEAR(p.u[0], 50.0*scale, 1e-9);
    EXPECT_NEAR(p.u[3], 50.0*scale, 1e-9);       // only the valid vector
    EXPECT_TRUE(std::isnan(p.sigma[3]));
    EXPECT_NEAR(p.T[0], 0.5*11.0*scale*scale, 1e-9);   // var of 45..55 = 11
}

TEST(TrackBoundary, pivColumnUsesOnlyMeasuredVectors)
{
    // flag 1 (replaced by interpolation) is not data: granularProfiles uses flag 0 only
    const fs::path dir = fs::path(GF_TEST_TMP) / "pivColumnReplaced";
    fs::create_directories(dir);
    std::vector<float> u(nx*nz, 1.0f), flag(nx*nz, 0.0f);
    for (int i = 45; i <= 49; ++i)
    {
        u[2*nx + i] = 9.0f;       // row 2: five replaced vectors far from the measured ones
        flag[2*nx + i] = 1.0f;
    }
    for (int i = 45; i <= 55; ++i) flag[4*nx + i] = 1.0f;   // row 4: only replaced vectors
    VtiImage image(nx, nz, {0.5*spacing, 0.5*spacing}, {spacing, spacing});
    image.addField("u", u);
    image.addField("w", std::vector<float>(nx*nz, 0.0f));
    image.addField("flag", flag);
    image.write(dir / "f.vti");
    const VelocityProfile p = PivColumn(10.5*spacing, 50.5*spacing, scale).sample(dir / "f.vti");
    EXPECT_NEAR(p.u[2], 1.0*scale, 1e-9);      // 6 measured vectors of 1 px/frame, not (5*9 + 6)/11
    EXPECT_NEAR(p.T[2], 0.0, 1e-12);
    EXPECT_TRUE(std::isnan(p.u[4]));           // no measured vector: no data
}

TEST(TrackBoundary, pivColumnRefusesADamagedField)
{
    // the one PIV field reader (gf::PivField, as granularProfiles): a vector flagged valid
    // without a finite velocity is a damaged field, named, not a quiet gap in the profile
    const fs::path dir = fs::path(GF_TEST_TMP) / "pivColumnDamaged";
    fs::create_directories(dir);
    std::vector<float> u(nx*nz, 1.0f), w(nx*nz, 0.0f), flag(nx*nz, 0.0f);
    u[3*nx + 50] = std::numeric_limits<float>::quiet_NaN();
    VtiImage image(nx, nz, {0.5*spacing, 0.5*spacing}, {spacing, spacing});
    image.addField("u", u);
    image.addField("w", w);
    image.addField("flag", flag);
    image.write(dir / "f.vti");
    try
    {
        PivColumn(10.5*spacing, 50.5*spacing, scale).sample(dir / "f.vti");
        FAIL() << "no error for a NaN flagged valid";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("f.vti"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("flagged valid (0) but have a non-finite u or w, the first at "
                                             "i = 50, j = 3"), std::string::npos) << e.what();
    }
}

TEST(TrackBoundary, columnWiderThanTheImageIsAnError)
{
    const fs::path dir = makeCase("trackBoundaryWide", "boundary { columnWidth 30 [d43]; }\n");
    CaseTree tree(dir);
    const TrackBoundary stage(tree);
    try
    {
        stage.run();
        FAIL() << "no error for a 30 d43 column in a 25 d43 field";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("wider than the PIV field"), std::string::npos) << e.what();
    }
    // a field whose column holds no data is left out, and named
    const fs::path empty = dir / "piv" / "SV1" / "000900.vti";
    {
        std::vector<float> u(nx*nz, 0.0f), flag(nx*nz, 2.0f);
        VtiImage image(nx, nz, {0.5*spacing, 0.5*spacing}, {spacing, spacing});
        image.addField("u", u);
        image.addField("w", u);
        image.addField("flag", flag);
        image.write(empty);
    }
    writePvd(dir / "piv" / "SV1" / "piv.pvd", {{0.0, "000000.vti"}, {0.05, "000090.vti"}, {0.3, "000900.vti"}});
    atomicWriteText(dir / "system" / "postProcessDict", "boundary { }\n");
    std::vector<fs::path> skipped;
    const BoundaryTracker tracker = TrackBoundary(CaseTree(dir)).run({}, &skipped);
    EXPECT_EQ(tracker.frames(), 2u);
    ASSERT_EQ(skipped.size(), 1u);
    EXPECT_EQ(skipped[0], empty);

    // and a column that leaves the field
    EXPECT_THROW(PivColumn(23*d43, 1.0*d43, scale).sample(dir / "piv" / "SV1" / "000000.vti"), Error);
}

TEST(TrackBoundary, thresholdNotPositiveIsAnError)
{
    for (const char* value : {"0 [px/frame]", "-0.025 [px/frame]"})
    {
        const fs::path dir = makeCase("trackBoundaryThreshold",
                                      std::string("boundary { threshold ") + value + "; }\n");
        CaseTree tree(dir);
        try
        {
            TrackBoundary stage(tree);
            FAIL() << "no error for threshold " << value;
        }
        catch (const Error& e)
        {
            EXPECT_NE(std::string(e.what()).find("px/frame is outside (0, 1000] px/frame"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("postProcessDict"), std::string::npos) << e.what();
        }
    }
}

TEST(TrackBoundary, demTruthFramesOfAnErodingBed)
{
    const fs::path dir = fs::path(GF_TEST_TMP) / "trackBoundaryDem";
    fs::remove_all(dir);
    fs::create_directories(dir / "dem" / "frames");
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    atomicWriteText(dir / "dem" / "chuteGeometry", "flowD43 8.754e-4 [m];\n");
    atomicWriteText(dir / "constant" / "cameraProperties", "pixelSize 4e-5 [m]; frameRate 1800 [Hz];\n");
    atomicWriteText(dir / "system" / "postProcessDict",
                    "boundary { source dem; columnWidth 10 [d43]; binHeight 0.5 [d43]; }\n");
    // A lattice of grains 0.5 d43 apart up to 16 d43 (the bed), moving with the
    // synthetic profile in frame 1
    std::mt19937 rng(2);
    std::normal_distribution<double> jitter(0.0, 0.02);
    for (int n = 0; n < 2; ++n)
    {
        Frame f;
        f.index = n;
        f.time = 0.1*n;
        f.box = {0.0, 20*d43, 0.0, 5*d43, 0.0, 30*d43};
        const double top = n == 0 ? bedLevel : 21.0*d43;
        for (double z = 0.25*d43; z < top; z += 0.5*d43)
        {
            for (double x = 0.25*d43; x < 20*d43; x += 0.5*d43)
            {
                const double u = n == 0 ? 0.0 : velocity(z, 12.5*d43, 21.0*d43)*(1.0 + jitter(rng));
                f.id.push_back(float(f.id.size())); f.type.push_back(1.0f); f.d.push_back(float(0.5*d43));
                f.x.push_back(float(x)); f.y.push_back(float(2*d43)); f.z.push_back(float(z));
                f.vx.push_back(float(u*scale)); f.vy.push_back(0.0f); f.vz.push_back(0.0f);
            }
        }
        writeFrame(dir / "dem" / "frames" / frameFileName(n), f);
    }
    CaseTree tree(dir);
    const BoundaryTracker tracker = TrackBoundary(tree).run();
    ASSERT_EQ(tracker.frames(), 2u);
    EXPECT_NEAR(tracker.initialBedLevel()/d43, 16.0, 0.5);
    EXPECT_FALSE(tracker.zones()[0].hasFlow);
    ASSERT_TRUE(tracker.zones()[1].hasFlow);
    EXPECT_TRUE(tracker.zones()[1].hasBuffer);
    EXPECT_NEAR(tracker.zones()[1].substrateTop/d43, 12.5, 0.5);
    EXPECT_NEAR(tracker.zones()[1].bufferTop/d43, 16.5, 0.5);
    EXPECT_NEAR(tracker.erosionDepth(1)/d43, 3.5, 0.75);

    // a DEM column wider than the domain
    atomicWriteText(dir / "system" / "postProcessDict", "boundary { source dem; columnWidth 23 [d43]; }\n");
    EXPECT_THROW(TrackBoundary(CaseTree(dir)).run(), Error);
}
