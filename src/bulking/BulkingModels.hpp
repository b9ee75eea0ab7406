/*---------------------------------------------------------------------------*\
Description
    The bulkingModels stage on a case directory (docs/bulkingModels.md): the
    erosion laws named in system/postProcessDict (sub-dictionary bulking),
    driven by the v_f(t) and h(t) that trackBoundary measured
    (postProcessing/trackBoundary/zones.dat), each calibrated to the observed
    maximum erosion depth (or with the parameters given), compared with the
    observed bed level. Writes postProcessing/bulkingModels/:

        bedLevel.dat      time, observed bed level and erosion depth, each law's bed level
        errors.dat        per law: calibrated parameter, RMS and max-depth errors
        bulkingModels.gp  gnuplot script of bulkingModels.png (paper Fig 10 style)

    Property      | Description                                      | Default          | Units
    models        | erosion laws, by name                            | all registered   | words
    smoothingTime | moving average of v_f before dv_f/dt             | 0.05             | s
    d43           | flow d43 (bernard2014)                           | dem/chuteGeometry flowD43 | m
    <law>Coeffs   | the law's coefficients; else read from bulking   |                  |
    <law>Coeffs/fit | parameter calibrated to the max depth, or none | the law's first  | word
    debulkingRate | debulking term k (DebulkingTerm.hpp); also in <law>Coeffs | 0  | 1/s

Usage
    gf::BulkingModels stage(tree);
    for (const auto& r : stage.run()) ...
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/BedLevelModel.hpp"
#include "bulking/ErosionLaw.hpp"
#include "bulking/FlowSeries.hpp"
#include "caseTree/CaseTree.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gf
{

class BulkingModels
{
public:
    struct Result
    {
        std::string name;
        std::shared_ptr<ErosionLaw> law;
        DebulkingTerm debulking;   //!< absent unless debulkingRate is given
        std::optional<ErosionCalibration> calibration;
        BedLevelPrediction prediction;
        BedLevelErrors errors;
    };

    //- `zonesFile` empty: postProcessing/trackBoundary/zones.dat
    explicit BulkingModels(const CaseTree& tree, const fs::path& zonesFile = {});

    //- The `bulking` sub-dictionary of a case's system/postProcessDict (empty when absent)
    static Dictionary bulkingDict(const CaseTree& tree);
    //- The keywords of postProcessDict bulking: models, smoothingTime, d43 and the built-in laws'
    //  coefficients, in bulking or in <law>Coeffs of every registered law (an unknown one is an
    //  error; a registered law with coefficients of other names reads them from its own case)
    static std::vector<std::string> keywords();
    //- The flow d43 [m]: `d43` of `bulking`, else flowD43 of `geometry`'s
    //  dem/chuteGeometry, else 0; when found, set in `bulking` for its [d43] units
    static double flowD43(const CaseTree& geometry, Dictionary& bulking);

    const FlowSeries& series() const { return series_; }
    const std::vector<std::string>& models() const { return models_; }
    fs::path outputDir() const { return tree_.postProcessing("bulkingModels"); }

    //- Calibrate, predict, write the outputs
    std::vector<Result> run() const;

private:
    const CaseTree& tree_;
    Dictionary bulking_;
    double d43_ = 0.0;
    FlowSeries series_;
    std::vector<std::string> models_;
};

//- Fig 10 style plot of bedLevel.dat: observed solid blue, predictions dotted
std::string bulkingPlotScript(const std::vector<std::string>& laws, double initialBedLevel);

} // namespace gf
