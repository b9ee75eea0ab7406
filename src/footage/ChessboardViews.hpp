/*---------------------------------------------------------------------------*\
Description
    gf::chessboardViews: synthetic images of a flat chessboard of known pitch
    seen through a known lens (gf::LensCalibration: pinhole + OpenCV
    radial-tangential distortion) from several poses. They are the known
    answer for calibrateCamera: calibrating on them must give the lens back.

    The board has innerCorners.width x innerCorners.height inner corners
    (one more square each way), squares of `pitch` metres, drawn black on
    white with a one-square white margin. A pose is a Rodrigues rotation of
    the board plane and the camera-frame position of its first square corner.
    Each output pixel is traced back through the inverse distortion to the
    board plane (exact to the undistortion's accuracy, no forward warping
    holes); outside the board the image is white.

Usage
    gf::LensCalibration lens;      // imageSize, camera, distortion set
    auto images = gf::chessboardViews(lens, {10, 7}, 0.02,
        {{0, 0, 0}, {0.3, 0, 0}}, {-0.11, -0.08, 0.36});
    auto r = gf::LensCalibration::fromChessboards(images, {10, 7}, 0.02);
\*---------------------------------------------------------------------------*/
#pragma once

#include "footage/LensCalibration.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace gf
{

//- 8-bit grey images of lens.imageSize, one per rotation
std::vector<cv::Mat> chessboardViews
(
    const LensCalibration& lens,
    cv::Size innerCorners,
    double pitch,
    const std::vector<cv::Vec3d>& rotations,
    const cv::Vec3d& translation
);

} // namespace gf
