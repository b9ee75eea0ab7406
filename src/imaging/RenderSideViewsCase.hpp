/*---------------------------------------------------------------------------*\
Description
    gf::RenderSideViewsCase: the whole renderSideViews stage for one case.

    Reads dem/chuteGeometry, constant/cameraProperties and dem/frames/frame_NNNNNN.gfr;
    checks that the camera frame rate divides the DEM sampling rate (taken from
    the frame times); resolves the default field of view (whole periodic
    length, from z = 0 to the free surface + surfaceMargin, the free surface
    being the highest 99th percentile of grain tops near the wall over up to 16
    frames; one common height for all default-sized views); renders the frames in parallel (OpenMP over frames, every view
    drawn from one read of each frame) and writes, per view,

        images/<view>/img_NNNNNN.png|.tif   NNNNNN = image index from 0
        images/<view>/times.dat             # index time [s]
        images/<view>/viewInfo              pixel grid, wall, frame rate
        images/<view>/truth/NNNNNN.vti      (truth yes) vx, vz of the grain seen

    Output is complete or absent: a view is rendered into a temporary folder
    beside it (caseTree temporaryPathFor) and renamed onto images/<view>/ only
    when every image of every view has been written; on any error the
    temporary folders are removed and an older images/<view>/ is left untouched.
    The steps are gf::sideViewRun::SequenceRun's (SideViewRun.hpp).

Usage
    gf::RenderSideViewsCase sequence(gf::CaseTree(caseDir));
    sequence.selectViews({"SV1"});      // default: every view of cameraProperties
    sequence.forceTruth(true);
    gf::RenderSideViewsCase::Summary s = sequence.run(log.progressSink());
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/Progress.hpp"
#include "imaging/CameraView.hpp"

#include <string>
#include <vector>

namespace gf
{

class RenderSideViewsCase
{
public:
    struct Summary
    {
        std::vector<CameraView> views;     //!< as written to viewInfo
        long images = 0;                   //!< images per view
        long framesAvailable = 0;
        int stride = 1;                    //!< DEM frames per camera frame
        double samplingRate = 0.0;         //!< DEM frame rate [Hz]
        double meanDrawn = 0.0;            //!< grains drawn per image, mean over views and images
        int threads = 1;
        double wallSeconds = 0.0;
        //- Thread-seconds spent in each phase, summed over threads
        double readSeconds = 0.0, renderSeconds = 0.0, writeSeconds = 0.0;
        std::vector<std::string> warnings;
    };

    explicit RenderSideViewsCase(CaseTree tree);

    void selectViews(const std::vector<std::string>& names) { viewNames_ = names; }
    void forceTruth(bool truth) { forceTruth_ = truth; }

    Summary run(const Progress::Sink& sink) const;

private:
    CaseTree tree_;
    std::vector<std::string> viewNames_;
    bool forceTruth_ = false;
};

} // namespace gf
