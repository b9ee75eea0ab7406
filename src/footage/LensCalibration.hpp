/*---------------------------------------------------------------------------*\
Description
    gf::LensCalibration: a pinhole camera with radial-tangential lens
    distortion (OpenCV's model: fx fy cx cy, k1 k2 p1 p2 k3), found from
    images of a chessboard of known pitch, plus the scale (pixel size on the
    object plane) measured on the undistorted board. Stored as the `lens`
    sub-dictionary of constant/cameraProperties by calibrateCamera; pivFoam
    undistorts every frame with it when present.

        lens
        {
            imageSize   (2048 1152);
            cameraMatrix (fx fy cx cy);       // px
            distortion  (k1 k2 p1 p2 k3);
            rms         0.12;                  // reprojection error, px
        }
        pixelSize 4.0e-05 [m];                 // from the board pitch

Usage
    gf::LensCalibration::Result r = gf::LensCalibration::fromChessboards(images, {9, 6}, 1e-3);
    cv::Mat fixed = r.lens.undistort(image);
    std::string text = r.lens.dictText();      // the `lens { ... }` block
    gf::LensCalibration lens = gf::LensCalibration::fromDict(cam.subDict("lens"));
\*---------------------------------------------------------------------------*/
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace gf
{

class Dictionary;

class LensCalibration
{
public:
    struct Result;

    LensCalibration() = default;

    //- Calibrate from grey images of a chessboard with `innerCorners`
    //  (columns, rows) and square size `pitch` [m]; throws gf::Error (naming
    //  the image) when a board is not found in fewer than 1 image
    static Result fromChessboards
    (
        const std::vector<cv::Mat>& images, cv::Size innerCorners, double pitch,
        const std::vector<std::string>& names = {}
    );

    static LensCalibration fromDict(const Dictionary& lens);
    std::string dictText(int indent = 0) const;

    //- Undistorted copy of a CV_32FC1 (or 8/16-bit) image of imageSize
    cv::Mat undistort(const cv::Mat& image) const;

    cv::Size imageSize;
    std::array<double, 4> camera{{0, 0, 0, 0}};            //!< fx fy cx cy [px]
    std::array<double, 5> distortion{{0, 0, 0, 0, 0}};     //!< k1 k2 p1 p2 k3
    double rms = 0.0;                                      //!< reprojection error [px]

private:
    mutable cv::Mat mapX_, mapY_;
};

struct LensCalibration::Result
{
    LensCalibration lens;
    double pixelSize = 0.0;            //!< [m] on the board plane, after undistortion
    int imagesUsed = 0;
    std::vector<std::string> rejected; //!< images in which no board was found
};

} // namespace gf
