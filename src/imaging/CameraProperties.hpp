/*---------------------------------------------------------------------------*\
Description
    gf::CameraProperties: the renderSideViews part of constant/cameraProperties
    (docs/dictionaries.md, section constant/cameraProperties). Values given at
    the top level apply to every view; a view's own entry overrides them.

    Property     | Description                                        | Required | Default | Units
    views        | {SV1 {wall yLow;} SV2 {wall yHigh;}}               | no       | SV1 yLow, SV2 yHigh |
    wall         | (per view) yLow or yHigh                           | yes      |         |
    pixelSize    | size of one pixel on the x-z plane                 | no       | 0.04 mm | length
    frameRate    | camera frame rate; must divide the DEM sampling rate | no     | sampling rate | Hz
    depthOfField | draw grains whose centre is this close to the wall | no       | 2 [d43] | length
    origin       | (x0 z0) centre of the bottom-left pixel            | no       | (xlo+p/2 p/2) | length
    resolution   | (nx nz) image size                                 | no       | xLength/p, to the free surface + surfaceMargin | px
    surfaceMargin| head room above the free surface (default height)  | no       | 4 [d43] | length
    imageFormat  | png8, png16 or tiff16                              | no       | png8    |
    truth        | also write images/<view>/truth/NNNNNN.vti          | no       | no      |
    render       | RenderOptions (shading, texture, noise, exposure)  | no       | {}      |

Usage
    gf::CameraProperties cam = gf::CameraProperties::read(path, walls);
    std::vector<gf::CameraProperties::ViewSpec> views = cam.select({"SV1"});
\*---------------------------------------------------------------------------*/
#pragma once

#include "imaging/CameraView.hpp"
#include "imaging/ChuteWalls.hpp"
#include "imaging/RenderOptions.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gf
{

class CameraProperties
{
public:
    struct ViewSpec
    {
        CameraView view;              //!< name, wall, depthOfField, pixelSize (+ grid when given)
        bool hasOrigin = false;
        bool hasResolution = false;
        double surfaceMargin = 0.0;   //!< [m]
    };

    //- A missing file means all defaults
    static CameraProperties read(const std::filesystem::path& path, const ChuteWalls& walls);

    const std::vector<ViewSpec>& views() const { return views_; }
    //- The named views in dictionary order (all when `names` is empty);
    //  an unknown name is a gf::Error naming the file and listing the views
    std::vector<ViewSpec> select(const std::vector<std::string>& names) const;

    double frameRate() const { return frameRate_; }   //!< 0: every DEM frame
    const RenderOptions& render() const { return render_; }
    const std::string& imageFormat() const { return imageFormat_; }
    std::string imageExtension() const { return imageFormat_ == "tiff16" ? ".tif" : ".png"; }
    int imageBits() const { return imageFormat_ == "png8" ? 8 : 16; }
    bool truth() const { return truth_; }
    const std::string& file() const { return file_; }
    //- Warnings for unknown keywords in `render` and the views
    const std::vector<std::string>& warnings() const { return warnings_; }

    //- The keywords of constant/cameraProperties (an unknown one is an error at read)
    static std::vector<std::string> keywords();

private:
    std::vector<ViewSpec> views_;
    double frameRate_ = 0.0;
    RenderOptions render_;
    std::string imageFormat_ = "png8";
    bool truth_ = false;
    std::string file_;
    int viewsLine_ = 0;
    std::vector<std::string> warnings_;
};

} // namespace gf
