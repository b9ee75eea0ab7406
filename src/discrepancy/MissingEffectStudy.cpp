/*---------------------------------------------------------------------------*\
Description
    gf::MissingEffectStudy (see the header): set-up and the forward
    selection. The fits are in MissingEffectFit.cpp, the confirmation gate in
    MissingEffectConfirmation.cpp.
\*---------------------------------------------------------------------------*/
#include "discrepancy/MissingEffectStudy.hpp"

#include "caseDict/Error.hpp"
#include "discrepancy/EffectRegistry.hpp"
#include "discrepancy/GapStatistics.hpp"
#include "discrepancy/NullCalibration.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

bool MissingEffectStudy::atBound(double x, double bound)
{
    return std::isfinite(bound) && std::abs(x - bound) <= 1e-9*(1.0 + std::abs(bound));
}


MissingEffectStudy::MissingEffectStudy
(
    Model& model, const ObservableLayout& layout, const ChuteObservables& measured,
    const NoiseModel& noise, std::vector<RetuneParameter> retune,
    const std::vector<std::string>& candidates, StudySettings settings
)
:
    MissingEffectStudy(model, layout, std::vector<ChuteObservables>{measured}, noise,
                       std::move(retune), candidates, std::move(settings))
{}


MissingEffectStudy::MissingEffectStudy
(
    Model& model, const ObservableLayout& layout, const std::vector<ChuteObservables>& measured,
    const NoiseModel& noise, std::vector<RetuneParameter> retune,
    const std::vector<std::string>& candidates, StudySettings settings
)
:
    model_(model), layout_(layout), fitLayout_(layout), measured_(layout.stack(measured)),
    noise_(noise), retune_(std::move(retune)), settings_(settings)
{
    if (settings_.experiments.empty()) settings_.experiments.resize(layout_.experiments());
    if (settings_.experiments.size() != layout_.experiments())
    {
        throw Error("the settings of " + std::to_string(settings_.experiments.size())
                    + " experiments for a layout of " + std::to_string(layout_.experiments()));
    }
    for (const std::string& name : candidates)
    {
        effects_.push_back(EffectRegistry::instance().create(name));
        const Effect* e = effects_.back().get();
        if (e->lookAlikeOnly()) throw Error("candidates: '" + name + "' is " + e->lookAlikeOnlyReason());
        if (e->expressibleBy(model_.kind()))
        {
            expressible_.push_back(e);
            keys_.push_back(e->key(model_.kind()));
        }
    }
    if (!candidates.empty() && expressible_.empty())
    {
        throw Error("none of the candidate effects can be expressed by a "
                    + model_.kind() + " model");
    }
    candidates_ = expressible_.size();
    const std::vector<std::string> lookAlikes = settings_.lookAlikes
        ? *settings_.lookAlikes : EffectRegistry::instance().names();
    for (const std::string& name : lookAlikes)
    {
        if (std::find(candidates.begin(), candidates.end(), name) != candidates.end())
        {
            if (settings_.lookAlikes) throw Error("lookAlikes: '" + name + "' is a candidate");
            continue;
        }
        lookAlikeEffects_.push_back(EffectRegistry::instance().create(name));
        const Effect* e = lookAlikeEffects_.back().get();
        if (!e->expressibleBy(model_.kind())) continue;
        // an entry an experiment sets is its condition, a re-tuned one is fitted already:
        // no look-alike can vary it
        const std::string key = e->key(model_.kind());
        if (std::none_of(settings_.experiments.begin(), settings_.experiments.end(),
                         [&key](const ParameterValues& x) { return x.count(key) > 0; })
         && std::none_of(retune_.begin(), retune_.end(),
                         [&key](const RetuneParameter& q) { return q.key == key; }))
        {
            expressible_.push_back(e);
            keys_.push_back(key);
        }
    }
    for (const auto& [name, step] : settings_.probeSteps)
    {
        if (std::none_of(expressible_.begin(), expressible_.end(),
                         [&name](const Effect* e) { return e->name() == name; })
         && std::none_of(effects_.begin(), effects_.end(),
                         [&name](const auto& e) { return e->name() == name; }))
        {
            throw Error("probeSteps: '" + name + "' is neither a candidate nor a look-alike");
        }
        if (!(step != 0.0))
        {
            throw Error("probeSteps: the probe of '" + name + "' must not be zero");
        }
    }
    for (const RetuneParameter& p : retune_)
    {
        if (!(p.step != 0.0))
        {
            throw Error("re-tuned parameter '" + p.key + "' needs a non-zero step");
        }
    }

    // an experiment's entries are its conditions, not fitted
    for (const ParameterValues& e : settings_.experiments)
    {
        for (const auto& [key, value] : e)
        {
            const auto candidateKeys = keys_.begin() + std::ptrdiff_t(candidates_);
            const bool fitted = std::find(keys_.begin(), candidateKeys, key) != candidateKeys
                || std::any_of(retune_.begin(), retune_.end(), [&](const RetuneParameter& p) { return p.key == key; });
            if (fitted)
            {
                throw Error("experiment entry '" + key + "' is also a candidate's or a re-tuned"
                            " parameter: an experiment's conditions are set, not fitted");
            }
        }
    }

    // the fitted observables: all but the held-out ones (in every experiment)
    std::vector<std::string> fitted;
    for (const ObservableBlock& b : layout_.blocks())
    {
        if (std::find(settings_.heldOut.begin(), settings_.heldOut.end(), b.observable)
            == settings_.heldOut.end())
        {
            fitted.push_back(b.name);
        }
    }
    for (const std::string& h : settings_.heldOut)
    {
        if (std::none_of(layout_.blocks().begin(), layout_.blocks().end(),
                         [&h](const ObservableBlock& b) { return b.observable == h; }))
        {
            throw Error("heldOut: '" + h + "' is not one of the compared observables");
        }
    }
    if (fitted.empty())
    {
        throw Error("heldOut: every observable is held out; at least one must be fitted");
    }
    fitLayout_ = layout_.subset(fitted);
    for (const std::string& name : fitted)
    {
        const ObservableBlock& b = layout_.block(name);
        for (std::size_t k = 0; k < b.size; ++k) fitRows_.push_back(Eigen::Index(b.begin + k));
    }

    covariance_ = noise_.estimate();
    const Eigen::LLT<Eigen::MatrixXd> llt(covariance_.matrix);
    if (llt.info() != Eigen::Success)
    {
        throw Error("the noise covariance is not positive definite");
    }
    choleskyL_ = llt.matrixL();
    fitCholeskyL_ = Eigen::LLT<Eigen::MatrixXd>(covariance_.matrix(fitRows_, fitRows_)).matrixL();
    checkBudget();
}


