/*---------------------------------------------------------------------------*\
Description
    gf::SideViewRenderer: draws one DEM frame as seen by one side-wall camera.

    - Only particles whose centre lies within view.depthOfField of the view's
      wall are drawn (paper section 2.4: particles within 2 d43 of the wall).
    - Orthographic projection onto x-z (CameraView gives the pixel grid).
    - Shaded spheres: albedo * (ambient + diffuse * max(0, n.L)) * (1 + texture),
      L the light direction in the camera frame (default: from the camera).
    - Occlusion by a z-buffer on the distance of the sphere SURFACE from the
      wall, so the grain nearer the wall is on top wherever two overlap.
    - Anti-aliasing by supersampling (s x s samples per pixel, box filter).
      The image is drawn in 32-px tiles so the sub-sample buffers stay in cache.
    - Periodic chutes: grains crossing x = xlo or x = xlo + periodLength are
      drawn at both ends.
    - Exposure blur: the frame is drawn at `exposureSamples` times spread over
      the open-shutter time, each grain moved by v*t, and the results averaged.
    - Sensor noise: Gaussian, seeded by (noise seed, image index, view name),
      added before quantisation.
    - Truth (optional): the velocity and id of the grain visible at each pixel
      centre (at the mid-exposure time).

Usage
    gf::SideViewRenderer renderer(options);
    gf::SideViewImage image = renderer.render(frame, view, periodLength, imageIndex, true);
    cv::Mat png = gf::SideViewRenderer::quantise(image.intensity, 8);
\*---------------------------------------------------------------------------*/
#pragma once

#include "imaging/CameraView.hpp"
#include "imaging/GrainTexture.hpp"
#include "imaging/RenderOptions.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace gf
{

struct Frame;

struct SideViewImage
{
    cv::Mat1f intensity;               //!< nz rows x nx columns, row 0 = top, in [0, 1] before clipping
    bool hasTruth = false;
    std::vector<float> truthVx, truthVz;  //!< [m/s], row-major as `intensity`; NaN where no grain
    std::vector<float> truthId;           //!< grain id, -1 where no grain
    long drawn = 0;                       //!< grains drawn (visible within the depth of field)
};

class SideViewRenderer
{
public:
    explicit SideViewRenderer(const RenderOptions& options);

    //- periodLength > 0 draws periodic images of grains across x;
    //  imageIndex seeds the sensor noise
    SideViewImage render
    (
        const Frame& frame, const CameraView& view, double periodLength,
        std::uint64_t imageIndex, bool truth
    ) const;

    //- 8- or 16-bit unsigned image of intensity clipped to [0, 1]
    static cv::Mat quantise(const cv::Mat1f& intensity, int bits);

    const RenderOptions& options() const { return options_; }

private:
    struct Disc
    {
        double column, row;    //!< centre, continuous pixel coordinates
        double radius;         //!< [px]
        double depth;          //!< centre distance from the wall [px]
        float albedo;
        float vx, vz;
        float id;
        std::uint64_t textureId;
        double radiusMetres;
    };

    void collect(const Frame& frame, const CameraView& view, double periodLength,
                 double timeShift, std::vector<Disc>& discs) const;
    void drawTiles(const std::vector<Disc>& discs, const CameraView& view,
                   cv::Mat1f& accumulate, SideViewImage* truth) const;
    //- A tile's sub-sample and truth buffers (SideViewRenderer.cpp)
    struct Tile;
    //- The disc's sub-samples of the tile, shaded, nearest first
    void drawDisc(const Disc& disc, Tile& tile) const;
    //- The pixels of the tile whose nearest disc is disc d (the truth fields)
    static void markOwner(const Disc& disc, int d, Tile& tile);
    //- The tile's truth fields from the owners of its pixels
    static void writeTruth(const Tile& tile, const std::vector<Disc>& discs, int nx,
                           SideViewImage& truth);

    RenderOptions options_;
    GrainTexture texture_;
};

} // namespace gf
