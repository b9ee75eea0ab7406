/*---------------------------------------------------------------------------*\
Description
    gf::MissingEffectStudy: the findMissingEffect workflow on a gf::Model.

    1. Baseline: run the model case; re-tune the baseline parameters (e.g.
       μ_s) by Gauss–Newton on the whitened gap, so that what re-tuning can
       absorb is not mistaken for a missing effect.
    2. Gap: r = W (y - m), whitened by the noise model's covariance, per
       observable and overall.
    3. Detection and naming: one probe run per candidate the model can
       express gives its signature (when the fitted size is beyond the probe,
       a secant from a second probe at that size, re-tuned by one chord
       step); the re-tuning directions are projected out; a candidate that
       is significant with a valid sign is refined by a short nonlinear fit
       (its Δχ² becomes the drop of the gap χ² when it is fitted); gf::EffectAttribution decides, with p-values from
       gf::NullCalibration.
    4. Calibration: for a named effect, a 1-D search of its size with real
       runs (gf::SizeSearch), the baseline re-tuned at each trial size.
    5. Confirmation: the gap per observable before and after.

    Errors in the set-up (unknown effect, budget too small for the
    candidates, no candidate the model can express while candidates were
    asked for) are thrown before any run. A study that reaches its run
    budget stops with an error (a case-tree model keeps its finished runs).

Usage
    gf::MissingEffectStudy study(model, layout, measured, noise, retune, {"rollingResistance",
        "sidewallFriction", "pivSpatialAveraging"}, settings);
    gf::StudyReport report = study.run();
    report.verdict.kind;   // named, ambiguous, unexplained, none
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/EffectAttribution.hpp"
#include "discrepancy/Model.hpp"
#include "discrepancy/NoiseModel.hpp"
#include "discrepancy/SizeSearch.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gf
{

struct RetuneParameter
{
    std::string key;          //!< dictionary path
    double step = 0.01;       //!< finite-difference step
    double minimum = -HUGE_VAL, maximum = HUGE_VAL;
};

struct StudySettings
{
    AttributionSettings attribution;
    int structureDegree = 3;
    int nullSamples = 300;
    unsigned seed = 1;
    int runBudget = 400;              //!< runs allowed; a study that needs more stops
    int maxRetuneIterations = 5;
    int calibrationEvaluations = 14;
    int calibrationRetuneIterations = 2;   //!< Gauss-Newton steps per trial size
    bool secantProbes = true;         //!< second probe at the fitted size, re-tuned
    int refineEvaluations = 6;        //!< nonlinear refinement of significant candidates
    //- Probe sizes instead of the effects' own (by effect name): a model with
    //  sampling noise of its own needs probes well above that noise
    std::map<std::string, double> probeSteps;
};

struct ObservableGap
{
    std::string name;
    int entries = 0;
    double original = 0.0;   //!< χ² of the model case as given
    double before = 0.0;     //!< χ² after re-tuning the baseline
    double after = 0.0;      //!< χ² with the calibrated effect (= before when none)
};

struct StudyReport
{
    Verdict verdict;
    std::vector<CandidateScore> candidates;      //!< expressible ones first, then the others
    std::vector<std::string> notExpressible;
    ParameterValues retuned;                     //!< baseline after re-tuning
    ParameterValues calibratedBaseline;          //!< baseline re-tuned with the effect on
    double omnibus = 0.0, structure = 0.0, structuredGap = 0.0;
    int omnibusDof = 0, structureDof = 0;
    SizeFit fit;                                 //!< of the named effect
    std::string fittedKey;
    std::vector<ObservableGap> gaps;
    double structureBefore = 0.0, structureAfter = 0.0;
    double chi2Before = 0.0, chi2After = 0.0;
    int runs = 0;
    NoiseCovariance noise;
    Eigen::VectorXd measured, modelOriginal, modelBefore, modelAfter;   //!< stacked
};

class MissingEffectStudy
{
public:
    MissingEffectStudy
    (
        Model& model, const ObservableLayout& layout, const ChuteObservables& measured,
        const NoiseModel& noise, std::vector<RetuneParameter> retune,
        const std::vector<std::string>& candidates, StudySettings settings = StudySettings()
    );

    //- Runs needed at least (baseline, one re-tuning step, the probes, a short
    //  calibration and the confirmation)
    int minimumRuns() const;

    StudyReport run();

private:
    struct Retuned { Eigen::VectorXd theta; Eigen::VectorXd model; Eigen::MatrixXd J; };
    struct Trial { double size = 0.0; Eigen::VectorXd theta, model; double chi2 = HUGE_VAL; };

    //- 1-D fit of candidate c's size with the baseline re-tuned at each trial
    SizeFit fitEffect(std::size_t c, const Retuned& base, const Eigen::VectorXd& firstProbe,
                      double linearSize, int evaluations, double deltaChi2, Trial* best);

    ParameterValues values(const Eigen::VectorXd& theta) const;
    Eigen::VectorXd clamp(const Eigen::VectorXd& theta) const;
    //- Stacked observables, or an empty vector when the model has no solution
    Eigen::VectorXd evaluate(const ParameterValues& values);
    double chi2(const Eigen::VectorXd& m) const;
    //- Gauss-Newton on the re-tuned parameters, `fixed` values (an effect) held
    Retuned retune(const Eigen::VectorXd& start, const Eigen::VectorXd& startModel,
                   const ParameterValues& fixed, int maxIterations);
    void checkBudget() const;
    double probeStep(std::size_t c) const;

    Model& model_;
    ObservableLayout layout_;
    Eigen::VectorXd measured_;
    const NoiseModel& noise_;
    NoiseCovariance covariance_;
    Eigen::MatrixXd choleskyL_;
    std::vector<RetuneParameter> retune_;
    std::vector<std::unique_ptr<Effect>> effects_;
    std::vector<const Effect*> expressible_;
    std::vector<std::string> keys_;
    StudySettings settings_;
    int runsAtStart_ = 0;
};

} // namespace gf