int MissingEffectStudy::minimumRuns() const
{
    // baseline, one re-tuning step, a probe on each side of zero per candidate (each
    // with one re-tuning step), one run more
    const int p = int(retune_.size());
    return int(layout_.experiments())
        *(1 + (p > 0 ? 1 + p : 0) + int(candidates_)*2*(p > 0 ? 2 + p : 1) + 1);
}


double MissingEffectStudy::probeStep(std::size_t c) const
{
    const auto it = settings_.probeSteps.find(expressible_[c]->name());
    return it == settings_.probeSteps.end() ? expressible_[c]->probeStep() : it->second;
}


std::size_t MissingEffectStudy::index(const std::string& effect) const
{
    std::size_t c = 0;
    while (c < expressible_.size() && expressible_[c]->name() != effect) ++c;
    return c;
}


void MissingEffectStudy::checkBudget() const
{
    if (settings_.runBudget < minimumRuns())
    {
        throw Error("run budget " + std::to_string(settings_.runBudget) + " is too small for "
                    + std::to_string(candidates_) + " candidate(s) and "
                    + std::to_string(retune_.size()) + " re-tuned parameter(s): at least "
                    + std::to_string(minimumRuns()) + " runs are needed");
    }
}


bool MissingEffectStudy::onBound(const std::vector<RetuneParameter>& free, std::size_t i, double x) const
{
    const RetuneParameter& q = free[i];
    const bool zeroEffect = i >= retune_.size() && atBound(q.minimum, model_.baseline(q.key));
    return atBound(x, q.maximum) || (atBound(x, q.minimum) && !zeroEffect);
}


