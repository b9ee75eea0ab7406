/*---------------------------------------------------------------------------*\
Description
    The bed level an erosion law predicts for a measured flow series, and the
    calibration of one of the law's parameters to the observed maximum erosion
    depth (paper §4.4: "the lambda and v_s values were used to calibrate each
    of the models to the maximum erosion depth").

    Prediction: erosion depth e(t) = e(t0) + integral of erosionRate dt
    (trapezoidal rule over the series' times), starting from the observed
    depth at the first time (0 when none). Bed level = initialBedLevel - e.
    With a gf::DebulkingTerm (DebulkingTerm.hpp), the bulked depth relaxes
    back while the flow slows (implicit trapezoidal step); absent by default.

    Calibration: a 1-D root find of maxDepth(p) - observed max depth over the
    law's range for parameter p: a scan of 48 points (log or linear, as the
    law says) brackets the first sign change, bisection then narrows it to a
    relative 1e-10. Without a sign change the scan point of smallest misfit is
    kept and `converged` is false.

    Errors: RMS of (predicted - observed) erosion depth over the times with an
    observation, and predicted max depth - observed max depth.

Usage
    gf::BedLevelPrediction p = gf::predictBedLevel(*law, series);
    gf::ErosionCalibration c = gf::calibrateToMaxDepth(*law, series, "lambda", series.maxObservedErosion());
    gf::BedLevelErrors e = gf::predictionErrors(p, series);
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/DebulkingTerm.hpp"
#include "bulking/ErosionLaw.hpp"
#include "bulking/FlowSeries.hpp"

#include <string>
#include <vector>

namespace gf
{

struct BedLevelPrediction
{
    std::vector<double> erosionDepth;   //!< [m] per time of the series
    std::vector<double> bedLevel;       //!< [m] initialBedLevel - erosionDepth
    double maxErosionDepth = 0.0;       //!< [m], >= 0
};

struct ErosionCalibration
{
    std::string parameter;
    double value = 0.0;
    double maxDepth = 0.0;      //!< the predicted max depth with `value`
    double target = 0.0;
    bool converged = false;
};

struct BedLevelErrors
{
    double rms = 0.0;              //!< [m]
    double maxDepthError = 0.0;    //!< [m], predicted - observed
};

BedLevelPrediction predictBedLevel(const ErosionLaw& law, const FlowSeries& series,
                                   const DebulkingTerm& debulking = DebulkingTerm());

//- Sets the law's parameter to the calibrated value and returns it
ErosionCalibration calibrateToMaxDepth(ErosionLaw& law, const FlowSeries& series,
                                const std::string& parameter, double targetMaxDepth,
                                const DebulkingTerm& debulking = DebulkingTerm());

BedLevelErrors predictionErrors(const BedLevelPrediction& prediction, const FlowSeries& series);

} // namespace gf
