/*---------------------------------------------------------------------------*\
Description
    The geometry of one side view, resolved in one place for every stage that
    turns its pixels into metres (pivFoam, granularProfiles, trackBoundary):
    the flow d43, the pixel size, the frame rate, the image origin, the wall
    the camera looks through and its depth of field.

    Precedence, the first that gives a value wins:

      pixelSize, frameRate, origin, wall, depthOfField, bitDepth
        1. images/<view>/viewInfo              (written with the images:
                                                renderSideViews, the lab case)
        2. constant/cameraProperties views/<view>/<key>   (per view)
        3. constant/cameraProperties <key>               (every view)
      d43
        1. the stage's own `d43` (pivDict; postProcessDict, boundary/ first
           for trackBoundary): an override
        2. dem/chuteGeometry flowD43           (the DEM's sampled flow d43)
        3. images/<view>/viewInfo flowD43
        4. constant/cameraProperties views/<view>/d43, then d43

    A value that no file gives is absent (0, or an empty wall); require*()
    throws a gf::Error naming the files to give it in. Every value records
    the file and line it came from (`...From`, a Where), for messages and logs.
    [d43] values in viewInfo and cameraProperties use the resolved d43.

Usage
    const gf::ViewGeometry g = gf::ViewGeometry::resolve(tree, "SV1", {&pivDict});
    const double toMetresPerSecond = g.velocityScale();   // pixelSize*frameRate
    if (g.hasOrigin) { x0 = g.x0; z0 = g.z0; }
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"
#include "caseTree/CaseTree.hpp"

#include <optional>
#include <string>
#include <vector>

namespace gf
{

//- The ranges of a view's keys (constant/cameraProperties, viewInfo; docs/dictionaries.md), for
//  every reader of them: a pixel below the nanometre is finer than any optics resolves; a grain,
//  pixel, depth of field or margin of a metre, a frame rate of 1e7 Hz, an image of 1e5 px and a
//  position 1e4 m away are beyond any laboratory chute and camera
namespace viewRange
{
    constexpr double smallestPixel = 1e-9;   // m
    constexpr double largestLength = 1.0;    // m
    constexpr double fastestCamera = 1e7;    // Hz
    constexpr double farthest = 1e4;         // m
    constexpr int largestImage = 100000;     // px
}

//- Where a value came from (file empty: no file gave it)
struct ValueSource
{
    std::string file;
    int line = 0;
    bool given() const { return !file.empty(); }
    std::string text() const;   //!< "file:line"
};

struct ViewGeometry
{
    using Where = ValueSource;

    std::string view;

    double d43 = 0.0;            //!< [m], 0 when no file gives it
    Where d43From;
    double pixelSize = 0.0;      //!< [m/px]
    Where pixelSizeFrom;
    double frameRate = 0.0;      //!< [Hz]
    Where frameRateFrom;
    int bitDepth = 0;            //!< data bits of 16-bit footage, 0: the container's
    Where bitDepthFrom;

    bool hasOrigin = false;      //!< origin (x0 z0) given
    double x0 = 0.0, z0 = 0.0;   //!< [m]

    //- The wall the camera looks through: "yLow", "yHigh", or a coordinate
    //  (wallY); empty when no file names it (the stages default by view name)
    std::string wall;
    std::optional<double> wallY;
    Where wallFrom;

    double depthOfField = 0.0;   //!< [m], 0 when no file gives it
    Where depthOfFieldFrom;

    //- Resolve `view` of the case; d43Overrides are the stage's dictionaries,
    //  searched in order for `d43` before the case's files
    static ViewGeometry resolve
    (
        const CaseTree& tree,
        const std::string& view,
        const std::vector<const Dictionary*>& d43Overrides = {}
    );

    //- Resolve `view` with a d43 the stage resolved already
    static ViewGeometry withD43
    (
        const CaseTree& tree, const std::string& view, double d43, const Where& d43From = {}
    );

    //- The flow d43 alone (no view: viewInfo is skipped when view is empty)
    static std::pair<double, Where> resolveD43
    (
        const CaseTree& tree,
        const std::string& view,
        const std::vector<const Dictionary*>& d43Overrides = {}
    );

    //- The value, else a gf::Error naming where to give it
    double requirePixelSize() const;
    double requireFrameRate() const;
    double requireD43() const;

    //- m/s per px/frame: requirePixelSize()*requireFrameRate()
    double velocityScale() const;

    //- The files searched for a view value, for messages
    std::string searchedFiles() const;

    //- The view's viewInfo and cameraProperties, read once per resolve (ViewGeometry.cpp)
    struct Sources;

private:
    static ViewGeometry fromSources(const std::string& view, Sources sources, double d43,
                                    const Where& d43From);

    std::string viewInfoFile_, cameraFile_;
};

} // namespace gf
