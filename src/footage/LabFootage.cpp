/*---------------------------------------------------------------------------*\
Description
    gf::LabFootage (see the header).
\*---------------------------------------------------------------------------*/
#include "footage/LabFootage.hpp"

#include "caseDict/Error.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace gf
{

LabFootage::LabFootage(const LabFootageSettings& settings, cv::Size size)
:
    settings_(settings)
{
    if (settings.bits < 8 || settings.bits > 16)
    {
        throw Error("lab footage: bits must be in [8, 16], not " + std::to_string(settings.bits));
    }
    const LensCalibration& lens = settings.lens;
    if (lens.imageSize != size)
    {
        throw Error("lab footage: the lens is for " + std::to_string(lens.imageSize.width) + "x"
                    + std::to_string(lens.imageSize.height) + " px, the frames are "
                    + std::to_string(size.width) + "x" + std::to_string(size.height) + " px");
    }
    const cv::Mat K = (cv::Mat_<double>(3, 3) << lens.camera[0], 0, lens.camera[2],
                                                 0, lens.camera[1], lens.camera[3], 0, 0, 1);
    const cv::Mat D = (cv::Mat_<double>(1, 5) << lens.distortion[0], lens.distortion[1],
                       lens.distortion[2], lens.distortion[3], lens.distortion[4]);
    // each camera (distorted) pixel back to the ideal pixel it sees, with the same K
    std::vector<cv::Point2f> pixels, ideal;
    pixels.reserve(std::size_t(size.area()));
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) pixels.emplace_back(float(x), float(y));
    cv::undistortPoints(pixels, ideal, K, D, cv::noArray(), K);
    mapX_.create(size, CV_32F);
    mapY_.create(size, CV_32F);
    gain_.create(size, CV_32F);
    const double cx = 0.5*(size.width - 1), cy = 0.5*(size.height - 1);
    const double r2max = cx*cx + cy*cy;
    for (int y = 0; y < size.height; ++y)
    {
        for (int x = 0; x < size.width; ++x)
        {
            const cv::Point2f q = ideal[std::size_t(y)*std::size_t(size.width) + std::size_t(x)];
            mapX_.at<float>(y, x) = q.x;
            mapY_.at<float>(y, x) = q.y;
            const double r2 = ((x - cx)*(x - cx) + (y - cy)*(y - cy))/r2max;
            gain_.at<float>(y, x) = float((1.0 - settings.lightGradient*x/std::max(1, size.width - 1))
                                          *(1.0 - settings.vignetting*r2));
        }
    }
}


cv::Mat LabFootage::frame(const cv::Mat& clean, long index, double time) const
{
    if (clean.type() != CV_32F)
    {
        throw Error("lab footage: a clean frame must be CV_32F");
    }
    // the glow above the free surface, in the ideal image (it belongs to the scene)
    cv::Mat scene = clean.clone();
    if (settings_.haze > 0.0)
    {
        const std::vector<int> top = surfaceRows(clean);
        for (int x = 0; x < scene.cols; ++x)
        {
            for (int y = 0; y < std::min(top[std::size_t(x)], scene.rows); ++y)
            {
                scene.at<float>(y, x) += float(settings_.haze
                    *std::exp(-double(top[std::size_t(x)] - y)/settings_.hazeLength));
            }
        }
    }
    cv::Mat seen;
    cv::remap(scene, seen, mapX_, mapY_, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    const double pi = 3.14159265358979323846;
    const double light = 1.0 + settings_.flicker*std::sin(2.0*pi*settings_.flickerFrequency*time);
    std::mt19937_64 rng(settings_.seed*1000003ull + std::uint64_t(index));
    std::normal_distribution<float> normal;
    const double full = fullScale();
    cv::Mat out(seen.size(), CV_32F);
    for (int y = 0; y < seen.rows; ++y)
    {
        for (int x = 0; x < seen.cols; ++x)
        {
            const double s = std::max(0.0, double(seen.at<float>(y, x))*gain_.at<float>(y, x)*light);
            double v = s + settings_.readNoise*normal(rng) + settings_.shotNoise*std::sqrt(s)*normal(rng);
            v = std::round(std::clamp(v, 0.0, 1.0)*full)/full;
            out.at<float>(y, x) = float(v);
        }
    }
    return out;
}


cv::Mat LabFootage::counts(const cv::Mat& frame) const
{
    cv::Mat c;
    frame.convertTo(c, CV_16U, fullScale());
    return c;
}


std::vector<int> surfaceRows(const cv::Mat& clean, double level)
{
    cv::Mat smooth;
    cv::blur(clean, smooth, cv::Size(5, 5));
    std::vector<int> rows(std::size_t(clean.cols), clean.rows);
    for (int x = 0; x < clean.cols; ++x)
    {
        for (int y = 0; y < clean.rows; ++y)
        {
            if (smooth.at<float>(y, x) > level)
            {
                rows[std::size_t(x)] = y;
                break;
            }
        }
    }
    return rows;
}

} // namespace gf
