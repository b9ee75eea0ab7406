/*---------------------------------------------------------------------------*\
Description
    gf::sideViewRun: the DEM frames a renderSideViews run renders
    (gf::RenderSideViewsCase): every header of dem/frames/frame_NNNNNN.gfr read
    first (a bad file stops the stage before any rendering), the DEM sampling
    rate from their times (evenly spaced), the stride (DEM frames per camera
    frame: the camera frameRate must divide the sampling rate) and the frames
    rendered; and the free surface seen by a view, the default image top.

Usage
    const gf::sideViewRun::FrameSelection frames = gf::sideViewRun::selectFrames(tree.frames(), cam);
    const std::vector<gf::Frame> samples = gf::sideViewRun::surfaceSamples(frames);
    const double top = gf::sideViewRun::freeSurface(view, samples, walls.baseTop);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "frames/FrameFile.hpp"
#include "imaging/CameraProperties.hpp"
#include "imaging/CameraView.hpp"

#include <cstddef>
#include <vector>

namespace gf
{
namespace sideViewRun
{

struct FrameSelection
{
    std::vector<fs::path> files;           //!< every frame, sorted by index
    std::vector<Frame> headers;            //!< their headers
    std::vector<double> times;             //!< their times [s]
    double samplingRate = 0.0;             //!< DEM frame rate [Hz]; 0 for a single frame
    int stride = 1;                        //!< DEM frames per camera frame
    std::vector<std::size_t> selected;     //!< the frames rendered (indices into files), image order

    long images() const { return static_cast<long>(selected.size()); }
    const fs::path& imageFile(long image) const { return files[selected[image]]; }
    //- The time [s] of every image
    std::vector<double> imageTimes() const;
};

//- The frames in `framesDir` and the ones rendered at the camera's frame rate; a gf::Error
//  for no frames, times that do not increase or are not evenly spaced, or a frame rate that
//  does not divide the sampling rate (at frameRate in cameraProperties)
FrameSelection selectFrames(const fs::path& framesDir, const CameraProperties& cam);

//- Up to 16 of the rendered frames, evenly spread from the first to the last, read whole
std::vector<Frame> surfaceSamples(const FrameSelection& frames);

//- The free surface a view sees: the highest 99th percentile of the grain tops within its
//  depth of field over the frames, and not below baseTop
double freeSurface(const CameraView& view, const std::vector<Frame>& frames, double baseTop);

} // namespace sideViewRun
} // namespace gf
