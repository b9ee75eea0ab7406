/*---------------------------------------------------------------------------*\
Description
    gf::MissingEffectStudy: the findMissingEffect workflow on a gf::Model.

    1. Baseline: run the model case; fit the nuisance parameters (`retune`,
       e.g. μ_s) by bounded Gauss–Newton on the whitened gap.
       With several experiments (the same chute at another width, say:
       ObservableLayout::combine, StudySettings::experiments), every trial
       runs the model once per experiment and the gap stacks them all.
    2. Forward selection, one step per effect added:
       a. detection: omnibus and structure tests of the current residual
          (the free parameters' directions projected out), p-values from
          gf::NullCalibration; no detection ends the selection;
       b. joint fit of each remaining candidate: its size by a bracketing
          search with real runs on both sides of zero (within its range),
          expanded by doubling until χ² rises, refined by golden section,
          every trial with the nuisance parameters and the effects already
          selected re-fitted (profile χ²); Δχ² = the drop of the gap χ²;
       c. gf::EffectAttribution decides (significance α/K, share of the
          structured gap, sign, look-alikes); a candidate whose fit lies on a
          bound of its range, or that pushes a nuisance parameter onto its
          bound, is never named;
       d. the named candidate joins the free parameters and all are re-fitted.
    3. Confirmation gate: the final residual must pass the same omnibus and
       structure tests overall and per observable, and every held-out
       observable (measured but not fitted) must agree with the fitted model
       within its noise and the fit's uncertainty. Verdicts: "named" (the
       set passes), "partly" (explained in part: residual structure remains
       in the observables listed), "unexplained" (nothing named, or the
       closest effect contradicted by a held-out observable), "ambiguous"
       (detected, two look-alikes), "none" (nothing detected).

    Errors in the set-up (unknown effect, budget too small for the
    candidates, no candidate the model can express while candidates were
    asked for, an unknown held-out observable) are thrown before any run. A
    study that reaches its run budget stops with an error (a case-tree model
    keeps its finished runs).

Usage
    gf::MissingEffectStudy study(model, layout, measured, noise, retune, {"rollingResistance",
        "sidewallFriction", "pivSpatialAveraging"}, settings);
    gf::StudyReport report = study.run();
    report.verdict.kind;   // named, partly, ambiguous, unexplained, none
    report.effects;        // the selected set, in the order added
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Error.hpp"
#include "discrepancy/EffectAttribution.hpp"
#include "discrepancy/Model.hpp"
#include "discrepancy/NoiseModel.hpp"
#include "discrepancy/SizeSearch.hpp"

#include <cmath>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gf
{

//- The study reached StudySettings::runBudget (its finished runs are kept)
class RunBudgetExhausted : public Error
{
public:
    using Error::Error;
};

//- A free parameter of a fit: a nuisance parameter (re-tuned baseline entry) or
//  a selected effect's entry, by absolute value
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
    int maxRetuneIterations = 5;      //!< Gauss-Newton steps of the baseline and final fits
    int candidateRetuneIterations = 6;   //!< Gauss-Newton steps per trial size
    int bracketSteps = 6;             //!< doublings of the bracket beyond the first probe
    int refineEvaluations = 6;        //!< golden-section trials inside each candidate's bracket
    int calibrationEvaluations = 8;   //!< further trials for the interval of a selected effect
    int maxEffects = 3;               //!< forward selection stops after this many
    int refitIterations = 5;          //!< Gauss-Newton steps of the final joint fit (0: none)
    //- Observables measured and checked in the confirmation, but not fitted
    std::vector<std::string> heldOut;
    //- Probe sizes instead of the effects' own (by effect name): a model with
    //  sampling noise of its own needs probes well above that noise
    std::map<std::string, double> probeSteps;
    //- Several experiments (a layout combined of several, ObservableLayout::combine): per
    //  experiment, the entries set on top of every trial (e.g. the chute width of a
    //  designed second experiment); empty for one experiment as the model case is
    std::vector<ParameterValues> experiments;
    //- Catalogue effects outside the candidates that a named set is checked against
    //  (look-alikes: never named, but a named effect that one of them replaces as well
    //  is "ambiguous"); unset: every catalogue effect the model can express that is
    //  not a candidate; empty: none
    std::optional<std::vector<std::string>> lookAlikes;
};

struct ObservableGap
{
    std::string name;
    int entries = 0;
    double original = 0.0;   //!< χ² of the model case as given
    double before = 0.0;     //!< χ² after re-tuning the baseline
    double after = 0.0;      //!< χ² with the calibrated effect(s) (= before when none)
    bool heldOut = false;    //!< measured but not fitted
    //- Confirmation of the final fit: p of the block's χ² and structure tests
    //  (held out: of its predictive χ²); passed at α/2 over the blocks
    double pAfter = 1.0, structurePAfter = 1.0;
    bool passed = true;
};

//- A selected effect and its calibration
struct SelectedEffect
{
    std::string name, key;
    SizeFit fit;              //!< size, interval (lower, upper) and trials
    double deltaChi2 = 0.0;   //!< drop of the gap χ² when it was added
};

struct StudyReport
{
    Verdict verdict;
    std::vector<CandidateScore> candidates;      //!< of the first step: expressible ones first
    std::vector<std::vector<CandidateScore>> steps;   //!< the scores of every selection step
    std::vector<std::string> notExpressible;
    std::vector<SelectedEffect> effects;         //!< the selected set, in the order added
    std::vector<std::string> boundNotes;         //!< parameters on a bound, effects dropped
    ParameterValues retuned;                     //!< baseline after re-tuning
    ParameterValues calibratedBaseline;          //!< baseline re-tuned with the effect(s) on
    double omnibus = 0.0, structure = 0.0, structuredGap = 0.0;
    int omnibusDof = 0, structureDof = 0;
    //- Of the final residual (after the selected effects)
    double omnibusPAfter = 1.0, structurePAfter = 1.0;
    SizeFit fit;                                 //!< of the first selected effect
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
    //- Several experiments: the measured observables of each (layout.experiments() of them,
    //  settings.experiments their entries); each trial runs the model once per experiment
    MissingEffectStudy
    (
        Model& model, const ObservableLayout& layout, const std::vector<ChuteObservables>& measured,
        const NoiseModel& noise, std::vector<RetuneParameter> retune,
        const std::vector<std::string>& candidates, StudySettings settings = StudySettings()
    );

    //- Runs needed at least (baseline, one re-tuning step, two probes per
    //  candidate and the confirmation; times the experiments)
    int minimumRuns() const;

    StudyReport run();

private:
    //- A model fitted with some parameters free (absolute values x) and others held
    struct Fit
    {
        Eigen::VectorXd x, model;     //!< model: stacked, every row
        Eigen::MatrixXd J;            //!< d model / d x, every row
        double chi2 = HUGE_VAL;       //!< on the fitted rows
    };
    //- One candidate fitted with the free parameters of the current step
    struct CandidateFit
    {
        double size = 0.0, chi2 = HUGE_VAL;
        Fit fit;
        SizeFit trials;               //!< every trial size and its χ²
        //- every trial's fit of the free parameters (size, fit), and their linear
        //  response per unit size: where a refinement of the size starts its trials
        std::vector<std::pair<double, Fit>> trialFits;
        Eigen::VectorXd perSize;
        Eigen::VectorXd signature;    //!< (model - current)/size, every row
        std::string note;             //!< why it cannot be named ("" when it can)
    };
    struct Selection
    {
        std::vector<RetuneParameter> free;   //!< nuisance parameters, then effects
        Fit fit;
        Verdict stopped;                     //!< the decision that ended the selection
        Verdict rival;                       //!< an ambiguous step taken tentatively
        std::vector<std::string> onBound;    //!< parameters of the final fit on a bound
    };

    //- Bounded Gauss-Newton on the free parameters, `fixed` values held. For a model
    //  without sampling noise a step that does not lower χ² is tried once more with the
    //  central-difference Jacobian of steps an eighth as long (a narrow valley near a
    //  flow that nearly stops, where the one-sided secant is not a descent direction)
    Fit solve(const std::vector<RetuneParameter>& free, const Eigen::VectorXd& start,
              const ParameterValues& fixed, int maxIterations, Eigen::VectorXd startModel = {});
    //- The model's derivatives by the free parameters: one-sided differences of each
    //  parameter's step, or central ones of `fraction` of it
    Eigen::MatrixXd jacobian(const std::vector<RetuneParameter>& free, const Fit& at,
                             const ParameterValues& fixed, double fraction = 1.0, bool central = false);
    //- A model with sampling noise of its own: the step of a one-sided difference widened
    //  (up to maxWidenings times) until its signal is jacobianSignal times the noise of
    //  the two runs' difference (else `step`), within half the parameter's range
    double widerStep(const RetuneParameter& q, double step, const Eigen::VectorXd& difference) const;
    static constexpr double jacobianSignal = 4.0;
    static constexpr int maxWidenings = 2;
    //- The share of each parameter's step of the central differences (exactJacobian, and
    //  the retry of a step that did not lower χ²)
    static constexpr double exactStepFraction = 0.125;
    //- Whether derivatives by `free` are taken by central differences of an eighth of each
    //  step: for a model without sampling noise once an effect is among them
    bool exactJacobian(const std::vector<RetuneParameter>& free) const;
    //- The Jacobian of a Gauss-Newton step: central (exactJacobian) or one-sided differences
    Eigen::MatrixXd fitJacobian(const std::vector<RetuneParameter>& free, const Fit& at,
                                const ParameterValues& fixed);
    //- The Jacobian the detection tests of a selection step remove from the residual (what
    //  a re-fit of the free parameters can still explain): central where exactJacobian,
    //  else the fit's own
    Eigen::MatrixXd testJacobian(const std::vector<RetuneParameter>& free, const Fit& current);
    //- Bracketing search of candidate c's size, the free parameters re-fitted per trial
    CandidateFit fitCandidate(std::size_t c, const std::vector<RetuneParameter>& free,
                              const Fit& current, int refine);
    //- A one-sided probe that raised χ² though its secant's gain, beyond the free
    //  parameters', is this many standard deviations: probed again shorter (a model
    //  without sampling noise). Below a candidate test's critical z (2.9-3.1 at α = 0.01
    //  shared over 3-6 candidates, more for an estimated noise): a gain that could be
    //  named is never left to an overshooting probe
    static constexpr double shortProbeZ = 2.5;
    //- A candidate's χ² against its size: each trial a joint fit of the free parameters,
    //  started between the fits of the trials on either side (interpolated), or beyond
    //  the outermost from the nearest shifted by their linear response to the effect
    struct SizeProfile
    {
        using Trials = std::vector<std::pair<double, Fit>>;
        MissingEffectStudy& study;
        const std::vector<RetuneParameter>& free;
        const std::string& key;
        double base;
        Trials trials;                 //!< (size, fit); one at size 0 at least
        Eigen::VectorXd perSize;

        //- χ² at size s (a trial made once)
        double operator()(double s);
        //- The trial of the smallest χ² so far, and its size
        Trials::const_iterator bestTrial() const;
        double best() const { return bestTrial()->first; }
    };
    //- The first trial sizes of candidate c: the probe's side of zero, then the other
    std::vector<double> probeSides(std::size_t c) const;
    //- The free parameters' response per unit size of candidate c (one run at `side`)
    Eigen::VectorXd linearResponse(std::size_t c, const std::vector<RetuneParameter>& free,
                                   const Fit& current, double side);
    //- The interval that holds the smallest χ², doubled from the best trial downhill
    std::pair<double, double> bracket(std::size_t c, SizeProfile& profile);
    //- Why the fit cannot be named: on a bound of the range or of a free parameter ("": it can)
    std::string boundNote(std::size_t c, const std::vector<RetuneParameter>& free,
                          const CandidateFit& cf) const;
    //- x on a finite bound (to round-off)
    static bool atBound(double x, double bound);
    //- One forward-selection step: scores and decision; the named candidate's fit in `added`
    Verdict selectionStep(const std::vector<RetuneParameter>& free, const Fit& current,
                          std::vector<std::size_t>& remaining, std::vector<CandidateScore>& scores,
                          CandidateFit& added, double& omnibus, double& structure);
    Selection select(StudyReport& report, const Fit& base);
    //- Backward elimination of selected effects that the others make redundant
    void eliminate(StudyReport& report, Selection& s);
    //- The two best candidates fitted together when no single one passes; true when
    //  the pair leaves a residual the noise explains (both are then selected)
    bool pairLookAhead(StudyReport& report, Selection& s, const std::vector<CandidateScore>& scores,
                       std::vector<std::size_t>& remaining);
    //- The final joint fit of the selected set and their sizes and intervals
    void refitSelected(StudyReport& report, Selection& s);
    //- The confirmation gate: per observable (fitted and held out) and overall
    void confirm(StudyReport& report, const Selection& s);
    //- Step 1 of run(): the baseline's run (`original`) and the nuisance parameters re-tuned,
    //  with a note for each one left on its bound
    Fit retunedBaseline(StudyReport& report, Eigen::VectorXd& original);
    //- The candidates the model cannot express, and the calibrated baseline of the selected set
    void recordCalibration(StudyReport& report, const Selection& s) const;
    //- The gap per observable and the structured gap, before and after the selected set
    void recordGaps(StudyReport& report, const Eigen::VectorXd& original, const Fit& base,
                    const Selection& s) const;
    //- The verdict of a non-empty selection: named, partly or unexplained (contradicted)
    void decideSelected(StudyReport& report, const Selection& s);
    //- A named set checked against the look-alikes outside the candidates: each named
    //  effect replaced by each look-alike (its size by the same bracketing search, the
    //  other free parameters re-fitted); one that fits as well (χ² within beatMargin
    //  null scales) makes the verdict "ambiguous" (MissingEffectLookAlikes.cpp)
    void checkLookAlikes(StudyReport& report, const Selection& s);
    //- Free parameter i (a named effect) replaced by each look-alike in turn; those that
    //  fit as well are added to `alike`, with their sizes and χ² in `found`
    void replaceByLookAlikes(StudyReport& report, const Selection& s, std::size_t i,
                             std::vector<std::string>& alike, std::ostringstream& found);
    //- Refines a named candidate's size and adds it to the free parameters
    SelectedEffect calibrate(std::size_t c, CandidateFit cf, Selection& s);
    RetuneParameter effectParameter(std::size_t c) const;

    //- Free parameter i at value x lies on a bound (a one-sided effect at zero excepted:
    //  it is redundant, which backward elimination handles)
    bool onBound(const std::vector<RetuneParameter>& free, std::size_t i, double x) const;
    ParameterValues values(const std::vector<RetuneParameter>& free, const Eigen::VectorXd& x,
                           const ParameterValues& fixed) const;
    Eigen::VectorXd clamp(const std::vector<RetuneParameter>& free, Eigen::VectorXd x) const;
    //- Stacked observables, or an empty vector when the model has no solution
    Eigen::VectorXd evaluate(const ParameterValues& values);
    //- Whitened residual on the fitted rows
    Eigen::VectorXd whitenedResidual(const Eigen::VectorXd& m) const;
    //- Whitened columns on the fitted rows
    Eigen::MatrixXd whitenedColumns(const Eigen::MatrixXd& A) const;
    double chi2(const Eigen::VectorXd& m) const;
    void checkBudget() const;
    double probeStep(std::size_t c) const;
    std::size_t index(const std::string& effect) const;

    Model& model_;
    ObservableLayout layout_, fitLayout_;
    std::vector<Eigen::Index> fitRows_;          //!< rows of layout_ that are fitted
    Eigen::VectorXd measured_;
    const NoiseModel& noise_;
    NoiseCovariance covariance_;
    Eigen::MatrixXd choleskyL_, fitCholeskyL_;
    std::vector<RetuneParameter> retune_;
    std::vector<std::unique_ptr<Effect>> effects_;
    //- The candidates the model can express, then the look-alikes (from candidates_ on)
    std::vector<const Effect*> expressible_;
    std::vector<std::string> keys_;
    std::size_t candidates_ = 0;                 //!< expressible candidates (the rest look-alikes)
    std::vector<std::unique_ptr<Effect>> lookAlikeEffects_;
    StudySettings settings_;
    int runsAtStart_ = 0;
    double omnibusScale_ = 1.0;                  //!< null scale of the omnibus statistic
    std::pair<int, int> lastDof_{0, 0};          //!< of the last step's omnibus, structure
    double lastStructuredGap_ = 0.0;
    //- Steps widened by widerStep, by key (the next Jacobian starts from them)
    std::map<std::string, double> noisyStep_;
};

} // namespace gf
