/*---------------------------------------------------------------------------*\
Description
    gf::LensCalibration (see LensCalibration.hpp).
\*---------------------------------------------------------------------------*/
#include "footage/LensCalibration.hpp"

#include "caseDict/Dictionary.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

cv::Mat to8bit(const cv::Mat& image)
{
    cv::Mat out;
    if (image.depth() == CV_8U) return image;
    double lo, hi;
    cv::minMaxLoc(image, &lo, &hi);
    const double range = hi > lo ? hi - lo : 1.0;
    image.convertTo(out, CV_8U, 255.0 / range, -lo * 255.0 / range);
    return out;
}

} // namespace

LensCalibration::Result LensCalibration::fromChessboards
(
    const std::vector<cv::Mat>& images, cv::Size inner, double pitch,
    const std::vector<std::string>& names
)
{
    if (images.empty()) throw Error("no calibration images");
    if (inner.width < 2 || inner.height < 2)
    {
        throw Error("a chessboard needs at least 2x2 inner corners");
    }
    if (!(pitch > 0.0)) throw Error("the chessboard pitch must be > 0");

    std::vector<cv::Point3f> board;
    for (int r = 0; r < inner.height; ++r)
        for (int c = 0; c < inner.width; ++c)
            board.emplace_back(static_cast<float>(c), static_cast<float>(r), 0.0f);  // pitch units

    Result result;
    std::vector<std::vector<cv::Point3f>> objectPoints;
    std::vector<std::vector<cv::Point2f>> imagePoints;
    cv::Size size;
    for (std::size_t k = 0; k < images.size(); ++k)
    {
        const std::string name = k < names.size() ? names[k] : "image " + std::to_string(k);
        const cv::Mat grey = to8bit(images[k]);
        if (size.area() == 0) size = grey.size();
        if (grey.size() != size)
        {
            throw Error("calibration images differ in size").at(name);
        }
        std::vector<cv::Point2f> corners;
        const bool found = cv::findChessboardCorners
        (
            grey, inner, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE
        );
        if (!found)
        {
            result.rejected.push_back(name);
            continue;
        }
        cv::cornerSubPix
        (
            grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
            cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4)
        );
        imagePoints.push_back(corners);
        objectPoints.push_back(board);
    }
    if (imagePoints.empty())
    {
        throw Error
        (
            "no chessboard of " + std::to_string(inner.width) + "x" + std::to_string(inner.height)
          + " inner corners found in any calibration image"
        ).at(names.empty() ? "" : names[0]);
    }

    cv::Mat K, D;
    std::vector<cv::Mat> rvecs, tvecs;
    int flags = 0;
    if (imagePoints.size() < 3) flags |= cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
    const double rms = cv::calibrateCamera(objectPoints, imagePoints, size, K, D, rvecs, tvecs, flags);

    LensCalibration& lens = result.lens;
    lens.imageSize = size;
    lens.camera = {K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2), K.at<double>(1, 2)};
    for (int i = 0; i < 5 && i < static_cast<int>(D.total()); ++i) lens.distortion[i] = D.at<double>(i);
    lens.rms = rms;
    result.imagesUsed = static_cast<int>(imagePoints.size());

    // Scale: mean spacing of neighbouring corners once undistorted (same camera matrix)
    double sum = 0.0;
    long count = 0;
    for (const auto& corners : imagePoints)
    {
        std::vector<cv::Point2f> undistorted;
        cv::undistortPoints(corners, undistorted, K, D, cv::noArray(), K);
        for (int r = 0; r < inner.height; ++r)
            for (int c = 0; c < inner.width; ++c)
            {
                const cv::Point2f p = undistorted[r * inner.width + c];
                if (c + 1 < inner.width)
                {
                    sum += cv::norm(undistorted[r * inner.width + c + 1] - p);
                    ++count;
                }
                if (r + 1 < inner.height)
                {
                    sum += cv::norm(undistorted[(r + 1) * inner.width + c] - p);
                    ++count;
                }
            }
    }
    result.pixelSize = pitch / (sum / count);
    return result;
}

LensCalibration LensCalibration::fromDict(const Dictionary& d)
{
    LensCalibration lens;
    const auto size = d.lookup<std::vector<int>>("imageSize");
    const auto k = d.lookup<std::vector<double>>("cameraMatrix");
    const auto dist = d.lookup<std::vector<double>>("distortion");
    if (size.size() != 2) throw d.error("imageSize needs (width height)", "imageSize");
    if (k.size() != 4) throw d.error("cameraMatrix needs (fx fy cx cy)", "cameraMatrix");
    if (dist.size() != 5) throw d.error("distortion needs (k1 k2 p1 p2 k3)", "distortion");
    // documented ranges (docs/dictionaries.md): image sides [1, 1e6] px, focal lengths
    // (0, 1e7] px, the principal point on the image, distortion coefficients [-1e3, 1e3]
    for (int side : size) d.requireRange("imageSize", side, 1, 1e6, true, "px");
    lens.imageSize = cv::Size(size[0], size[1]);
    for (int i = 0; i < 2; ++i) lens.camera[i] = d.requireRange("cameraMatrix", k[i], 0, 1e7, false, "px");
    lens.camera[2] = d.requireRange("cameraMatrix", k[2], 0, size[0], true, "px");
    lens.camera[3] = d.requireRange("cameraMatrix", k[3], 0, size[1], true, "px");
    for (int i = 0; i < 5; ++i) lens.distortion[i] = d.requireRange("distortion", dist[i], -1e3, 1e3, true);
    lens.rms = d.requireRange("rms", d.lookupOrDefault<double>("rms", 0.0), 0, 1e3, true, "px");
    return lens;
}

std::string LensCalibration::dictText(int indent) const
{
    const std::string pad(indent, ' ');
    std::ostringstream s;
    s.precision(10);
    s << pad << "lens\n" << pad << "{\n"
      << pad << "    imageSize    (" << imageSize.width << " " << imageSize.height << ");\n"
      << pad << "    cameraMatrix (" << camera[0] << " " << camera[1] << " " << camera[2] << " "
      << camera[3] << ");\n"
      << pad << "    distortion   (" << distortion[0] << " " << distortion[1] << " "
      << distortion[2] << " " << distortion[3] << " " << distortion[4] << ");\n"
      << pad << "    rms          " << rms << ";\n"
      << pad << "}\n";
    return s.str();
}

cv::Mat LensCalibration::undistort(const cv::Mat& image) const
{
    if (image.size() != imageSize)
    {
        throw Error
        (
            "the lens calibration is for " + std::to_string(imageSize.width) + "x"
          + std::to_string(imageSize.height) + " px images, this one is "
          + std::to_string(image.cols) + "x" + std::to_string(image.rows) + " px"
        );
    }
    if (mapX_.empty())
    {
        const cv::Mat K = (cv::Mat_<double>(3, 3) << camera[0], 0, camera[2], 0, camera[1], camera[3], 0, 0, 1);
        const cv::Mat D = (cv::Mat_<double>(1, 5) << distortion[0], distortion[1], distortion[2],
                           distortion[3], distortion[4]);
        cv::initUndistortRectifyMap(K, D, cv::Mat(), K, imageSize, CV_32FC1, mapX_, mapY_);
    }
    cv::Mat out;
    cv::remap(image, out, mapX_, mapY_, cv::INTER_CUBIC, cv::BORDER_REPLICATE);
    return out;
}

} // namespace gf