RetuneParameter MissingEffectStudy::effectParameter(std::size_t c) const
{
    const Effect& e = *expressible_[c];
    const double base = model_.baseline(keys_[c]);
    return {keys_[c], std::abs(probeStep(c)), base + e.minimumSize(), base + e.maximumSize()};
}


Verdict MissingEffectStudy::selectionStep
(
    const std::vector<RetuneParameter>& free, const Fit& current, std::vector<std::size_t>& remaining,
    std::vector<CandidateScore>& scores, CandidateFit& added, double& omnibus, double& structure
)
{
    const Eigen::MatrixXd Jtest = testJacobian(free, current);
    const Eigen::MatrixXd S = structureBasis(fitLayout_, settings_.structureDegree);
    std::vector<CandidateFit> fits;
    Eigen::MatrixXd G(measured_.size(), Eigen::Index(remaining.size()));
    std::vector<const Effect*> candidates;
    std::vector<std::string> keys, vetoes;
    for (std::size_t k = 0; k < remaining.size(); ++k)
    {
        fits.push_back(fitCandidate(remaining[k], free, current, settings_.refineEvaluations));
        G.col(Eigen::Index(k)) = fits.back().signature;
        candidates.push_back(expressible_[remaining[k]]);
        keys.push_back(keys_[remaining[k]]);
        vetoes.push_back(fits.back().note);
    }
    const Eigen::MatrixXd Sw = fitCholeskyL_.triangularView<Eigen::Lower>().solve(S);
    GapStatistics stats = GapStatistics::compute(whitenedResidual(current.model),
                                                 whitenedColumns(Jtest), Sw, whitenedColumns(G));
    std::vector<double> linear = stats.size;
    for (std::size_t k = 0; k < fits.size(); ++k)
    {
        // no run at a positive size lowered χ², and the linear size lies beyond the range:
        // the linear Δχ² is no fit (it named side-wall friction at a linear size of 47)
        if (fits[k].size == 0.0 && candidates[k]->oneSided() && vetoes[k].empty()
         && stats.size[k] > candidates[k]->maximumSize())
        {
            std::ostringstream m;
            m << "no run at a positive size lowered χ² and the linear size (" << stats.size[k]
              << ") lies beyond the range";
            vetoes[k] = m.str();
        }
        // the joint fit replaces the linear one where it found a size (a size at zero
        // keeps the linear one: its sign says whether the gap runs the effect backwards)
        if (fits[k].size != 0.0 && std::isfinite(fits[k].chi2))
        {
            stats.deltaChi2[k] = std::max(0.0, current.chi2 - fits[k].chi2);
            stats.size[k] = fits[k].size;
        }
    }
    const Eigen::MatrixXd Jrows = Jtest(fitRows_, Eigen::all);
    const Eigen::MatrixXd Grows = G(fitRows_, Eigen::all);
    const NullCalibration null(noise_, Jrows, S, Grows, settings_.nullSamples, settings_.seed,
                               fitRows_);
    // the scale of the intervals and of the Δχ² tests that follow this step
    omnibusScale_ = null.omnibus.scale;
    // each candidate's fitted residual against the omnibus null (one dof less per fit)
    std::vector<double> residualP;
    for (const CandidateFit& f : fits)
    {
        const double dof = null.omnibus.dof;
        residualP.push_back(std::isfinite(f.chi2) && dof > 1.0
            ? ScaledChiSquared{null.omnibus.scale, dof - 1.0}.survival(f.chi2) : 0.0);
    }
    const Verdict v = EffectAttribution(settings_.attribution)
        .decide(stats, null, candidates, keys, fitLayout_, scores, vetoes, residualP, candidates_);
    for (std::size_t k = 0; k < fits.size(); ++k)
    {
        scores[k].probeStep = probeStep(remaining[k]);
        scores[k].linearSize = linear[k];
        scores[k].trials = fits[k].trials.trace;
    }
    omnibus = stats.omnibus;
    structure = stats.structure;
    lastDof_ = {stats.omnibusDof, stats.structureDof};
    lastStructuredGap_ = stats.structuredGap;
    if (v.kind == "named" || v.kind == "ambiguous")   // the best, or the better of a pair
    {
        for (std::size_t k = 0; k < fits.size(); ++k)
        {
            if (candidates[k]->name() == v.effect) added = fits[k];
        }
    }
    return v;
}


