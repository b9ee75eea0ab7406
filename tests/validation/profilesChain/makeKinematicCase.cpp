/*---------------------------------------------------------------------------*\
Description
    A kinematic stand-in for a DEM chute flow, for the chain test
    frames -> renderSideViews -> pivFoam -> granularProfiles -> calibratePIV.

    Grains (d 0.6-1.2 mm, random sequential addition to solid fraction 0.35,
    10 x 10 x 10 d43 above a frozen base layer) move as
        x(t) = x0 + U(z0) t + B sin(wx t + px),   z(t) = z0 + A sin(wz t + pz)
    so that every frame's velocity (vx = U(z0) + B wx cos(...), vz = A wz cos(...))
    is the exact derivative of its positions: images rendered from the frames
    carry the same motion PIV must recover. U(z) = Umax (1 - (1 - z/h)^1.5)
    (Bagnold-like, h = 10 d43). The fluctuations are uncorrelated between grains
    and last a few frames, as collisional ones do, so a PIV window that spans
    several grains averages them out: PIV must underestimate T (k > 1) while
    it recovers the mean velocity (a close to 1).

Usage
    makeKinematicCase make CASE [frames]
    makeKinematicCase check CASE        exit 1 unless 0.95 <= a <= 1.05, R2(a) >= 0.98,
                                        k > 1 and R2(k) >= 0.9 (the validation)
\*---------------------------------------------------------------------------*/
#include "caseTree/CaseTree.hpp"
#include "frames/FrameFile.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace gf;

