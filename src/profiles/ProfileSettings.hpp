/*---------------------------------------------------------------------------*\
Description
    Everything granularProfiles reads from a case, in SI:

    dem/chuteGeometry (written by demChuteFoam; optional for footage)
        xLength yLow yHigh baseTop [m], flowD43 [m]
    system/postProcessDict (optional)
        Property        | Description                                  | Required | Default           | Units
        binHeight       | height of a profile bin                      | no       | 1 [d43]           | length
        baseTop         | base of the bins (footage without DEM), or   | no       | chuteGeometry     | length
                        | `auto`: the top of PIV's static band         |          |                   |
        d43             | flow d43 (footage without DEM)               | no       | chuteGeometry     | length
        steadyWindow    | (t0 t1), or all: skip detection, use this window | no    | detected          | time
        steadyState     | {interval tolerance heightTolerance trendDuration minimumIntervals duration}
        transient       | {columnWidth regionWidth columnCentre}       | no       | 23, 10 [d43]; centre of the data
        crossSlope      | {binWidth surfaceLayer}: the free surface across the chute (DEM) | no | 1, 2 [d43] | length
    constant/cameraProperties (optional)
        depthOfField [d43 or m] (default 2 d43), pixelSize, frameRate, d43,
        views { SV1 { wall yLow; } SV2 { wall yHigh; } } (defaults SV1 yLow, SV2 yHigh)
    images/<view>/viewInfo (optional)
        A view's pixelSize, frameRate, wall and depthOfField come from
        gf::ViewGeometry (viewInfo, then cameraProperties views/<view>, then
        its top level), as in every stage
    constant/pivCalibration (optional): temperatureFactor k, and the settings it
        holds for (`setup`, gf::PivSetup)

Usage
    gf::ProfileSettings s = gf::ProfileSettings::read(tree, "dem");
    gf::HeightBins bins = s.bins(zTop);
    gf::ProfileSettings::Slice sv1 = s.viewSlice("SV1");
    double toMetresPerSecond = s.pixelSize("SV1")*s.frameRate("SV1");
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/PivSetup.hpp"
#include "caseTree/ViewGeometry.hpp"
#include "profiles/HeightBins.hpp"
#include "profiles/SteadyWindowDetector.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

class ProfileSettings
{
public:
    //- The paper's steady-state tolerances (§2.1, §2.3, after Arran et al. 2024)
    static constexpr double demTolerance = 0.05;
    static constexpr double footageTolerance = 0.10;
    //- Paper §2.5 / §3.3.2 defaults, in d43
    static constexpr double defaultColumnWidth = 23.0;
    static constexpr double defaultRegionWidth = 10.0;
    static constexpr double defaultDepthOfField = 2.0;
    static constexpr double defaultSurfaceLayer = 2.0;

    struct Slice
    {
        std::string name;          //!< dem, demSV1, demSV2
        double yMin = 0, yMax = 0;
        std::string description;
    };

    //- `source`: "dem" or "piv" (chooses the default steady-state tolerance)
    //- The keywords of system/postProcessDict granularProfiles checks (boundary and bulking are
    //  trackBoundary's and bulkingModels': they check them); an unknown one is an error
    static std::vector<std::string> keywords();

    //- view: the view of -source piv (its viewInfo may give d43), empty for DEM
    static ProfileSettings read(const CaseTree& tree, const std::string& source,
                                const std::string& view = "");

    double d43 = 0;
    double baseTop = 0;
    //- postProcessDict `baseTop auto`: from the PIV fields' static band (gf::pivBaseTop),
    //  found by the PIV stage; baseTop holds the DEM's (or 0) until then
    bool baseTopAuto = false;
    double binHeight = 0;
    bool hasGeometry = false;
    double xLength = 0, yLow = 0, yHigh = 0;
    double depthOfField = 0;
    //- gf::CrossSlopeProfile: bin width across the chute and the surface layer's depth [m]
    double crossSlopeBinWidth = 0, surfaceLayer = 0;
    std::optional<std::pair<double, double>> steadyWindow;   //!< given in postProcessDict

    //- The window `steadyWindow all;` stands for: every frame of the record (for records
    //  that hold only steady frames, as demChuteFoam writes them)
    static std::pair<double, double> allFrames();
    SteadyWindowDetector::Options steadyState;
    double columnWidth = 0, regionWidth = 0;
    std::optional<double> columnCentre;
    std::optional<double> temperatureFactor;                 //!< k of constant/pivCalibration
    std::string pivCalibrationFile;
    //- The camera and PIV settings k holds for (constant/pivCalibration `setup`)
    std::optional<PivSetup> calibrationSetup;

    HeightBins bins(double zTop) const { return HeightBins::covering(baseTop, binHeight, zTop); }

    //- Whole width and the near-wall slices of the views (needs dem/chuteGeometry)
    Slice wholeDomain() const;
    Slice viewSlice(const std::string& view) const;
    //- "yLow" or "yHigh"
    std::string wallOf(const std::string& view) const;
    //- The views of constant/cameraProperties (sub-dictionaries of `views`), else SV1 SV2
    std::vector<std::string> viewNames() const;

    //- The view's geometry (gf::ViewGeometry: viewInfo, then cameraProperties views/<view>,
    //  then its top level), with this d43
    ViewGeometry geometry(const std::string& view) const;
    //- The view's pixel size and frame rate; gf::Error naming the files when none has it
    double pixelSize(const std::string& view) const;
    double frameRate(const std::string& view) const;

private:

    const CaseTree* tree_ = nullptr;
};

} // namespace gf
