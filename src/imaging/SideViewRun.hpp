/*---------------------------------------------------------------------------*\
Description
    gf::sideViewRun::SequenceRun: a renderSideViews run
    (gf::RenderSideViewsCase::run) as named steps called in order: readCamera
    (chuteGeometry, cameraProperties, the views), selectFrames (headers,
    sampling rate, stride; SideViewFrames.hpp), resolveFieldOfView (default
    origin and grid, one common top for the views without a resolution),
    makeStagingFolders, renderImages (OpenMP over frames, every view drawn
    from one read of each frame), writeTables (times.dat, viewInfo),
    commitViews (each staging folder onto images/<view>/), finish (the
    summary). removeStaging is for any error after makeStagingFolders.

Usage
    gf::sideViewRun::SequenceRun r(tree, viewNames, forceTruth);
    r.readCamera(); r.selectFrames(); r.resolveFieldOfView();
    try { r.makeStagingFolders(); r.renderImages(sink); r.writeTables(); r.commitViews(); }
    catch (...) { r.removeStaging(); throw; }
    return r.finish();
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/Progress.hpp"
#include "imaging/CameraProperties.hpp"
#include "imaging/ChuteWalls.hpp"
#include "imaging/SideViewFrames.hpp"
#include "imaging/SideViewRenderer.hpp"
#include "imaging/RenderSideViewsCase.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace gf
{
namespace sideViewRun
{

class SequenceRun
{
public:
    SequenceRun(const CaseTree& tree, const std::vector<std::string>& viewNames, bool forceTruth);

    //- dem/chuteGeometry, constant/cameraProperties, the selected views and whether truth is written
    void readCamera();
    //- Every frame header, the sampling rate, the stride and the frames rendered
    void selectFrames();
    //- The views' default origin and grid: the whole periodic length, from z = 0 to the
    //  free surface + surfaceMargin, one common top for every view without a resolution
    void resolveFieldOfView();
    //- A new temporary folder beside each images/<view>/ (with truth/ when truth is written)
    void makeStagingFolders();
    //- Every image of every view into the staging folders; the first error is rethrown
    void renderImages(const Progress::Sink& sink);
    //- times.dat and viewInfo of each view
    void writeTables() const;
    //- Each staging folder onto images/<view>/ (an older one replaced)
    void commitViews() const;
    std::vector<std::string> viewNames() const;
    //- The staging folders removed (after an error)
    void removeStaging() const;
    //- The summary: phase times, grains drawn per image, wall time
    RenderSideViewsCase::Summary finish();

private:
    //- Thread-seconds of one image's phases, and the grains drawn in its views
    struct ImageCost
    {
        double read = 0.0, render = 0.0, write = 0.0, drawn = 0.0;

        void add(const ImageCost& c)
        {
            read += c.read;
            render += c.render;
            write += c.write;
            drawn += c.drawn;
        }
    };

    //- The highest free surface + surfaceMargin over every view of the dictionary without a
    //  resolution (selected or not), so that SV1 and SV2 images of a case have the same
    //  height however they are rendered
    double commonTop() const;
    //- One frame read and drawn in every view, written to the staging folders
    ImageCost renderImage(const SideViewRenderer& renderer, long image) const;
    //- The quantised image and the truth of one view into its staging folder
    void writeViewImage(const SideViewImage& rendered, const cv::Mat& quantised, std::size_t view,
                        long image) const;

    const CaseTree& tree_;
    const std::vector<std::string>& viewNames_;
    const bool forceTruth_;
    const std::chrono::steady_clock::time_point start_;

    RenderSideViewsCase::Summary summary_;
    ChuteWalls walls_;
    CameraProperties cam_;
    std::vector<CameraProperties::ViewSpec> specs_;
    bool truth_ = false;
    std::string extension_;
    FrameSelection frames_;
    double frameRate_ = 0.0;
    std::vector<fs::path> staging_;
    ImageCost cost_;
};

} // namespace sideViewRun
} // namespace gf
