/*---------------------------------------------------------------------------*\
Application
    calibrateCamera

Description
    Lens-distortion model and scale of a camera from images of a chessboard
    of known pitch (OpenCV calibrateCamera), as the paper calibrated its
    footage (section 2.1). Stores `lens { imageSize; cameraMatrix;
    distortion; rms; }` and `pixelSize` (the board pitch over the mean
    corner spacing once undistorted) in constant/cameraProperties, keeping
    the rest of the file as it is. pivFoam then undistorts every frame.

    Reads   the calibration images (a folder or a multi-page TIFF or video)
    Writes  constant/cameraProperties (lens, pixelSize)
    See docs/calibrateCamera.md.

Usage
    calibrateCamera -case cases/experiment -images calibration -corners 10x7 -pitch 1e-3
    calibrateCamera -images calibration -corners 10x7 -pitch 1e-3 -noScale
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "footage/ImageSequence.hpp"
#include "footage/LensCalibration.hpp"

#include <cstdio>
#include <optional>
#include <sstream>

using namespace gf;

namespace
{

std::string number(double v)
{
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

struct Board
{
    cv::Size corners;
    double pitch = 0.0;
    std::string images = "calibration";
};

//- The chessboard: the command line's, else constant/cameraProperties `board { corners (C R);
//  pitch …; images …; }` (kept with the case, so a rerun needs no options)
Board boardOf(const ArgList& args, const CaseTree& tree)
{
    Board b;
    const fs::path file = tree.constant() / "cameraProperties";
    std::optional<Dictionary> cam;
    if (fs::exists(file)) cam = Dictionary::read(file.string());
    const Dictionary board = cam ? cam->subOrEmptyDict("board") : Dictionary("board");
    if (args.found("corners"))
    {
        int columns = 0, rows = 0;
        char x = 0;
        std::istringstream cs(args.option("corners"));
        if (!(cs >> columns >> x >> rows) || x != 'x' || columns < 2 || rows < 2)
        {
            throw Error("-corners '" + args.option("corners") + "' is not of the form CxR, e.g. 10x7");
        }
        b.corners = cv::Size(columns, rows);
    }
    else if (board.found("corners"))
    {
        const auto c = board.lookup<std::vector<int>>("corners");
        if (c.size() != 2 || c[0] < 2 || c[1] < 2)
        {
            throw board.error("corners must be (columns rows) of inner corners, each at least 2", "corners");
        }
        b.corners = cv::Size(c[0], c[1]);
    }
    if (args.found("pitch"))
    {
        b.pitch = args.optionDouble("pitch");
        if (!(b.pitch > 0.0))
        {
            throw Error("-pitch " + args.option("pitch") + ": the chessboard pitch must be > 0 (metres)");
        }
    }
    else if (board.found("pitch"))
    {
        b.pitch = board.lookup<double>("pitch", "m");
        board.requireRange("pitch", b.pitch, 1e-6, 10.0, true, "m");
    }
    if (b.corners.area() == 0 || b.pitch == 0.0)
    {
        throw Error("calibrateCamera needs -corners CxR and -pitch METRES, or board { corners (C R); pitch …; }"
                    " in constant/cameraProperties");
    }
    b.images = args.found("images") ? args.option("images") : board.lookupOrDefault<std::string>("images", "calibration");
    return b;
}

} // namespace

int main(int argc, char** argv)
{
    ArgSpec spec("calibrateCamera",
                 "Lens distortion and mm/px scale from chessboard images; stored in constant/cameraProperties.");
    spec.addOption("images", "PATH", "calibration images, relative to the case (default: board/images, else calibration)");
    spec.addOption("corners", "CxR", "inner corners of the chessboard, columns x rows (e.g. 10x7; default: board/corners)");
    spec.addOption("pitch", "METRES", "size of one chessboard square [m] (default: board/pitch)");
    spec.addBoolOption("noScale", "store the lens model only, not pixelSize");
    spec.addDictionary("constant/cameraProperties");
    spec.addExample("calibrateCamera -case cases/experiment -images calibration -corners 10x7 -pitch 1e-3");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        const CaseTree tree(args.caseDir());
        const Board board = boardOf(args, tree);
        const int columns = board.corners.width, rows = board.corners.height;
        const double pitch = board.pitch;
        const StageLock lock(tree, "calibrateCamera", log);
        const fs::path source = tree.root() / board.images;
        const ImageSequence seq = ImageSequence::open(source);
        std::vector<cv::Mat> images;
        std::vector<std::string> names;
        for (std::size_t i = 0; i < seq.size(); ++i)
        {
            images.push_back(seq.read(i));
            names.push_back(tree.display(seq.label(i)));
        }
        const LensCalibration::Result r =
            LensCalibration::fromChessboards(images, cv::Size(columns, rows), pitch, names);
        for (const std::string& name : r.rejected)
        {
            log.warning("no chessboard found in " + name + " (not used)");
        }
        const LensCalibration& lens = r.lens;

        const fs::path file = tree.constant() / "cameraProperties";
        std::string text;
        if (fs::exists(file))
        {
            text = readTextFile(file);
        }
        else
        {
            fs::create_directories(tree.constant());
            text = "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
                   "    object      cameraProperties;\n}\n\n";
        }
        const std::string name = tree.display(file);
        text = setEntryInText(text, name, "lens/imageSize",
                              "(" + std::to_string(lens.imageSize.width) + " " + std::to_string(lens.imageSize.height) + ")");
        text = setEntryInText(text, name, "lens/cameraMatrix",
                              "(" + number(lens.camera[0]) + " " + number(lens.camera[1]) + " "
                              + number(lens.camera[2]) + " " + number(lens.camera[3]) + ")");
        std::string d = "(";
        for (int k = 0; k < 5; ++k) d += (k ? " " : "") + number(lens.distortion[k]);
        text = setEntryInText(text, name, "lens/distortion", d + ")");
        text = setEntryInText(text, name, "lens/rms", number(lens.rms));
        if (!args.found("noScale"))
        {
            text = setEntryInText(text, name, "pixelSize", number(r.pixelSize) + " [m]");
        }
        atomicWriteText(file, text);

        char line[256];
        std::snprintf(line, sizeof(line),
                      "%d of %zu images used; reprojection error %.3f px; fx %.2f fy %.2f px; "
                      "k1 %.4g k2 %.4g; pixel size %.5g mm/px",
                      r.imagesUsed, images.size(), lens.rms, lens.camera[0], lens.camera[1],
                      lens.distortion[0], lens.distortion[1], r.pixelSize * 1e3);
        log.info(line);
        log.info("wrote lens" + std::string(args.found("noScale") ? "" : " and pixelSize") + " to " + name);
        return 0;
    });
}
