/*---------------------------------------------------------------------------*\
Description
    Writes a synthetic case with known answers for granularProfiles and
    calibratePIV, and checks their output against those answers.

    DEM frames (200 Hz, 2.5 s): polydisperse particles (d 0.6-1.2 mm) placed at
    random in a 10 x 10 x 10 d43 box above baseTop, vx = U(z) + N(0, sx),
    vy = N(0, sy), vz = N(0, sz), U(z) linear in height; U ramps up from 0 over
    the first 0.5 s, then stays (steady from 0.5 s). A frozen base layer (type
    2) below baseTop. So T2D = (sx^2 + sz^2)/2, T3D = (sx^2 + sy^2 + sz^2)/3.

    PIV fields of SV1 (one per frame): u = (U(z) + N(0, sx/sqrt(k)))/(px/frame
    in m/s), w likewise, so that T_PIV = T2D/k with k = 1.4; 10 % of vectors are
    flagged 1 or 2 with wild values (must be ignored); the two rows of bin 5
    are all flag 2 (that bin must be nan, and skipped by calibratePIV).

Usage
    makeProfilesCase make CASE
    makeProfilesCase check CASE      (exit 1 with a message when a number is off)
    makeProfilesCase checkCalibration CASE
\*---------------------------------------------------------------------------*/
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/VtkWriter.hpp"
#include "frames/FrameFile.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>

using namespace gf;

