#include "footage/ChessboardViews.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace gf
{

std::vector<cv::Mat> chessboardViews
(
    const LensCalibration& lens,
    cv::Size innerCorners,
    double pitch,
    const std::vector<cv::Vec3d>& rotations,
    const cv::Vec3d& translation
)
{
    constexpr int squarePx = 40;   // resolution of the board texture
    const int columns = innerCorners.width + 1, rows = innerCorners.height + 1;
    cv::Mat board((rows + 2) * squarePx, (columns + 2) * squarePx, CV_8U, cv::Scalar(255));
    for (int r = 0; r < rows; ++r)
    {
        for (int c = 0; c < columns; ++c)
        {
            if ((r + c) % 2 == 0)
            {
                cv::rectangle(board, cv::Rect((c + 1) * squarePx, (r + 1) * squarePx, squarePx, squarePx),
                              cv::Scalar(0), cv::FILLED);
            }
        }
    }

    const cv::Size size = lens.imageSize;
    const cv::Mat K = (cv::Mat_<double>(3, 3) << lens.camera[0], 0, lens.camera[2],
                                                 0, lens.camera[1], lens.camera[3], 0, 0, 1);
    const cv::Mat D(1, 5, CV_64F, const_cast<double*>(lens.distortion.data()));
    // inverse map, once: each distorted camera pixel to its normalised ray (xn, yn, 1)
    std::vector<cv::Point2f> pixels, rays;
    pixels.reserve(static_cast<std::size_t>(size.area()));
    for (int y = 0; y < size.height; ++y)
    {
        for (int x = 0; x < size.width; ++x)
        {
            pixels.emplace_back(static_cast<float>(x), static_cast<float>(y));
        }
    }
    cv::undistortPoints(pixels, rays, K, D);

    std::vector<cv::Mat> images;
    for (const cv::Vec3d& rotation : rotations)
    {
        cv::Mat R;
        cv::Rodrigues(rotation, R);
        const cv::Matx33d Rm(R);
        cv::Mat mapX(size, CV_32F), mapY(size, CV_32F);
        for (int y = 0; y < size.height; ++y)
        {
            for (int x = 0; x < size.width; ++x)
            {
                // the ray s*(xn, yn, 1) meets the board plane R*(X, Y, 0) + t
                const cv::Point2f n = rays[static_cast<std::size_t>(y)*size.width + x];
                const cv::Matx33d A(Rm(0, 0), Rm(0, 1), -n.x, Rm(1, 0), Rm(1, 1), -n.y,
                                    Rm(2, 0), Rm(2, 1), -1.0);
                const cv::Vec3d s = A.solve(-translation, cv::DECOMP_LU);
                mapX.at<float>(y, x) = static_cast<float>((s[0]/pitch + 1.0)*squarePx);
                mapY.at<float>(y, x) = static_cast<float>((s[1]/pitch + 1.0)*squarePx);
            }
        }
        cv::Mat image;
        cv::remap(board, image, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(255));
        images.push_back(image);
    }
    return images;
}

} // namespace gf