SelectedEffect MissingEffectStudy::calibrate(std::size_t c, CandidateFit cf, Selection& s)
{
    // refine the size inside the bracket around the best trial, the other free
    // parameters re-fitted per trial; then add the effect to the free parameters
    const std::string& key = keys_[c];
    const double base = model_.baseline(key);
    const Effect& e = *expressible_[c];
    // each trial started along the valley the candidate's trials found (from the fit
    // without the effect, a trial near a flow that nearly stops ends far from its floor)
    // (fitCandidate's trials hold size 0 at least, and their response has a row per free parameter)
    SizeProfile trials{*this, s.free, key, base, std::move(cf.trialFits), std::move(cf.perSize)};
    std::vector<double> sizes;
    for (const auto& [size, value] : cf.trials.trace) sizes.push_back(size);
    std::sort(sizes.begin(), sizes.end());
    const auto at = std::find(sizes.begin(), sizes.end(), cf.size);
    const double a = at == sizes.begin() ? cf.size : *(at - 1);
    const double b = at + 1 == sizes.end() ? cf.size : *(at + 1);
    SizeFit fit = cf.trials;
    auto profile = [&](double size) -> double
    {
        const std::size_t before = trials.trials.size();
        const double value = trials(size);
        if (trials.trials.size() > before) fit.trace.emplace_back(size, value);
        return value;
    };
    if (settings_.calibrationEvaluations >= 2 && b > a)
    {
        SizeSearch(settings_.calibrationEvaluations).minimise(profile, a, b, 1.0);
    }
    const auto best = trials.bestTrial();
    fit.size = best->first;
    fit.chi2 = best->second.chi2;
    fit.evaluations = int(fit.trace.size());
    // the 95 % interval: where a parabola through the three best trials rises by 3.84
    // times the null scale of the omnibus statistic
    // (a noisy model: a parabola fitted to every trial near the best, whose noise the
    // three best alone would take for curvature)
    if (noise_.settings().modelNoise > 0.0)
    {
        const double m = noise_.settings().modelNoise;
        regressionInterval(fit, 3.84*omnibusScale_, e.minimumSize(), e.maximumSize(),
                           m/(1.0 + m), double(fitRows_.size()));
    }
    else
    {
        parabolaInterval(fit, 3.84*omnibusScale_, e.minimumSize(), e.maximumSize());
    }

    Fit joined;
    joined.x.resize(best->second.x.size() + 1);
    joined.x << best->second.x, base + best->first;
    joined.model = best->second.model;
    joined.chi2 = best->second.chi2;
    s.free.push_back(effectParameter(c));
    joined.J = jacobian(s.free, joined, {});
    s.fit = joined;
    SelectedEffect selected;
    selected.name = e.name();
    selected.key = key;
    selected.fit = fit;
    return selected;
}


