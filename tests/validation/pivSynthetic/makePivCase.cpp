/*---------------------------------------------------------------------------*\
Description
    Test and benchmark helper for pivFoam: writes a case whose images have a
    known displacement, and checks pivFoam's output against it.

      make DIR [-width W] [-height H] [-images N] [-kind particles|discs]
               [-flow uniform|shear] [-u U] [-v V] [-windows "64 32 16"]
               [-diameter D] [-surface ROWS] [-seed S] [-noise SIGMA]
          images/SV1/img_NNNNNN.png (16 bit), times.dat, viewInfo,
          system/pivDict, constant/cameraProperties, truth (the flow).
          uniform: every step moves the pattern by (U, V) px (V down);
          shear:   u = U * z/H px per step (z up from the bottom row), v = 0.
          -surface ROWS blanks the top ROWS rows (no texture, like the
          space above a free surface) and adds a dynamic mask to pivDict.
      chessboards DIR
          DIR/calibration/board_N.png: five 640x480 views of a chessboard of
          10x7 inner corners, 20 mm squares, through a lens with k1 = -0.25,
          k2 = 0.05, fx = 600 px (for calibrateCamera)
      check DIR maxRms maxBias
          reads the .vti files of piv/SV1; RMS and bias of the valid vectors against the
          truth must not exceed the limits; vectors in the blank band must be
          flagged 2; no valid vector may be NaN. Prints the numbers.
      time DIR [repeats]
          CPU (and wall) seconds of MultiPassPiv::process, with the settings of
          DIR's pivDict (windows in px), on the first pair of DIR after one
          warm-up call (FFTW plans made), best of `repeats` (default 5), and the
          same chain step by step (correlation, validation, predictor and
          deformation of each pass). For bench/piv/run and profiling.

Usage
    makePivCase make /tmp/c -flow shear -u 8 -windows "64 32 16 8"
    pivFoam -case /tmp/c && makePivCase check /tmp/c 0.1 0.02
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/VtkWriter.hpp"
#include "footage/ChessboardViews.hpp"
#include "piv/DisplacementPredictor.hpp"
#include "piv/ImageDeformer.hpp"
#include "piv/MultiPassPiv.hpp"
#include "piv/PivSettings.hpp"
#include "piv/SyntheticImages.hpp"
#include "piv/WindowGrid.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <map>
#include <sstream>

using namespace gf;

namespace
{

const char* header(const char* object)
{
    static std::string text;
    text = std::string("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object ")
         + object + ";\n}\n\n";
    return text.c_str();
}

std::map<std::string, std::string> options(int argc, char** argv, int first)
{
    std::map<std::string, std::string> o;
    for (int i = first; i + 1 < argc; i += 2) o[argv[i] + 1] = argv[i + 1];
    return o;
}

std::string get(const std::map<std::string, std::string>& o, const std::string& k, const std::string& d)
{
    auto it = o.find(k);
    return it == o.end() ? d : it->second;
}

int make(const fs::path& dir, const std::map<std::string, std::string>& o)
{
    const int width = std::stoi(get(o, "width", "256"));
    const int height = std::stoi(get(o, "height", "192"));
    const int images = std::stoi(get(o, "images", "3"));
    const std::string kind = get(o, "kind", "particles");
    const std::string flow = get(o, "flow", "uniform");
    const double U = std::stod(get(o, "u", "3.3"));
    const double V = std::stod(get(o, "v", "1.7"));
    const int surface = std::stoi(get(o, "surface", "0"));
    const std::string windows = get(o, "windows", "64 32 16");

    SyntheticImages::Options so;
    so.seed = static_cast<unsigned>(std::stoul(get(o, "seed", "1")));
    so.kind = kind == "discs" ? SyntheticImages::Kind::discs : SyntheticImages::Kind::particles;
    so.diameter = std::stod(get(o, "diameter", kind == "discs" ? "20" : "3"));
    so.density = kind == "discs" ? 2.0 : 0.06;
    so.noise = std::stod(get(o, "noise", "0"));
    const double H = height;

    fs::create_directories(dir / "images/SV1");
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    const double frameRate = 1000.0, pixelSize = 4e-5;
    std::ostringstream times;
    times << "# index time [s]\n";
    for (int k = 0; k < images; ++k)
    {
        const auto displacement = [&](double, double y) -> std::pair<double, double>
        {
            if (flow == "shear") return {k * U * (H - 1 - y) / H, 0.0};
            return {k * U, k * V};
        };
        const auto pair = SyntheticImages(so).pair(width, height, displacement);
        const PivImage& img = k == 0 ? pair.first : pair.second;
        cv::Mat out(height, width, CV_16U);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
            {
                const double v = y < surface ? 0.0 : std::clamp(img(x, y) * 0.6, 0.0, 1.0);
                out.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(std::lround(v * 65535));
            }
        char name[64];
        std::snprintf(name, sizeof(name), "img_%06d.png", k);
        const fs::path target = dir / "images/SV1" / name;
        const fs::path temp = target.parent_path() / (std::string("tmp_") + name);
        if (!cv::imwrite(temp.string(), out)) throw Error("cannot write").at(target.string());
        commitTemporary(temp, target);
        times << k << " " << k / frameRate << "\n";
    }
    atomicWriteText(dir / "images/SV1/times.dat", times.str());
    std::ostringstream info;
    info << header("viewInfo") << "view SV1;\npixelSize " << pixelSize << " [m];\norigin (0 0) [m];\n"
         << "nx " << width << ";\nnz " << height << ";\nframeRate " << frameRate << " [Hz];\n";
    atomicWriteText(dir / "images/SV1/viewInfo", info.str());
    std::ostringstream cam;
    cam << header("cameraProperties") << "pixelSize " << pixelSize << " [m];\nframeRate " << frameRate
        << " [Hz];\n";
    atomicWriteText(dir / "constant/cameraProperties", cam.str());
    std::ostringstream piv;
    piv << header("pivDict") << "windowSizes (" << windows << ") [px];\noverlap 0.5;\n"
        << "subPixel gauss2x3;\n";
    if (surface > 0) piv << "mask { dynamic { threshold 0.02; kernel 9 [px]; } }\n";
    atomicWriteText(dir / "system/pivDict", piv.str());
    std::ostringstream truth;
    truth << header("truth") << "flow " << flow << ";\nu " << U << ";\nv " << V << ";\nwidth " << width
          << ";\nheight " << height << ";\nsurface " << surface << ";\n";
    atomicWriteText(dir / "truth", truth.str());
    std::cout << "wrote " << images << " " << width << "x" << height << " " << kind << " images ("
              << flow << ") to " << dir.string() << "\n";
    return 0;
}

int chessboards(const fs::path& dir)
{
    gf::LensCalibration lens;
    lens.imageSize = cv::Size(640, 480);
    lens.camera = {{600, 600, 320, 240}};
    lens.distortion = {{-0.25, 0.05, 0, 0, 0}};
    const std::vector<cv::Vec3d> rotations{{0, 0, 0}, {0.3, 0, 0}, {0, 0.3, 0}, {-0.25, 0.2, 0.1}, {0.2, -0.3, -0.1}};
    const std::vector<cv::Mat> images = gf::chessboardViews(lens, cv::Size(10, 7), 0.02, rotations, {-0.11, -0.08, 0.36});
    fs::create_directories(dir / "calibration");
    for (std::size_t k = 0; k < images.size(); ++k)
    {
        cv::imwrite((dir / "calibration" / ("board_" + std::to_string(k) + ".png")).string(), images[k]);
    }
    std::cout << "wrote " << images.size() << " chessboard views to " << (dir / "calibration").string() << "\n";
    return 0;
}

int check(const fs::path& dir, double maxRms, double maxBias)
{
    const Dictionary truth = Dictionary::read((dir / "truth").string());
    const Dictionary piv = Dictionary::read((dir / "system/pivDict").string());
    const std::string flow = truth.lookup<std::string>("flow");
    const double U = truth.lookup<double>("u"), V = truth.lookup<double>("v");
    const int width = truth.lookup<int>("width"), height = truth.lookup<int>("height");
    const int surface = truth.lookup<int>("surface");
    const auto windows = piv.lookup<std::vector<double>>("windowSizes", "px");
    const WindowGrid grid = WindowGrid::make(width, height, static_cast<int>(windows.back()), 0.5);

    int files = 0, bad = 0;
    double se = 0, bu = 0, bw = 0;
    long n = 0, blankFlagged = 0, blank = 0;
    for (const auto& e : fs::directory_iterator(dir / "piv/SV1"))
    {
        if (e.path().extension() != ".vti") continue;
        ++files;
        int nx = 0, nz = 0;
        const auto u = readVtiField(e.path(), "u", &nx, &nz);
        const auto w = readVtiField(e.path(), "w");
        const auto flag = readVtiField(e.path(), "flag");
        if (nx != grid.nx || nz != grid.ny)
        {
            std::cerr << e.path() << ": grid " << nx << "x" << nz << ", expected " << grid.nx << "x"
                      << grid.ny << "\n";
            return 1;
        }
        for (int j = 0; j < nz; ++j)
            for (int i = 0; i < nx; ++i)
            {
                const std::size_t k = static_cast<std::size_t>(j) * nx + i;
                const int row = nz - 1 - j;        // j = 0 is the lowest z
                const double yc = grid.centreY(row);
                if (grid.windowY(row) + grid.windowSize <= surface)
                {
                    ++blank;
                    blankFlagged += (flag[k] == 2.0f);
                    continue;
                }
                if (flag[k] != 0.0f) continue;
                if (!std::isfinite(u[k]) || !std::isfinite(w[k])) { ++bad; continue; }
                const double tu = flow == "shear" ? U * (height - 1 - yc) / height : U;
                const double tw = flow == "shear" ? 0.0 : -V;
                bu += u[k] - tu;
                bw += w[k] - tw;
                se += (u[k] - tu) * (u[k] - tu) + (w[k] - tw) * (w[k] - tw);
                ++n;
            }
    }
    if (files == 0) { std::cerr << "no .vti in " << (dir / "piv/SV1") << "\n"; return 1; }
    const double rms = n ? std::sqrt(se / n) : INFINITY;
    bu = n ? bu / n : INFINITY;
    bw = n ? bw / n : INFINITY;
    std::printf("%d fields, %ld valid vectors: rms %.4f px, bias u %.4f w %.4f px; "
                "%ld/%ld blank-band vectors flagged 2; %d NaN valid\n",
                files, n, rms, bu, bw, blankFlagged, blank, bad);
    const bool ok = bad == 0 && rms <= maxRms && std::abs(bu) <= maxBias && std::abs(bw) <= maxBias
                 && blankFlagged == blank && fs::exists(dir / "piv/SV1/piv.pvd");
    if (!ok) std::printf("FAILED (limits: rms %.4f, bias %.4f)\n", maxRms, maxBias);
    return ok ? 0 : 1;
}

PivImage readPng(const fs::path& file)
{
    const cv::Mat m = cv::imread(file.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw Error("cannot read").at(file.string());
    cv::Mat f;
    m.convertTo(f, CV_32F, m.depth() == CV_16U ? 1.0 / 65535.0 : 1.0 / 255.0);
    PivImage img(f.cols, f.rows);
    for (int y = 0; y < f.rows; ++y) std::copy(f.ptr<float>(y), f.ptr<float>(y) + f.cols, img.row(y));
    return img;
}

//- CPU seconds of a call (all threads)
template<class F>
double cpuSeconds(F&& f)
{
    const std::clock_t t0 = std::clock();
    f();
    return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
}

int timeStages(const fs::path& dir, int repeats)
{
    const PivImage a = readPng(dir / "images/SV1/img_000000.png");
    const PivImage b = readPng(dir / "images/SV1/img_000001.png");
    const Dictionary dict = Dictionary::read((dir / "system/pivDict").string());
    const PivSettings s = PivSettings::read(dict, 4e-5, 0.0);   // the case's pivDict, as pivFoam reads it
    MultiPassPiv piv(s);
    const double first = cpuSeconds([&] { piv.process(a, b); });
    double best = 1e30, bestWall = 1e30;
    for (int r = 0; r < repeats; ++r)
    {
        const auto w0 = std::chrono::steady_clock::now();
        best = std::min(best, cpuSeconds([&] { piv.process(a, b); }));
        bestWall = std::min(bestWall, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    }

    // the chain of MultiPassPiv::process step by step (B-only deformation)
    const std::size_t n = s.windowSizes.size();
    std::vector<double> tCorrelate(n, 1e30), tValidate(n, 1e30), tPredict(n, 1e30), tDeform(n, 1e30);
    double tPrepare = 1e30;
    const ImageDeformer deformer(s.interpolation);
    for (int r = 0; r < repeats; ++r)
    {
        DisplacementPredictor predictor;
        PivImage prepared, deformed;
        tPrepare = std::min(tPrepare, cpuSeconds([&] { prepared = deformer.prepare(b); }));
        for (std::size_t p = 0; p < n; ++p)
        {
            VectorField field;
            if (!predictor.zero())
            {
                tDeform[p] = std::min(tDeform[p], cpuSeconds([&] { deformer.deformPrepared(prepared, predictor, 1.0, deformed); }));
            }
            const PivImage& second = predictor.zero() ? b : deformed;
            tCorrelate[p] = std::min(tCorrelate[p], cpuSeconds([&] { field = piv.correlatePass(a, second, {}, s.windowSizes[p], predictor); }));
            tValidate[p] = std::min(tValidate[p], cpuSeconds([&] { piv.validate(field); }));
            if (p + 1 < n) tPredict[p] = std::min(tPredict[p], cpuSeconds([&] { predictor = DisplacementPredictor(field); }));
        }
    }
    std::printf("process: first call %.4f s (FFTW planning included), then best of %d %.4f s CPU, "
                "%.4f s wall per pair\n", first, repeats, best, bestWall);
    double sum = tPrepare;
    std::printf("  spline coefficients of B        %.4f s\n", tPrepare);
    for (std::size_t p = 0; p < n; ++p)
    {
        if (p > 0) { std::printf("  pass %zu deformation of B         %.4f s\n", p + 1, tDeform[p]); sum += tDeform[p]; }
        std::printf("  pass %zu correlation (%2d px)       %.4f s\n", p + 1, s.windowSizes[p], tCorrelate[p]);
        std::printf("  pass %zu validation + replacement  %.4f s\n", p + 1, tValidate[p]);
        sum += tCorrelate[p] + tValidate[p];
        if (p + 1 < n) { std::printf("  pass %zu predictor                %.4f s\n", p + 1, tPredict[p]); sum += tPredict[p]; }
    }
    std::printf("  sum of the steps                %.4f s\n", sum);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    try
    {
        const std::string mode = argc > 1 ? argv[1] : "";
        if (mode == "make" && argc >= 3) return make(argv[2], options(argc, argv, 3));
        if (mode == "chessboards" && argc == 3) return chessboards(argv[2]);
        if (mode == "check" && argc == 5) return check(argv[2], std::stod(argv[3]), std::stod(argv[4]));
        if (mode == "time" && (argc == 3 || argc == 4)) return timeStages(argv[2], argc == 4 ? std::stoi(argv[3]) : 5);
        std::cerr << "Usage: makePivCase make DIR [-option value]... | chessboards DIR | check DIR maxRms maxBias"
                     " | time DIR [repeats]\n";
        return 2;
    }
    catch (const std::exception& e)
    {
        std::cerr << e.what() << "\n";
        return 1;
    }
}
