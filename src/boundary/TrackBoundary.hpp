/*---------------------------------------------------------------------------*\
Description
    The trackBoundary stage on a case directory (docs/trackBoundary.md): for
    each PIV field piv/<view>/NNNNNN.vti (or each DEM frame dem/frames/frame_NNNNNN.gfr) the
    profile of a column, its zones (gf::ZoneClassifier), and the time series
    (gf::BoundaryTracker), written to postProcessing/trackBoundary/:

        zones.dat          time, zone tops, erosion depth, flow thickness, v_f
        velocityMap.dat    time z u T, one block per frame (gnuplot pm3d)
        trackBoundary.gp   gnuplot script: velocityMap.png, temperatureMap.png
                           (log colour; substrate blue, buffer top yellow,
                           initial bed level dashed; paper Fig 9 c, d, g, h)

    Settings: system/postProcessDict, sub-dictionary boundary (all optional)

    Property        | Description                                 | Default            | Units
    source          | piv or dem                                  | piv                | word
    view            | the PIV view                                | SV1                | word
    threshold       | departure that ends a zone                  | 0.025 (PIV floor)  | px/frame
    persistence     | consecutive departing points ending a zone  | 2                  |
    minBufferPoints | points a buffer zone needs above substrate  | 3                  |
    weightBySigma   | weight the fits by 1/sigma^2 of each height | no                 | switch
    columnWidth     | width of the sampled column                 | 23 [d43]           | m or d43
    columnCentre    | x of the column centre                      | centre of the field (DEM: chuteGeometry windowCentre, else the domain centre) | m
    binHeight       | height bins of DEM-truth profiles           | 0.5 [d43]          | m or d43
    initialBedLevel | bed level before the flow (erosion datum)   | median substrate top of the frames before the front (velocity maximum < 30 x threshold); chuteGeometry bedTop if the first frame carries it | m
    d43             | particle size for [d43] values              | dem/chuteGeometry flowD43 | m

    pixelSize and frameRate (to convert px/frame) come from images/<view>/viewInfo,
    else from constant/cameraProperties.

Usage
    gf::TrackBoundary stage(tree, {"piv", "SV1", std::nullopt});
    gf::BoundaryTracker result = stage.run();
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/BoundaryTracker.hpp"
#include "caseTree/CaseTree.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gf
{

//- Command-line overrides of the dictionary (empty / nullopt: dictionary or default)
struct TrackBoundaryOptions
{
    std::string source;
    std::string view;
    std::optional<double> columnCentre;
};

class TrackBoundary
{
public:
    TrackBoundary(const CaseTree& tree, const TrackBoundaryOptions& options = {});

    const std::string& source() const { return source_; }
    const std::string& view() const { return view_; }
    double thresholdPxPerFrame() const { return thresholdPx_; }
    double threshold() const { return thresholdPx_*velocityScale_; }   //!< m/s
    double columnWidth() const { return columnWidth_; }
    double d43() const { return d43_; }
    std::size_t frames() const { return inputs_.size(); }
    fs::path outputDir() const { return tree_.postProcessing("trackBoundary"); }
    //- Leading frames (of the last run) whose median substrate top is the initial bed level
    std::size_t framesBeforeFront() const { return framesBeforeFront_; }

    //- Classify every frame and write the outputs; `tick` after each frame.
    //  Frames whose column has fewer than 4 heights with data are left out
    //  and listed in `skipped`.
    BoundaryTracker run(const std::function<void()>& tick = {},
                        std::vector<fs::path>* skipped = nullptr) const;

private:
    //- boundary { }: the zone settings, the column, the bins of DEM profiles, the bed level
    void readSettings(const Dictionary& boundary, const TrackBoundaryOptions& options);
    //- The PIV fields (piv.pvd, else times.dat) or DEM frames, with their times
    void listInputs();

    struct Input
    {
        double time;
        fs::path path;
    };

    const CaseTree& tree_;
    std::string source_, view_;
    double thresholdPx_ = 0.0, velocityScale_ = 0.0, columnWidth_ = 0.0, binHeight_ = 0.0, d43_ = 0.0;
    int persistence_ = 2, minBufferPoints_ = 3;
    bool weightBySigma_ = false;
    std::optional<double> columnCentre_, initialBedLevel_, demBedTop_, windowCentre_;
    mutable std::size_t framesBeforeFront_ = 0;
    std::vector<Input> inputs_;
};

//- The gnuplot script of the maps (written beside zones.dat and velocityMap.dat);
//  colours are floored at a tenth of `velocityFloor` [m/s] (the threshold)
std::string trackBoundaryPlotScript(double initialBedLevel, double velocityFloor);

} // namespace gf