namespace
{

constexpr double pi = 3.14159265358979323846;
constexpr double d43 = 8.754e-4;
constexpr double baseTop = 1.0e-3;
constexpr double length = 10*d43;
constexpr double width = 10*d43;
constexpr double depth = 10*d43;
constexpr double frameRate = 1800.0;
constexpr double topSpeed = 0.5;          // [m/s]
constexpr double fluctuation = 0.06;      // [m/s], typical amplitude of B wx and A wz

double meanVelocity(double zAbove)
{
    const double s = std::clamp(zAbove/depth, 0.0, 1.0);
    return topSpeed*(1.0 - std::pow(1.0 - s, 1.5));
}

struct Grain { double d, x0, y0, z0, bx, wx, px, az, wz, pz; };

std::string header(const std::string& object)
{
    return "FoamFile\n{\n    format ascii;\n    class dictionary;\n    object " + object + ";\n}\n";
}

void make(const fs::path& dir, int frames)
{
    for (const char* sub : {"dem/frames", "constant", "system"}) fs::create_directories(dir/sub);
    std::ostringstream g;
    g << header("chuteGeometry") << "xLength " << length << " [m];\nyLow 0 [m];\nyHigh " << width
      << " [m];\nbaseTop " << baseTop << " [m];\nperiodic yes;\nflowD43 " << d43 << " [m];\n";
    atomicWriteText(dir/"dem"/"chuteGeometry", g.str());
    atomicWriteText(dir/"constant"/"cameraProperties", header("cameraProperties")
        + "pixelSize 0.04 [mm];\ndepthOfField 2 [d43];\nframeRate 1800 [Hz];\n"
          "views { SV1 { wall yLow; } SV2 { wall yHigh; } }\n"
          "render { albedoSpread 0.15; texture { amplitude 0.5; size 0.12 [d43]; } }\n");
    atomicWriteText(dir/"system"/"pivDict", header("pivDict")
        + "windowSizes (4 2 1 0.5) [d43];   // the paper's configuration (Sarno et al. 2018)\n"
          "overlap 0.5;\n");
    atomicWriteText(dir/"system"/"postProcessDict", header("postProcessDict")
        + "binHeight 1 [d43];\nsteadyWindow all;   // the record is steady throughout\n");

    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Grain> grains;
    // random sequential addition without overlap, to solid fraction 0.35
    const double target = 0.35*length*width*depth;
    double volume = 0;
    for (int attempt = 0; attempt < 200000 && volume < target; ++attempt)
    {
        Grain c{0.6e-3 + 0.6e-3*unit(rng), length*unit(rng), 0, 0, 0, 0, 0, 0, 0, 0};
        c.y0 = 0.5*c.d + (width - c.d)*unit(rng);
        c.z0 = baseTop + 0.5*c.d + (depth - c.d)*unit(rng);
        bool free = true;
        for (const Grain& o : grains)
        {
            double dx = std::abs(c.x0 - o.x0);
            dx = std::min(dx, length - dx);
            const double dy = c.y0 - o.y0, dz = c.z0 - o.z0, r = 0.5*(c.d + o.d);
            if (dx*dx + dy*dy + dz*dz < r*r) { free = false; break; }
        }
        if (!free) continue;
        // periods of 6-16 frames, amplitudes around `fluctuation`
        c.wx = 2*pi*frameRate/(6 + 10*unit(rng));
        c.wz = 2*pi*frameRate/(6 + 10*unit(rng));
        c.bx = fluctuation*(0.5 + unit(rng))/c.wx;
        c.az = 0.8*fluctuation*(0.5 + unit(rng))/c.wz;
        c.px = 2*pi*unit(rng);
        c.pz = 2*pi*unit(rng);
        grains.push_back(c);
        volume += pi*c.d*c.d*c.d/6;
    }
    // frozen base: a square layer of 1 mm grains just below baseTop
    std::vector<Grain> base;
    for (double x = 0.5e-3; x < length; x += 1.0e-3)
        for (double y = 0.5e-3; y < width; y += 1.0e-3)
            base.push_back({1.0e-3, x, y, baseTop - 0.5e-3, 0, 0, 0, 0, 0, 0});

    for (int f = 0; f < frames; ++f)
    {
        const double t = f/frameRate;
        Frame frame;
        frame.index = f;
        frame.time = t;
        frame.box = {0, length, 0, width, 0, baseTop + 2*depth};
        frame.resize(grains.size() + base.size());
        std::size_t n = 0;
        for (const Grain& c : grains)
        {
            const double u = meanVelocity(c.z0 - baseTop);
            double x = std::fmod(c.x0 + u*t + c.bx*std::sin(c.wx*t + c.px), length);
            if (x < 0) x += length;
            frame.id[n] = float(n + 1);
            frame.type[n] = 1;
            frame.d[n] = float(c.d);
            frame.x[n] = float(x);
            frame.y[n] = float(c.y0);
            frame.z[n] = float(c.z0 + c.az*std::sin(c.wz*t + c.pz));
            frame.vx[n] = float(u + c.bx*c.wx*std::cos(c.wx*t + c.px));
            frame.vy[n] = 0;
            frame.vz[n] = float(c.az*c.wz*std::cos(c.wz*t + c.pz));
            ++n;
        }
        for (const Grain& b : base)
        {
            frame.id[n] = float(n + 1);
            frame.type[n] = 2;
            frame.d[n] = float(b.d);
            frame.x[n] = float(b.x0);
            frame.y[n] = float(b.y0);
            frame.z[n] = float(b.z0);
            frame.vx[n] = frame.vy[n] = frame.vz[n] = 0;
            ++n;
        }
        writeFrame(dir/"dem"/"frames"/frameFileName(f), frame);
    }
    std::cout << grains.size() << " grains, solid fraction " << volume/(length*width*depth)
              << ", " << frames << " frames at " << frameRate << " Hz\n";
}

int check(const fs::path& dir)
{
    const Dictionary c = Dictionary::read((dir/"constant"/"pivCalibration").string());
    const double a = c.lookup<double>("velocityFactor"), aR2 = c.lookup<double>("velocityR2");
    const double k = c.lookup<double>("temperatureFactor"), kR2 = c.lookup<double>("temperatureR2");
    const auto ci = c.lookup<std::vector<double>>("temperatureInterval");
    std::cout << "a = " << a << " (R2 " << aR2 << "), k = " << k << " (R2 " << kR2
              << ", 95 % " << ci.at(0) << " to " << ci.at(1) << "), within 10/20 %: "
              << c.lookup<double>("temperatureWithin10") << " / "
              << c.lookup<double>("temperatureWithin20") << " %, points "
              << c.lookup<int>("points") << "\n";
    int failures = 0;
    auto expect = [&failures](bool ok, const std::string& what)
    {
        std::cout << (ok ? "ok    " : "FAIL  ") << what << "\n";
        failures += !ok;
    };
    expect(a >= 0.95 && a <= 1.05, "velocity factor a within [0.95, 1.05]");
    expect(aR2 >= 0.98, "velocity R2 >= 0.98");
    expect(k > 1.0, "k > 1 (PIV underestimates T)");
    expect(ci.at(0) > 1.0, "the 95 % interval of k lies above 1");
    expect(kR2 >= 0.9, "temperature R2 >= 0.9");
    return failures ? 1 : 0;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 3)
    {
        std::cerr << "Usage: makeKinematicCase make|check CASE [frames]\n";
        return 2;
    }
    try
    {
        const std::string mode = argv[1];
        if (mode == "make") { make(argv[2], argc > 3 ? std::stoi(argv[3]) : 120); return 0; }
        if (mode == "check") return check(argv[2]);
        std::cerr << "unknown mode " << mode << "\n";
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << e.what() << "\n";
        return 1;
    }
}