namespace
{

constexpr double d43 = 8.754e-4;
constexpr double baseTop = 1.2e-3;
constexpr double length = 10*d43;
constexpr double frameRate = 200.0;
constexpr double pixelSize = 4e-5;
constexpr double endTime = 2.5;
constexpr double rampTime = 0.5;   // on an interval edge, so the window holds no ramp
constexpr double sx = 0.05, sy = 0.02, sz = 0.04;
constexpr double k = 1.4;
constexpr int particles = 1200;
constexpr std::size_t maskedBin = 5;   //!< every PIV vector of this bin is masked

double steadyVelocity(double zAbove) { return 0.2 + 60.0*zAbove; }
double ramp(double t) { return t < rampTime ? t/rampTime : 1.0; }

const char* header(const char* object)
{
    static std::string s;
    s = std::string("FoamFile\n{\n    format ascii;\n    class dictionary;\n    object ")
      + object + ";\n}\n";
    return s.c_str();
}

void make(const fs::path& dir)
{
    fs::create_directories(dir/"dem"/"frames");
    fs::create_directories(dir/"images"/"SV1");
    fs::create_directories(dir/"piv"/"SV1");
    fs::create_directories(dir/"constant");
    fs::create_directories(dir/"system");
    std::ostringstream g;
    g << header("chuteGeometry") << "xLength " << length << " [m];\nyLow 0 [m];\nyHigh " << length
      << " [m];\nbaseTop " << baseTop << " [m];\nperiodic yes;\nflowD43 " << d43
      << " [m];\nflowD32 8.147e-4 [m];\nbaseD43 1.0635e-3 [m];\ndensity 2650 [kg/m^3];\n";
    atomicWriteText(dir/"dem"/"chuteGeometry", g.str());
    atomicWriteText(dir/"constant"/"cameraProperties", std::string(header("cameraProperties"))
        + "pixelSize 0.04 [mm];\nframeRate 200 [Hz];\ndepthOfField 2 [d43];\n"
          "views { SV1 { wall yLow; } SV2 { wall yHigh; } }\n");
    atomicWriteText(dir/"system"/"postProcessDict", std::string(header("postProcessDict"))
        + "binHeight 1 [d43];\nsteadyState { interval 0.25 [s]; }\n");

    std::mt19937 rng(42);
    std::uniform_real_distribution<double> unit(0, 1);
    std::normal_distribution<double> normal(0, 1);
    const int frames = int(std::lround(endTime*frameRate));
    std::ostringstream times;
    times << "# index time [s]\n";
    const int nx = 16, nz = 24;
    const double spacing = 0.5*d43;
    const double x0 = 0.5*spacing, z0 = baseTop - 0.75*d43;
    const double toSI = pixelSize*frameRate;
    for (int f = 0; f < frames; ++f)
    {
        const double t = f/frameRate;
        times << f << " " << t << "\n";
        Frame frame;
        frame.index = f;
        frame.time = t;
        frame.box = {0, length, 0, length, 0, baseTop + 20*d43};
        frame.resize(particles + 100);
        for (int p = 0; p < particles + 100; ++p)
        {
            const bool base = p >= particles;
            const double zAbove = base ? -0.5*d43*unit(rng) : 10*d43*unit(rng);
            frame.id[p] = float(p + 1);
            frame.type[p] = base ? 2.0f : 1.0f;
            frame.d[p] = float(0.6e-3 + 0.6e-3*unit(rng));
            frame.x[p] = float(length*unit(rng));
            frame.y[p] = float(length*unit(rng));
            frame.z[p] = float(baseTop + zAbove);
            if (!base)
            {
                frame.vx[p] = float(ramp(t)*steadyVelocity(zAbove) + sx*normal(rng));
                frame.vy[p] = float(sy*normal(rng));
                frame.vz[p] = float(sz*normal(rng));
            }
        }
        writeFrame(dir/"dem"/"frames"/frameFileName(f), frame);

        std::vector<float> u(nx*nz), w(nx*nz), flag(nx*nz, 0.0f);
        for (int j = 0; j < nz; ++j)
        {
            const double zAbove = z0 + j*spacing - baseTop;
            for (int i = 0; i < nx; ++i)
            {
                const int n = j*nx + i;
                u[n] = float((ramp(t)*steadyVelocity(zAbove) + sx/std::sqrt(k)*normal(rng))/toSI);
                w[n] = float(sz/std::sqrt(k)*normal(rng)/toSI);
                const double r = unit(rng);
                const bool masked = j == 2*int(maskedBin) + 2 || j == 2*int(maskedBin) + 3;
                if (masked || r < 0.1)
                {
                    flag[n] = (masked || r < 0.05) ? 2.0f : 1.0f;
                    u[n] = 1e3f;
                    w[n] = -1e3f;
                }
            }
        }
        VtiImage image(nx, nz, {x0, z0}, {spacing, spacing});
        image.addField("u", u);
        image.addField("w", w);
        image.addField("flag", flag);
        char name[32];
        std::snprintf(name, sizeof name, "%06d.vti", f);
        image.write(dir/"piv"/"SV1"/name);
    }
    atomicWriteText(dir/"images"/"SV1"/"times.dat", times.str());
}

int failures = 0;

void expectNear(const std::string& what, double value, double expected, double tolerance)
{
    const bool ok = std::abs(value - expected) <= tolerance;
    std::cout << (ok ? "ok    " : "FAIL  ") << what << ": " << value << " (expected " << expected
              << " +- " << tolerance << ")\n";
    if (!ok) ++failures;
}

void expectTrue(const std::string& what, bool ok)
{
    std::cout << (ok ? "ok    " : "FAIL  ") << what << "\n";
    if (!ok) ++failures;
}

void check(const fs::path& dir)
{
    const fs::path out = dir/"postProcessing"/"granularProfiles";
    const DatTable dem = DatTable::read(out/"dem"/"profiles.dat");
    std::istringstream window(dem.commentValue("steadyWindow"));
    double t0 = 0, t1 = 0;
    window >> t0 >> t1;
    expectNear("DEM steady window start [s] (plateau from 0.5 s, within one 0.25 s interval)",
               t0, rampTime, 0.25);
    expectNear("DEM steady window end [s]", t1, endTime, 1e-6);

    const double T2D = 0.5*(sx*sx + sz*sz), T3D = (sx*sx + sy*sy + sz*sz)/3.0;
    const auto z = dem.column("zD43"), vx = dem.column("vx");
    const auto t2 = dem.column("T2D"), t3 = dem.column("T3D"), phi = dem.column("solidFraction");
    expectTrue("DEM profile has 10 bins", dem.rows() == 10);
    for (std::size_t i = 0; i < dem.rows(); ++i)
    {
        const std::string bin = " bin " + std::to_string(i);
        expectNear("DEM vx" + bin, vx[i], steadyVelocity(z[i]*d43), 0.01);
        // the spread of U(z) inside a bin adds (60 d43)^2/12 to var vx
        const double shear = std::pow(60.0*d43, 2)/12.0;
        expectNear("DEM T2D" + bin, t2[i], T2D + 0.5*shear, 0.05*T2D);
        expectNear("DEM T3D" + bin, t3[i], T3D + shear/3.0, 0.05*T3D);
    }
    // 1200 spheres of mean volume pi/6 <d^3> in a 10 d43 cube
    const double meanD3 = (std::pow(1.2e-3, 4) - std::pow(0.6e-3, 4))/(4*0.6e-3);
    const double phiExpected = particles*M_PI/6*meanD3/std::pow(10*d43, 3);
    expectNear("DEM solid fraction, bin 5", phi[5], phiExpected, 0.05*phiExpected);

    const DatTable sv1 = DatTable::read(out/"demSV1"/"profiles.dat");
    const auto s1 = sv1.column("samples"), sAll = dem.column("samples");
    expectNear("SV1 slice holds 2/10 of the particles", s1[5]/sAll[5], 0.2, 0.02);

    // PIV vectors sit at two heights per bin (+-d43/4 about its centre): the shear
    // inside the bin adds (60 d43)^2/16 to var u
    const DatTable piv = DatTable::read(out/"pivSV1"/"profiles.dat");
    expectTrue("PIV window taken from DEM", piv.commentValue("steadyWindowFrom") == "dem");
    const auto tp = piv.column("T"), up = piv.column("u"), zp = piv.column("zD43");
    const auto np = piv.column("samples");
    const double TPIV = 0.5*(sx*sx + sz*sz)/k + 0.5*std::pow(60.0*d43, 2)/16.0;
    for (std::size_t i = 0; i < piv.rows(); ++i)
    {
        const std::string bin = " bin " + std::to_string(i);
        if (i == maskedBin)
        {
            expectTrue("PIV bin without valid vectors is nan, never zero",
                       std::isnan(tp[i]) && std::isnan(up[i]) && np[i] == 0);
            continue;
        }
        expectNear("PIV u" + bin, up[i], steadyVelocity(zp[i]*d43), 0.01);
        expectNear("PIV T" + bin, tp[i], TPIV, 0.06*TPIV);
    }
}

void checkCalibration(const fs::path& dir)
{
    const Dictionary c = Dictionary::read((dir/"constant"/"pivCalibration").string());
    // PIV vectors sit at two heights per bin, DEM particles spread over the bin: the
    // shear inside a bin adds (60 d43)^2/12 to var vx of DEM and (60 d43/2)^2/4 to PIV
    const double shear = std::pow(60.0*d43, 2);
    const double T2D = 0.5*(sx*sx + sz*sz) + 0.5*shear/12.0;
    const double TPIV = 0.5*(sx*sx + sz*sz)/k + 0.5*shear/16.0;
    expectNear("k", c.lookup<double>("temperatureFactor"), T2D/TPIV, 0.04*T2D/TPIV);
    expectNear("a", c.lookup<double>("velocityFactor"), 1.0, 0.01);
    expectTrue("velocity R2 >= 0.99", c.lookup<double>("velocityR2") >= 0.99);
    expectTrue("temperature R2 >= 0.99", c.lookup<double>("temperatureR2") >= 0.99);
    const auto ci = c.lookup<std::vector<double>>("temperatureInterval");
    expectTrue("bootstrap interval brackets k", ci.size() == 2
               && ci[0] < c.lookup<double>("temperatureFactor") && ci[1] > c.lookup<double>("temperatureFactor"));
    expectTrue("within 20 % >= 90 %", c.lookup<double>("temperatureWithin20") >= 90);
    expectTrue("plot written", fs::exists(dir/"postProcessing"/"calibratePIV"/"calibration.png"));
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3)
    {
        std::cerr << "Usage: makeProfilesCase make|check|checkCalibration CASE\n";
        return 2;
    }
    try
    {
        const std::string what = argv[1];
        if (what == "make") make(argv[2]);
        else if (what == "check") check(argv[2]);
        else if (what == "checkCalibration") checkCalibration(argv[2]);
        else { std::cerr << "unknown mode " << what << "\n"; return 2; }
    }
    catch (const std::exception& e)
    {
        std::cerr << e.what() << "\n";
        return 1;
    }
    return failures ? 1 : 0;
}
