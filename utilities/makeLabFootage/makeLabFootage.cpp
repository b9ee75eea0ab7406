/*---------------------------------------------------------------------------*\
Application
    makeLabFootage

Description
    Lab-like footage with a known answer, from the clean side-view frames of
    a DEM case (renderSideViews): each frame is seen through a barrel lens,
    under uneven and flickering light, with a glow above the free surface,
    sensor noise and 12-bit data (gf::LabFootage), and written as a camera
    would store it: an FFV1 video (8 bit), a folder of 16-bit TIFFs and one
    multi-page TIFF (12-bit counts in 16-bit containers). Chessboard images
    through the same lens (one board flat in the wall plane, the others
    tilted) go to calibration/, and what was done to footage/labFootageTruth.
    The DEM case's own profiles are the truth the lab workflow is checked
    against (cases/labChute, docs/labFootage.md).

    Reads   <from>/images/<view>/ (PNG frames, times.dat, viewInfo)
    Writes  footage/<view>.avi, footage/<view>/img_*.tif + times.dat,
            footage/<view>.tif, footage/labFootageTruth, calibration/board_*.png
            (into footage.partial/ and calibration.partial/ first: a killed
            run leaves the earlier footage as it was)

Usage
    makeLabFootage -case cases/labChute -from cases/chuteFixed38
    makeLabFootage -case lab -from cases/chuteFixed38 -view SV1 -k1 -0.2 -seed 7 -frames 100
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/Progress.hpp"
#include "footage/ChessboardViews.hpp"
#include "footage/ImageSequence.hpp"
#include "footage/LabFootage.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace gf;

namespace
{

const cv::Size boardCorners(6, 14);         //!< inner corners of the calibration board
constexpr double boardPitch = 1.0e-3;     //!< [m]

std::string number(double v)
{
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

//- An option's number, its default when absent; outside [lo, hi] ((lo, hi] when openLow) or not
//  finite: an error naming it
double optionIn(const ArgList& args, const std::string& name, double deflt, double lo, double hi,
                bool openLow = false, const std::string& unit = "")
{
    if (!args.found(name)) return deflt;
    const double v = args.optionDouble(name);
    if (!(openLow ? v > lo : v >= lo) || !(v <= hi))
    {
        std::ostringstream m;
        m << "-" << name << " " << args.option(name) << ": must be in " << (openLow ? "(" : "[")
          << lo << ", " << hi << "]" << (unit.empty() ? "" : " " + unit);
        throw Error(m.str());
    }
    return v;
}

//- The lens of the footage: focal length f px, principal point at the image centre
LensCalibration lensOf(cv::Size size, double focal, double k1, double k2)
{
    LensCalibration lens;
    lens.imageSize = size;
    lens.camera = {{focal, focal, 0.5*(size.width - 1), 0.5*(size.height - 1)}};
    lens.distortion = {{k1, k2, 0.0, 0.0, 0.0}};
    return lens;
}

//- Chessboards through the lens: the first flat in the wall plane (the depth at which one
//  pixel is pixelSize), the others tilted about their first corner
std::vector<cv::Mat> boards(const LensCalibration& lens, double pixelSize)
{
    const double depth = lens.camera[0]*pixelSize;
    const cv::Vec3d corner(-0.5*(boardCorners.width + 1)*boardPitch,
                           -0.5*(boardCorners.height + 1)*boardPitch, depth);
    const std::vector<cv::Vec3d> rotations{{0, 0, 0}, {0.12, 0, 0}, {-0.12, 0, 0}, {0, 0.12, 0},
                                           {0, -0.12, 0}, {0.08, -0.08, 0.04}, {-0.08, 0.08, -0.04}};
    std::vector<cv::Mat> views = chessboardViews(lens, boardCorners, boardPitch, rotations, corner);
    // flat, moved up and down by 2 squares: the corners then reach the top and bottom rows of
    // the frame, where the base is and where a lens model fitted on the centre alone is a guess
    for (const double shift : {-2.0*boardPitch, 2.0*boardPitch})
    {
        const cv::Vec3d moved(corner[0], corner[1] + shift, corner[2]);
        for (const cv::Mat& m : chessboardViews(lens, boardCorners, boardPitch, {{0, 0, 0}}, moved))
        {
            views.push_back(m);
        }
    }
    return views;
}

void writeTruth(const fs::path& file, const std::string& from, const std::string& view,
                const LabFootageSettings& s, double pixelSize, long frames, double frameRate)
{
    std::ofstream out(file);
    out << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
        << "    object      labFootageTruth;\n}\n\n"
        << "// written by makeLabFootage: what was done to the clean frames of " << from << "\n\n"
        << "source          \"" << from << "\";\nview            " << view << ";\n"
        << "frames          " << frames << ";\nframeRate       " << number(frameRate) << " [Hz];\n"
        << "pixelSize       " << number(pixelSize) << " [m];   // the clean frames' (the wall plane)\n"
        << s.lens.dictText() << "\n"
        << "board           { corners (" << boardCorners.width << " " << boardCorners.height
        << "); pitch " << number(boardPitch) << " [m]; }\n"
        << "lightGradient   " << s.lightGradient << ";\nvignetting      " << s.vignetting << ";\n"
        << "flicker         " << s.flicker << ";\nflickerFrequency " << s.flickerFrequency << " [Hz];\n"
        << "haze            " << s.haze << ";\nhazeLength      " << s.hazeLength << ";   // px\n"
        << "readNoise       " << s.readNoise << ";\nshotNoise       " << s.shotNoise << ";\n"
        << "bits            " << s.bits << ";\nseed            " << s.seed << ";\n";
    if (!out) throw Error("cannot write " + file.string());
}

//- A folder replaced by its finished `.partial` twin in two renames
void commit(const fs::path& partial, const fs::path& target)
{
    const fs::path old = target.string() + ".old";
    fs::remove_all(old);
    if (fs::exists(target)) fs::rename(target, old);
    fs::rename(partial, target);
    fs::remove_all(old);
}

//- Every frame through the lab camera, as an FFV1 video, 16-bit TIFFs (+ times.dat) and one
//  multi-page TIFF, into `partial`
void writeFootage(const ImageSequence& clean, const LabFootage& lab, long frames,
                  const std::vector<double>& times, const fs::path& partial,
                  const std::string& view, const CaseTree& tree, Log& log)
{
    fs::remove_all(partial);
    fs::create_directories(partial / view);
    // as high-speed cameras export: the video plays at 30 frames/s, whatever the
    // recording's rate (which is the user's to give: cameraProperties frameRate)
    constexpr double videoPlayback = 30.0;
    const cv::Size camera = lab.size();
    cv::VideoWriter video((partial / (view + ".avi")).string(), cv::VideoWriter::fourcc('F', 'F', 'V', '1'),
                          videoPlayback, camera, false);
    if (!video.isOpened()) throw Error("cannot open an FFV1 video writer for " + tree.display(partial));
    std::vector<cv::Mat> pages;
    std::ofstream timesFile(partial / view / "times.dat");
    timesFile << "# index time [s]\n";
    timesFile.precision(12);
    Progress progress("makeLabFootage " + view, frames, log.progressSink());
    for (long i = 0; i < frames; ++i)
    {
        const cv::Mat f = lab.frame(clean.read(std::size_t(i)), clean.index(std::size_t(i)), times[std::size_t(i)]);
        const cv::Mat counts = lab.counts(f);
        char name[32];
        std::snprintf(name, sizeof(name), "img_%06ld.tif", i);
        if (!cv::imwrite((partial / view / name).string(), counts))
        {
            throw Error("cannot write " + tree.display(partial / view / name));
        }
        timesFile << i << " " << times[std::size_t(i)] << "\n";
        cv::Mat bytes;
        f.convertTo(bytes, CV_8U, 255.0);
        video.write(bytes);
        pages.push_back(counts);
        progress.advance();
    }
    progress.finish();
    video.release();
    if (!timesFile) throw Error("cannot write " + tree.display(partial / view / "times.dat"));
    if (!cv::imwritemulti((partial / (view + ".tif")).string(), pages))
    {
        throw Error("cannot write " + tree.display(partial / (view + ".tif")));
    }
}

//- The chessboards through the lens, as PNGs into `partial`; how many
std::size_t writeBoards(const LensCalibration& lens, double pixelSize, const fs::path& partial,
                        const CaseTree& tree)
{
    fs::remove_all(partial);
    fs::create_directories(partial);
    const std::vector<cv::Mat> views = boards(lens, pixelSize);
    for (std::size_t b = 0; b < views.size(); ++b)
    {
        char name[32];
        std::snprintf(name, sizeof(name), "board_%02zu.png", b);
        if (!cv::imwrite((partial / name).string(), views[b]))
        {
            throw Error("cannot write " + tree.display(partial / name));
        }
    }
    return views.size();
}

} // namespace

int main(int argc, char** argv)
{
    ArgSpec spec("makeLabFootage",
                 "Lab-like footage (lens, light, flicker, glow, noise, 12 bit) with a known answer, "
                 "from the clean side views of a DEM case.");
    spec.addOption("from", "CASE", "the DEM case whose images/<view>/ are made into footage (required)");
    spec.addOption("view", "NAME", "the view (default SV1)");
    spec.addOption("frames", "N", "only the first N frames (default all)");
    spec.addOption("focal", "PX", "focal length of the lens [px] (default 700)");
    spec.addOption("k1", "VALUE", "radial distortion k1 (default -0.25: barrel)");
    spec.addOption("k2", "VALUE", "radial distortion k2 (default 0.08)");
    spec.addOption("bits", "N", "data bits per pixel, 8-16 (default 12)");
    spec.addOption("seed", "N", "noise seed (default 1)");
    spec.addExample("makeLabFootage -case cases/labChute -from cases/chuteFixed38");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        const CaseTree tree(args.caseDir());
        if (!args.found("from")) throw Error("makeLabFootage needs -from CASE (a case with images/<view>/)");
        const CaseTree from(fs::path(args.option("from")));
        const std::string view = args.optionOrDefault("view", "SV1");
        const fs::path info = from.images(view) / "viewInfo";
        if (!fs::exists(info))
        {
            throw Error(from.display(info) + " not found: run renderSideViews in " + args.option("from"));
        }
        const Dictionary viewInfo = Dictionary::read(info.string());
        const double pixelSize = viewInfo.lookup<double>("pixelSize", "m");
        const double frameRate = viewInfo.lookup<double>("frameRate", "Hz");
        const ImageSequence clean = ImageSequence::open(from.images(view));
        if (args.found("frames") && args.optionInt("frames") < 2)
        {
            throw Error("-frames " + args.option("frames") + ": at least 2 frames make footage");
        }
        const long frames = args.found("frames")
                          ? std::min<long>(args.optionInt("frames"), long(clean.size())) : long(clean.size());
        if (frames < 2) throw Error(from.display(from.images(view)) + " holds fewer than 2 frames");
        const std::vector<double> times = clean.times(frameRate);

        LabFootageSettings s;
        const cv::Mat first = clean.read(0);
        // video codecs want an even size, as cameras have: the last row or column goes
        const cv::Size camera(first.cols & ~1, first.rows & ~1);
        s.lens = lensOf(camera, optionIn(args, "focal", 700.0, 0.0, 1e6, true, "px"),
                        optionIn(args, "k1", -0.25, -10.0, 10.0), optionIn(args, "k2", 0.08, -10.0, 10.0));
        s.bits = args.found("bits") ? args.optionInt("bits") : 12;   // an integer, else an error naming it
        optionIn(args, "bits", 12, 8, 16);
        s.seed = unsigned(optionIn(args, "seed", 1, 0, 4e9));
        s.hazeLength = viewInfo.lookup<double>("flowD43", "m")/pixelSize;   // the glow decays over 1 d43
        const LabFootage lab(s, camera);

        const fs::path partial = tree.root() / "footage.partial";
        writeFootage(clean, lab, frames, times, partial, view, tree, log);
        writeTruth(partial / "labFootageTruth", args.option("from"), view, s, pixelSize, frames, frameRate);
        const fs::path boardsPartial = tree.root() / "calibration.partial";
        const std::size_t boardCount = writeBoards(s.lens, pixelSize, boardsPartial, tree);
        commit(partial, tree.root() / "footage");
        commit(boardsPartial, tree.root() / "calibration");
        log.info("wrote " + std::to_string(frames) + " frames of " + view + " as footage/" + view + ".avi, footage/"
                 + view + "/ (16-bit TIFFs) and footage/" + view + ".tif, " + std::to_string(boardCount)
                 + " chessboards (" + std::to_string(boardCorners.width) + "x" + std::to_string(boardCorners.height)
                 + ", pitch " + number(boardPitch*1e3) + " mm) in calibration/, the truth in footage/labFootageTruth");
        return 0;
    });
}