bool MissingEffectStudy::pairLookAhead
(
    StudyReport& report, Selection& s, const std::vector<CandidateScore>& scores,
    std::vector<std::size_t>& remaining
)
{
    if (settings_.maxEffects < 2) return false;
    // the significant candidates of valid sign (scores follow `remaining`), best first
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < scores.size(); ++k)
    {
        if (scores[k].signOk && scores[k].significant && scores[k].size != 0.0) order.push_back(k);
    }
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return scores[a].deltaChi2 > scores[b].deltaChi2; });
    if (order.size() > 4) order.resize(4);
    const double level = settings_.attribution.significance/double(std::max<std::size_t>(1, candidates_));
    const double dof = double(fitRows_.size()) - double(s.free.size() + 2);
    struct Pair { std::size_t a = 0, b = 0; Fit fit; std::vector<RetuneParameter> free; };
    std::vector<Pair> passed;
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        for (std::size_t j = i + 1; j < order.size(); ++j)
        {
            Pair pair{remaining[order[i]], remaining[order[j]], Fit(), s.free};
            Eigen::VectorXd x(Eigen::Index(s.free.size() + 2));
            x.head(Eigen::Index(s.free.size())) = s.fit.x;
            for (std::size_t k : {i, j})
            {
                const std::size_t c = remaining[order[k]];
                pair.free.push_back(effectParameter(c));
                x(Eigen::Index(pair.free.size() - 1)) = std::clamp(model_.baseline(keys_[c]) + scores[order[k]].size,
                    pair.free.back().minimum, pair.free.back().maximum);
            }
            // from both single sizes, and (a model without sampling noise, whose runs are
            // cheap) from each with the other at zero: each alone took the whole gap (near a
            // flow that nearly stops, side-wall friction alone 10× its share), and from their
            // sum Gauss-Newton does not reach the pair's valley
            pair.fit = solve(pair.free, x, {}, 2*settings_.maxRetuneIterations);
            // the pair's two effects follow the selected set in pair.free
            for (std::size_t at = s.free.size(); settings_.attribution.runnerMustFit && at < pair.free.size(); ++at)
            {
                // this one at its baseline (zero), the other at its single size
                const RetuneParameter& q = pair.free[at];
                Eigen::VectorXd start = x;
                start(Eigen::Index(at)) = std::clamp(model_.baseline(q.key), q.minimum, q.maximum);
                Fit f = solve(pair.free, start, {}, 2*settings_.maxRetuneIterations);
                if (f.chi2 < pair.fit.chi2) pair.fit = std::move(f);
            }
            if (!std::isfinite(pair.fit.chi2)) continue;
            bool bound = false;
            for (std::size_t k = 0; k < pair.free.size(); ++k)
            {
                const double v = pair.fit.x(Eigen::Index(k));
                bound |= atBound(v, pair.free[k].minimum) || atBound(v, pair.free[k].maximum);
            }
            // clearly better than the better of the two alone (look-alikes fitted together
            // explain no more than one of them), and a residual the noise explains
            const double single = s.fit.chi2 - std::max(scores[order[i]].deltaChi2, scores[order[j]].deltaChi2);
            const double gain = single - pair.fit.chi2;
            if (bound || !(gain >= settings_.attribution.beatMargin)
             || chiSquaredSurvival(gain/omnibusScale_, 1.0) >= level
             || ScaledChiSquared{omnibusScale_, dof}.survival(pair.fit.chi2) < 0.5*settings_.attribution.significance)
            {
                continue;
            }
            passed.push_back(std::move(pair));
        }
    }
    if (passed.empty()) return false;
    const Pair& best = *std::min_element(passed.begin(), passed.end(),
        [](const Pair& x, const Pair& y) { return x.fit.chi2 < y.fit.chi2; });
    const double chi2Before = s.fit.chi2;
    s.free = best.free;
    s.fit = best.fit;
    for (std::size_t c : {best.a, best.b})
    {
        SelectedEffect e;
        e.name = expressible_[c]->name();
        e.key = keys_[c];
        e.deltaChi2 = chi2Before - best.fit.chi2;
        report.effects.push_back(e);
        remaining.erase(std::find(remaining.begin(), remaining.end(), c));
    }
    std::ostringstream note;
    note << "no single candidate passed; " << report.effects[report.effects.size() - 2].name << " and "
         << report.effects.back().name << " fitted together (χ² " << chi2Before << " -> " << best.fit.chi2
         << ", the best of " << passed.size() << " pair(s) that passed)";
    report.boundNotes.push_back(note.str());
    return true;
}


