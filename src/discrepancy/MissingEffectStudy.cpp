/*---------------------------------------------------------------------------*\
Description
    gf::MissingEffectStudy (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/MissingEffectStudy.hpp"

#include "caseDict/Error.hpp"
#include "discrepancy/EffectRegistry.hpp"
#include "discrepancy/GapStatistics.hpp"
#include "discrepancy/NullCalibration.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

MissingEffectStudy::MissingEffectStudy
(
    Model& model, const ObservableLayout& layout, const ChuteObservables& measured,
    const NoiseModel& noise, std::vector<RetuneParameter> retune,
    const std::vector<std::string>& candidates, StudySettings settings
)
:
    model_(model), layout_(layout), measured_(layout.stack(measured)), noise_(noise),
    retune_(std::move(retune)), settings_(settings)
{
    for (const std::string& name : candidates)
    {
        effects_.push_back(EffectRegistry::instance().create(name));
        const Effect* e = effects_.back().get();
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
    for (const auto& [name, step] : settings_.probeSteps)
    {
        if (std::none_of(effects_.begin(), effects_.end(),
                         [&name](const auto& e) { return e->name() == name; }))
        {
            throw Error("probeSteps: '" + name + "' is not a candidate");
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
    covariance_ = noise_.estimate();
    const Eigen::LLT<Eigen::MatrixXd> llt(covariance_.matrix);
    if (llt.info() != Eigen::Success)
    {
        throw Error("the noise covariance is not positive definite");
    }
    choleskyL_ = llt.matrixL();
    checkBudget();
}


int MissingEffectStudy::minimumRuns() const
{
    // without re-tuned parameters the baseline and every calibration trial are one run each
    const int p = int(retune_.size());
    return 1 + (p > 0 ? 1 + p : 0) + int(expressible_.size())*(settings_.secantProbes ? 5 : 1)
         + settings_.calibrationEvaluations*(p > 0 ? 2 + p : 1) + 1;
}


double MissingEffectStudy::probeStep(std::size_t c) const
{
    const auto it = settings_.probeSteps.find(expressible_[c]->name());
    return it == settings_.probeSteps.end() ? expressible_[c]->probeStep() : it->second;
}


void MissingEffectStudy::checkBudget() const
{
    if (settings_.runBudget < minimumRuns())
    {
        throw Error("run budget " + std::to_string(settings_.runBudget) + " is too small for "
                    + std::to_string(expressible_.size()) + " candidate(s) and "
                    + std::to_string(retune_.size()) + " re-tuned parameter(s): at least "
                    + std::to_string(minimumRuns()) + " runs are needed");
    }
}


ParameterValues MissingEffectStudy::values(const Eigen::VectorXd& theta) const
{
    ParameterValues v;
    for (std::size_t i = 0; i < retune_.size(); ++i) v[retune_[i].key] = theta(Eigen::Index(i));
    return v;
}


Eigen::VectorXd MissingEffectStudy::clamp(const Eigen::VectorXd& theta) const
{
    Eigen::VectorXd t = theta;
    for (std::size_t i = 0; i < retune_.size(); ++i)
    {
        t(Eigen::Index(i)) = std::clamp(t(Eigen::Index(i)), retune_[i].minimum, retune_[i].maximum);
    }
    return t;
}


Eigen::VectorXd MissingEffectStudy::evaluate(const ParameterValues& values)
{
    if (model_.runs() - runsAtStart_ >= settings_.runBudget)
    {
        throw Error("run budget " + std::to_string(settings_.runBudget) + " exhausted: raise"
                    " runBudget (finished runs are kept and reused)");
    }
    try
    {
        return layout_.stack(model_.run(values));
    }
    catch (const Error&)
    {
        return Eigen::VectorXd();   // no solution there (e.g. no steady flow)
    }
}


double MissingEffectStudy::chi2(const Eigen::VectorXd& m) const
{
    if (m.size() == 0) return HUGE_VAL;
    return choleskyL_.triangularView<Eigen::Lower>().solve(measured_ - m).squaredNorm();
}


MissingEffectStudy::Retuned MissingEffectStudy::retune
(
    const Eigen::VectorXd& start, const Eigen::VectorXd& startModel, const ParameterValues& fixed,
    int maxIterations
)
{
    auto values = [this, &fixed](const Eigen::VectorXd& theta)
    {
        ParameterValues v = this->values(theta);
        for (const auto& [k, x] : fixed) v[k] = x;
        return v;
    };
    Retuned r{start, startModel, Eigen::MatrixXd(measured_.size(), Eigen::Index(retune_.size()))};
    const Eigen::Index p = Eigen::Index(retune_.size());
    if (r.model.size() == 0)
    {
        if (fixed.empty())
        {
            throw Error("the model case has no solution at its baseline parameters");
        }
        return r;
    }
    auto jacobian = [&]()
    {
        for (Eigen::Index i = 0; i < p; ++i)
        {
            Eigen::VectorXd t = r.theta;
            double step = retune_[std::size_t(i)].step;
            if (t(i) + step > retune_[std::size_t(i)].maximum) step = -step;
            t(i) += step;
            Eigen::VectorXd m = evaluate(values(t));
            if (m.size() == 0)
            {
                t(i) -= 2.0*step;
                step = -step;
                m = evaluate(values(t));
                if (m.size() == 0)
                {
                    throw Error("no model solution near the baseline for '"
                                + retune_[std::size_t(i)].key + "'");
                }
            }
            r.J.col(i) = (m - r.model)/step;
        }
    };
    if (p == 0) return r;
    jacobian();
    double current = chi2(r.model);
    for (int it = 0; it < maxIterations; ++it)
    {
        const Eigen::MatrixXd Jw = choleskyL_.triangularView<Eigen::Lower>().solve(r.J);
        const Eigen::VectorXd rw = choleskyL_.triangularView<Eigen::Lower>().solve(measured_ - r.model);
        Eigen::VectorXd delta = Jw.colPivHouseholderQr().solve(rw);
        bool improved = false;
        for (int halving = 0; halving < 5 && !improved; ++halving, delta *= 0.5)
        {
            const Eigen::VectorXd t = clamp(r.theta + delta);
            const Eigen::VectorXd m = evaluate(values(t));
            const double value = chi2(m);
            if (value < current)
            {
                r.theta = t;
                r.model = m;
                current = value;
                improved = true;
            }
        }
        bool small = true;
        for (Eigen::Index i = 0; i < p; ++i)
        {
            small &= std::abs(delta(i)) < 0.02*std::abs(retune_[std::size_t(i)].step);
        }
        if (!improved || small) break;
        jacobian();
    }
    return r;
}


SizeFit MissingEffectStudy::fitEffect
(
    std::size_t c, const Retuned& base, const Eigen::VectorXd& firstProbe, double linearSize,
    int evaluations, double deltaChi2, Trial* best
)
{
    const Effect& effect = *expressible_[c];
    const std::string key = keys_[c];
    const double baseValue = model_.baseline(key);
    const Eigen::Index p = Eigen::Index(retune_.size());
    const auto L = choleskyL_.triangularView<Eigen::Lower>();
    std::vector<Trial> trials;
    // the re-tuned baseline absorbed part of the effect: switching it on, start the
    // re-tuning from θ_b - s J⁺g (the linear response of the baseline to the effect)
    const Eigen::VectorXd thetaPerSize = p > 0
        ? Eigen::VectorXd(L.solve(base.J).colPivHouseholderQr().solve(L.solve(firstProbe)))
        : Eigen::VectorXd();

    // χ²(size) with the baseline re-tuned by Gauss-Newton
    auto objective = [&](double size) -> double
    {
        const ParameterValues on = {{key, baseValue + size}};
        const Eigen::VectorXd start = p > 0 ? clamp(base.theta - size*thetaPerSize) : base.theta;
        ParameterValues v = values(start);
        v[key] = baseValue + size;
        const Retuned r = retune(start, evaluate(v), on, settings_.calibrationRetuneIterations);
        const double value = chi2(r.model);
        if (!std::isfinite(value)) return HUGE_VAL;
        trials.push_back({size, r.theta, r.model, value});
        return value;
    };

    double lo = std::min(0.2*linearSize, 3.0*linearSize), hi = std::max(0.2*linearSize, 3.0*linearSize);
    lo = std::max(lo, effect.minimumSize());
    hi = std::min(hi, effect.maximumSize());
    if (!(hi > lo)) { lo = effect.minimumSize(); hi = effect.maximumSize(); }
    SizeFit fit = SizeSearch(evaluations).minimise(objective, lo, hi, deltaChi2);
    const auto bestTrial = std::min_element(trials.begin(), trials.end(),
        [](const Trial& x, const Trial& y) { return x.chi2 < y.chi2; });
    if (bestTrial != trials.end())
    {
        fit.size = bestTrial->size;
        fit.chi2 = bestTrial->chi2;
        if (best) *best = *bestTrial;
    }
    else
    {
        fit.chi2 = HUGE_VAL;
    }
    return fit;
}


StudyReport MissingEffectStudy::run()
{
    StudyReport report;
    report.noise = covariance_;
    runsAtStart_ = model_.runs();
    const int runsAtStart = runsAtStart_;
    const Eigen::Index n = measured_.size();
    const Eigen::Index p = Eigen::Index(retune_.size());
    const auto L = choleskyL_.triangularView<Eigen::Lower>();
    // whitened columns (a matrix without columns stays as it is)
    auto Ls = [&L](const Eigen::MatrixXd& X) -> Eigen::MatrixXd
    {
        return X.cols() ? Eigen::MatrixXd(L.solve(X)) : X;
    };

    // 1. baseline and re-tuning
    Eigen::VectorXd theta0(p);
    for (Eigen::Index i = 0; i < p; ++i) theta0(i) = model_.baseline(retune_[std::size_t(i)].key);
    const Eigen::VectorXd original = evaluate(values(theta0));
    const Retuned base = retune(theta0, original, {}, settings_.maxRetuneIterations);
    report.retuned = values(base.theta);

    // 2.-3. probes, statistics, null distributions, decision
    const std::size_t K = expressible_.size();
    Eigen::MatrixXd G(n, Eigen::Index(K));
    for (std::size_t c = 0; c < K; ++c)
    {
        ParameterValues v = report.retuned;
        const double step = probeStep(c);
        v[keys_[c]] = model_.baseline(keys_[c]) + step;
        const Eigen::VectorXd m = evaluate(v);
        G.col(Eigen::Index(c)) = m.size() ? Eigen::VectorXd((m - base.model)/step)
                                          : Eigen::VectorXd::Zero(n);
    }
    const Eigen::MatrixXd S = structureBasis(layout_, settings_.structureDegree);
    const Eigen::VectorXd rw = L.solve(measured_ - base.model);
    const Eigen::MatrixXd Jw0 = Ls(base.J), Sw0 = Ls(S);

    // secant signatures: a second probe at the size the first one fits (with the
    // baseline re-tuned by one chord step), when that is far from the probe step, so
    // that an effect far beyond the probe is scored by what it does at its own size;
    // a second pass when the fit moves again
    const Eigen::MatrixXd firstProbes = G;
    std::vector<double> secantSize(K, 0.0);
    for (int pass = 0; settings_.secantProbes && pass < 2; ++pass)
    {
        const GapStatistics current = GapStatistics::compute(rw, Jw0, Sw0, Ls(G));
        for (std::size_t c = 0; c < K; ++c)
        {
            const Effect& e = *expressible_[c];
            const double size = std::clamp(current.size[c], e.minimumSize(), e.maximumSize());
            const double used = pass == 0 ? probeStep(c) : secantSize[c];
            const bool sameSide = size*probeStep(c) > 0.0;
            // a secant where the fit lies well away from the size the signature came from
            if (!sameSide || std::abs(size) <= 0.25*std::abs(probeStep(c))
             || std::abs(size - used) <= 0.3*std::abs(used)) continue;
            ParameterValues v = report.retuned;
            v[keys_[c]] = model_.baseline(keys_[c]) + size;
            Eigen::VectorXd m = evaluate(v);
            if (m.size() == 0) continue;
            if (p > 0)
            {
                // one chord step of re-tuning with the effect on: the secant then
                // holds only what re-tuning cannot absorb, also beyond linear order
                const Eigen::VectorXd theta =
                    clamp(base.theta + Jw0.colPivHouseholderQr().solve(L.solve(measured_ - m)));
                v = values(theta);
                v[keys_[c]] = model_.baseline(keys_[c]) + size;
                const Eigen::VectorXd retunedModel = evaluate(v);
                if (retunedModel.size()) m = retunedModel;
            }
            G.col(Eigen::Index(c)) = (m - base.model)/size;
            secantSize[c] = size;
        }
    }
    GapStatistics stats = GapStatistics::compute(rw, Jw0, Sw0, Ls(G));
    const NullCalibration null(noise_, base.J, S, G, settings_.nullSamples, settings_.seed);

    // candidates that pass the significance test with a valid sign are refined by a
    // short nonlinear fit (re-tuned): Δχ² becomes the likelihood-ratio statistic
    // χ²(baseline) - χ²(fitted), which a strongly nonlinear effect needs
    const double chi2Base = chi2(base.model);
    const double perCandidate = settings_.attribution.significance/double(std::max<std::size_t>(K, 1));
    for (std::size_t c = 0; c < K && settings_.refineEvaluations > 0; ++c)
    {
        const Effect& e = *expressible_[c];
        const double a = stats.size[c];
        const bool signOk = e.oneSided() ? a > 0.0 : (a >= e.minimumSize() && a <= e.maximumSize());
        if (!signOk || null.candidates[c].survival(stats.deltaChi2[c]) >= perCandidate) continue;
        const SizeFit fit = fitEffect(c, base, firstProbes.col(Eigen::Index(c)), a,
                                      settings_.refineEvaluations, 1.0, nullptr);
        const double reduction = chi2Base - fit.chi2;
        if (std::isfinite(reduction) && reduction > stats.deltaChi2[c])
        {
            stats.deltaChi2[c] = reduction;
            stats.size[c] = fit.size;
        }
    }
    report.verdict = EffectAttribution(settings_.attribution)
        .decide(stats, null, expressible_, keys_, layout_, report.candidates);
    for (std::size_t c = 0; c < K; ++c) report.candidates[c].probeStep = probeStep(c);
    report.omnibus = stats.omnibus;
    report.omnibusDof = stats.omnibusDof;
    report.structure = stats.structure;
    report.structureDof = stats.structureDof;
    report.structuredGap = stats.structuredGap;
    for (const auto& e : effects_)
    {
        if (!e->expressibleBy(model_.kind()))
        {
            report.notExpressible.push_back(e->name());
            CandidateScore s;
            s.name = e->name();
            s.note = "not expressible by this model (" + model_.kind() + ")";
            report.candidates.push_back(s);
        }
    }

    // 4. calibration of the named effect, the baseline re-tuned at each trial size
    Eigen::VectorXd after = base.model;
    report.calibratedBaseline = report.retuned;
    if (report.verdict.kind == "named")
    {
        std::size_t c = 0;
        while (expressible_[c]->name() != report.verdict.effect) ++c;
        report.fittedKey = keys_[c];
        Trial best;
        report.fit = fitEffect(c, base, firstProbes.col(Eigen::Index(c)), report.candidates[c].size,
                               settings_.calibrationEvaluations, null.omnibus.scale, &best);
        if (best.model.size())
        {
            after = best.model;
            report.calibratedBaseline = values(best.theta);
            report.calibratedBaseline[keys_[c]] = model_.baseline(keys_[c]) + best.size;
        }
    }

    // 5. confirmation: the gap per observable before and after
    const Eigen::VectorXd wOriginal = original.size() ? Eigen::VectorXd(L.solve(measured_ - original))
                                                      : Eigen::VectorXd::Constant(n, HUGE_VAL);
    const Eigen::VectorXd wBefore = L.solve(measured_ - base.model);
    const Eigen::VectorXd wAfter = L.solve(measured_ - after);
    for (const ObservableBlock& b : layout_.blocks())
    {
        ObservableGap g;
        g.name = b.name;
        g.entries = int(b.size);
        const Eigen::Index i0 = Eigen::Index(b.begin), m = Eigen::Index(b.size);
        g.original = wOriginal.segment(i0, m).squaredNorm();
        g.before = wBefore.segment(i0, m).squaredNorm();
        g.after = wAfter.segment(i0, m).squaredNorm();
        report.gaps.push_back(g);
    }
    report.measured = measured_;
    report.modelOriginal = original;
    report.modelBefore = base.model;
    report.modelAfter = after;
    report.chi2Before = wBefore.squaredNorm();
    report.chi2After = wAfter.squaredNorm();
    const Eigen::MatrixXd Jw = Ls(base.J), Sw = Ls(S);
    const Eigen::MatrixXd none(n, 0);
    report.structureBefore = GapStatistics::compute(wBefore, Jw, Sw, none).structure;
    report.structureAfter = GapStatistics::compute(wAfter, Jw, Sw, none).structure;
    report.runs = model_.runs() - runsAtStart;
    return report;
}

} // namespace gf
