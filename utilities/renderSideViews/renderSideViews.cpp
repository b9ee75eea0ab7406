/*---------------------------------------------------------------------------*\
Application
    renderSideViews

Description
    Synthetic side-wall footage from DEM frames, as the paper made with
    ParaView (section 2.3-2.5, Fig 2b): orthographic, shaded spheres of the
    grains whose centre is within depthOfField (default 2 d43) of each side
    wall, at pixelSize (default 0.04 mm) and the camera frame rate.

    Reads   dem/chuteGeometry, constant/cameraProperties, dem/frames/frame_NNNNNN.gfr
    Writes  images/<view>/img_NNNNNN.png (or .tif), times.dat, viewInfo,
            and with truth: images/<view>/truth/NNNNNN.vti
    Each view's folder is replaced only when all of its images are written.
    Threads: OMP_NUM_THREADS frames at a time. See docs/renderSideViews.md.

Usage
    renderSideViews -case cases/chuteFixed38
    renderSideViews -case cases/chuteFixed38 -view SV1 -truth
\*---------------------------------------------------------------------------*/
#include "caseTree/Application.hpp"
#include "caseTree/Format.hpp"
#include "imaging/RenderSideViewsCase.hpp"

#include <cstdio>

using namespace gf;

int main(int argc, char** argv)
{
    ArgSpec spec("renderSideViews",
                 "Render synthetic side-wall images (SV1, SV2) of the DEM frames of a case.");
    spec.addOption("view", "NAME", "render only this view (default: every view of cameraProperties)");
    spec.addBoolOption("truth", "also write images/<view>/truth/*.vti (as 'truth yes;')");
    spec.addDictionary("constant/cameraProperties");
    spec.addDictionary("dem/chuteGeometry");
    spec.addExample("renderSideViews -case cases/chuteFixed38");
    spec.addExample("renderSideViews -case cases/chuteFixed38 -view SV1 -truth");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        const CaseTree tree(args.caseDir());
        RenderSideViewsCase sequence{tree};
        if (args.found("view"))
        {
            sequence.selectViews({args.option("view")});
        }
        sequence.forceTruth(args.found("truth"));
        const StageLock lock(tree, "renderSideViews", log);

        const RenderSideViewsCase::Summary s = sequence.run(log.progressSink());
        for (const std::string& w : s.warnings)
        {
            log.warning(w);
        }
        for (const CameraView& v : s.views)
        {
            log.info("view " + v.name + ": " + std::to_string(v.nx) + " x " + std::to_string(v.nz)
                     + " px at " + formatFixed(v.pixelSize*1e3, 4) + " mm/px, wall "
                     + CameraView::wallName(v.wall) + ", depth of field "
                     + formatFixed(v.depthOfField*1e3, 4) + " mm, " + formatFixed(v.frameRate, 3) + " Hz");
        }
        log.info(std::to_string(s.images) + " images per view from " + std::to_string(s.framesAvailable)
                 + " frames (every " + std::to_string(s.stride) + ", DEM sampling "
                 + formatFixed(s.samplingRate, 3) + " Hz), " + formatFixed(s.meanDrawn, 1) + " grains drawn per image");
        const double perImage = s.images > 0 ? 1.0/s.images : 0.0;
        log.info("time " + formatFixed(s.wallSeconds, 3) + " s on " + std::to_string(s.threads)
                 + " threads, " + formatFixed(s.wallSeconds > 0 ? s.images/s.wallSeconds : 0.0, 2)
                 + " frames/s; per frame (thread time) read " + formatFixed(1e3*s.readSeconds*perImage, 2)
                 + " ms, render " + formatFixed(1e3*s.renderSeconds*perImage, 2)
                 + " ms, write " + formatFixed(1e3*s.writeSeconds*perImage, 2) + " ms");
        return 0;
    });
}