void MissingEffectStudy::refitSelected(StudyReport& report, Selection& s)
{
    // a final joint fit of every free parameter; the effects' sizes from it, their
    // intervals from it and from their trials
    if (report.effects.empty()) return;
    if (settings_.refitIterations > 0)
    {
        Fit f = solve(s.free, s.fit.x, {}, settings_.refitIterations, s.fit.model);
        if (f.chi2 <= s.fit.chi2) s.fit = f;
    }
    if (s.fit.J.cols() != Eigen::Index(s.free.size())) s.fit.J = jacobian(s.free, s.fit, {});
    const Eigen::MatrixXd Jw = whitenedColumns(s.fit.J);
    const Eigen::MatrixXd cov = (Jw.transpose()*Jw).completeOrthogonalDecomposition().pseudoInverse();
    const std::size_t p = retune_.size();
    s.onBound.clear();
    for (std::size_t i = 0; i < s.free.size(); ++i)
    {
        const double x = s.fit.x(Eigen::Index(i));
        if (onBound(s.free, i, x))
        {
            std::ostringstream m;
            m << s.free[i].key << " is on its bound (" << x << ") in the final fit";
            s.onBound.push_back(m.str());
            report.boundNotes.push_back(m.str());
        }
    }
    for (std::size_t k = 0; k < report.effects.size(); ++k)
    {
        SelectedEffect& e = report.effects[k];
        const Eigen::Index i = Eigen::Index(p + k);
        const double base = model_.baseline(e.key);
        const double size = s.fit.x(i) - base;
        const double half = 1.96*std::sqrt(std::max(0.0, omnibusScale_*cov(i, i)));   // 95 %
        const bool trialsInterval = !e.fit.trace.empty() && e.fit.upper > e.fit.lower;
        const double lower = std::max(s.free[p + k].minimum - base, size - half);
        const double upper = std::min(s.free[p + k].maximum - base, size + half);
        if (noise_.settings().modelNoise > 0.0 && trialsInterval)
        {
            // the trials' interval, which knows their noise, stretched to the refit's size
            e.fit.lower = std::min(e.fit.lower, size);
            e.fit.upper = std::max(e.fit.upper, size);
        }
        else if (trialsInterval)
        {
            // both: the joint fit's holds the effects' correlation (a pair), the trials'
            // (each a re-fit of the others) a valley that bends, where J's linear one is far
            // too narrow (rolling resistance near stopping: ±0.0002 against fits ±5 % apart)
            e.fit.lower = std::min(e.fit.lower, lower);
            e.fit.upper = std::max(e.fit.upper, upper);
        }
        else
        {
            e.fit.lower = lower;
            e.fit.upper = upper;
        }
        e.fit.size = size;
        e.fit.chi2 = s.fit.chi2;
    }
}


void MissingEffectStudy::eliminate(StudyReport& report, Selection& s)
{
    // backward elimination: an effect that the others make redundant (its removal,
    // with every other parameter re-fitted, does not raise χ² significantly at α/K)
    // is dropped, the least needed first
    const std::size_t p = retune_.size();
    const double level = settings_.attribution.significance/double(std::max<std::size_t>(1, candidates_));
    while (report.effects.size() > 1)
    {
        double worstP = -1.0;
        std::size_t worst = 0;
        Fit without;
        for (std::size_t k = 0; k < report.effects.size(); ++k)
        {
            std::vector<RetuneParameter> free;
            Eigen::VectorXd x(Eigen::Index(s.free.size() - 1));
            Eigen::Index j = 0;
            for (std::size_t i = 0; i < s.free.size(); ++i)
            {
                if (i == p + k) continue;
                free.push_back(s.free[i]);
                x(j++) = s.fit.x(Eigen::Index(i));
            }
            const std::string& key = report.effects[k].key;
            Fit f = solve(free, x, {{key, model_.baseline(key)}}, settings_.maxRetuneIterations);
            const double rise = f.chi2 - s.fit.chi2;
            const double pValue = std::isfinite(rise) ? chiSquaredSurvival(std::max(0.0, rise)/omnibusScale_, 1.0) : 0.0;
            if (pValue > worstP)
            {
                worstP = pValue;
                worst = k;
                without = f;
            }
        }
        if (worstP < level) break;
        std::vector<RetuneParameter> free;
        for (std::size_t i = 0; i < s.free.size(); ++i)
        {
            if (i != p + worst) free.push_back(s.free[i]);
        }
        s.free = free;
        s.fit = without;
        if (s.fit.J.cols() != Eigen::Index(s.free.size())) s.fit.J = jacobian(s.free, s.fit, {});
        std::ostringstream note;
        note << report.effects[worst].name << " dropped after the others were selected (removing it"
             << " raises χ² with p = " << worstP << ")";
        report.boundNotes.push_back(note.str());
        report.effects.erase(report.effects.begin() + std::ptrdiff_t(worst));
    }
}


MissingEffectStudy::Selection MissingEffectStudy::select(StudyReport& report, const Fit& base)
{
    Selection s;
    s.free = retune_;
    s.fit = base;
    std::vector<std::size_t> remaining;
    for (std::size_t c = 0; c < candidates_; ++c) remaining.push_back(c);
    for (int step = 0; step < std::max(1, settings_.maxEffects); ++step)
    {
        std::vector<CandidateScore> scores;
        CandidateFit added;
        double omnibus = 0.0, structure = 0.0;
        const double chi2Before = s.fit.chi2;
        const Verdict v = selectionStep(s.free, s.fit, remaining, scores, added, omnibus, structure);
        report.steps.push_back(scores);
        if (step == 0)
        {
            report.candidates = scores;
            report.omnibus = omnibus;
            report.structure = structure;
            report.omnibusDof = lastDof_.first;
            report.structureDof = lastDof_.second;
            report.structuredGap = lastStructuredGap_;
            report.verdict = v;
        }
        s.stopped = v;
        // the residual matches the noise, or no candidate passes the gates
        if (step > 0 && !v.detected) break;
        // two candidates of different shape without a Δχ² lead: both may be there. The
        // better one goes in tentatively; unless the other is selected after it, the
        // verdict stays "ambiguous"
        const bool tentative = step == 0 && v.kind == "ambiguous"
                            && v.cosine < settings_.attribution.ambiguityCosine;
        if (tentative)
        {
            s.rival = v;
        }
        else if (v.kind != "named" || remaining.empty())
        {
            // no single effect passes: two at once may (each alone pushed a parameter
            // onto a bound, or left structure behind)
            if (step == 0 && v.detected && pairLookAhead(report, s, scores, remaining)) continue;
            break;
        }
        const std::size_t c = index(v.effect);
        SelectedEffect e = calibrate(c, std::move(added), s);
        e.deltaChi2 = chi2Before - s.fit.chi2;
        report.effects.push_back(e);
        remaining.erase(std::find(remaining.begin(), remaining.end(), c));
        if (remaining.empty()) break;
    }
    eliminate(report, s);
    refitSelected(report, s);
    if (!s.rival.kind.empty())
    {
        // the rival was not needed after the first: either alone explains the gap
        bool both = false;
        for (const SelectedEffect& e : report.effects) both |= e.name == s.rival.alternative;
        if (!both)
        {
            report.verdict = s.rival;
            if (s.rival.boundedRival) report.verdict.kind = "unexplained";
            report.effects.clear();
            s.free = retune_;
            s.fit = base;
            std::vector<std::size_t> all;
            for (std::size_t c = 0; c < candidates_; ++c) all.push_back(c);
            if (pairLookAhead(report, s, report.steps.front(), all))
            {
                s.rival = Verdict();
                refitSelected(report, s);
                // the decision that ended the discarded selection does not apply to this
                // one: the residual after the pair is tested again for what is left
                s.stopped = Verdict();
                if (!all.empty())
                {
                    std::vector<CandidateScore> scores;
                    CandidateFit added;
                    double omnibus = 0.0, structure = 0.0;
                    s.stopped = selectionStep(s.free, s.fit, all, scores, added, omnibus, structure);
                    report.steps.push_back(scores);
                }
                return s;
            }
            report.effects.clear();
            s.free = retune_;
            s.fit = base;
        }
    }
    return s;
}

} // namespace gf
