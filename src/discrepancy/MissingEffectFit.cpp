/*---------------------------------------------------------------------------*\
Description
    The fits of gf::MissingEffectStudy (see the header): a model run at
    given parameter values, the whitened residual and χ², the Jacobian, the
    bounded Gauss-Newton of the free parameters, and a candidate's size
    found by a bracketing search over its χ² profile, the free parameters
    re-fitted at every trial size.
\*---------------------------------------------------------------------------*/
#include "discrepancy/MissingEffectStudy.hpp"

#include "caseDict/Error.hpp"
#include "discrepancy/GapStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

ParameterValues MissingEffectStudy::values
(
    const std::vector<RetuneParameter>& free, const Eigen::VectorXd& x, const ParameterValues& fixed
) const
{
    ParameterValues v;
    for (std::size_t i = 0; i < free.size(); ++i) v[free[i].key] = x(Eigen::Index(i));
    for (const auto& [k, value] : fixed) v[k] = value;
    return v;
}


Eigen::VectorXd MissingEffectStudy::clamp(const std::vector<RetuneParameter>& free, Eigen::VectorXd x) const
{
    for (std::size_t i = 0; i < free.size(); ++i)
    {
        x(Eigen::Index(i)) = std::clamp(x(Eigen::Index(i)), free[i].minimum, free[i].maximum);
    }
    return x;
}


Eigen::VectorXd MissingEffectStudy::evaluate(const ParameterValues& values)
{
    if (model_.runs() - runsAtStart_ + int(layout_.experiments()) > settings_.runBudget)
    {
        throw RunBudgetExhausted("run budget " + std::to_string(settings_.runBudget) + " exhausted: raise"
                    " runBudget (finished runs are kept and reused)");
    }
    try
    {
        std::vector<ChuteObservables> observables;
        for (const ParameterValues& conditions : settings_.experiments)
        {
            ParameterValues v = values;
            for (const auto& [key, value] : conditions) v[key] = value;
            observables.push_back(model_.run(v));
        }
        return layout_.stack(observables);
    }
    catch (const Error&)
    {
        return Eigen::VectorXd();   // no solution there (e.g. no steady flow)
    }
}


Eigen::VectorXd MissingEffectStudy::whitenedResidual(const Eigen::VectorXd& m) const
{
    const Eigen::VectorXd d = measured_(fitRows_) - m(fitRows_);
    return fitCholeskyL_.triangularView<Eigen::Lower>().solve(d);
}


Eigen::MatrixXd MissingEffectStudy::whitenedColumns(const Eigen::MatrixXd& A) const
{
    const Eigen::MatrixXd rows = A(fitRows_, Eigen::all);
    if (rows.cols() == 0) return rows;
    return fitCholeskyL_.triangularView<Eigen::Lower>().solve(rows);
}


double MissingEffectStudy::chi2(const Eigen::VectorXd& m) const
{
    if (m.size() == 0) return HUGE_VAL;
    return whitenedResidual(m).squaredNorm();
}


Eigen::MatrixXd MissingEffectStudy::jacobian
(
    const std::vector<RetuneParameter>& free, const Fit& at, const ParameterValues& fixed,
    double fraction, bool central
)
{
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(measured_.size(), Eigen::Index(free.size()));
    for (std::size_t i = 0; i < free.size(); ++i)
    {
        const Eigen::Index c = Eigen::Index(i);
        Eigen::VectorXd x = at.x;
        double step = fraction*free[i].step;
        if (central && x(c) + step <= free[i].maximum && x(c) - step >= free[i].minimum)
        {
            Eigen::VectorXd lo = x, hi = x;
            lo(c) -= step;
            hi(c) += step;
            const Eigen::VectorXd mLo = evaluate(values(free, lo, fixed));
            const Eigen::VectorXd mHi = evaluate(values(free, hi, fixed));
            if (mLo.size() && mHi.size())
            {
                J.col(c) = (mHi - mLo)/(2.0*step);
                continue;
            }
        }
        const auto widened = noisyStep_.find(free[i].key);
        if (!central && widened != noisyStep_.end()) step = std::max(step, widened->second);
        for (int widening = 0; ; ++widening)
        {
            x = at.x;
            if (x(c) + step > free[i].maximum) step = -step;
            x(c) += step;
            Eigen::VectorXd m = evaluate(values(free, x, fixed));
            if (m.size() == 0)
            {
                x(c) -= 2.0*step;
                step = -step;
                m = evaluate(values(free, x, fixed));
            }
            if (m.size() == 0) break;                   // no direction: left zero
            J.col(c) = (m - at.model)/step;
            if (central || widening >= maxWidenings) break;   // central: a model without noise
            const double wider = widerStep(free[i], std::abs(step), m - at.model);
            if (wider <= std::abs(step)) break;
            step = wider;
            noisyStep_[free[i].key] = wider;
        }
    }
    return J;
}


double MissingEffectStudy::widerStep
(
    const RetuneParameter& q, double step, const Eigen::VectorXd& difference
) const
{
    // a model with sampling noise of its own: the difference of two runs carries the
    // noise of both, 2m Σ, or 2m/(1 + m) per fitted entry whitened by the gap's
    // (1 + m) Σ. That noise adds to JᵀJ and not to Jᵀr, so a column of a step whose
    // signal is below it shrinks every Gauss-Newton step towards zero (by
    // noise/(signal + noise)): the fit stays where it started. The step is widened
    // until the signal is jacobianSignal times the noise, within half the range
    const double m = noise_.settings().modelNoise;
    if (m <= 0.0) return step;
    const double noise = 2.0*m/(1.0 + m)*double(fitRows_.size());
    const double signal = whitenedColumns(difference).squaredNorm() - noise;
    if (signal >= jacobianSignal*noise) return step;
    const double factor = std::clamp(std::sqrt(jacobianSignal*noise/std::max(signal, 0.01*noise)), 2.0, 10.0);
    const double half = 0.5*(q.maximum - q.minimum);
    return std::min(factor*step, std::isfinite(half) ? half : HUGE_VAL);
}


bool MissingEffectStudy::exactJacobian(const std::vector<RetuneParameter>& free) const
{
    // once an effect is fitted with the nuisance parameters: near a flow that nearly
    // stops μ_s and a friction effect are nearly collinear, the one-sided difference of
    // the full step is dominated there by the curvature, and the difference of the two
    // columns makes up a direction in which no re-fit lowers χ² (the tests would take
    // the residual as removable, and Gauss-Newton crawls along the valley). The
    // nuisance parameters alone, and a model with sampling noise of its own (which a
    // shorter step would only add noise to), keep the one-sided full step
    return settings_.attribution.runnerMustFit && free.size() > retune_.size();
}


Eigen::MatrixXd MissingEffectStudy::fitJacobian
(
    const std::vector<RetuneParameter>& free, const Fit& at, const ParameterValues& fixed
)
{
    return exactJacobian(free) ? jacobian(free, at, fixed, exactStepFraction, true) : jacobian(free, at, fixed);
}


Eigen::MatrixXd MissingEffectStudy::testJacobian(const std::vector<RetuneParameter>& free, const Fit& current)
{
    if (!exactJacobian(free) || current.model.size() == 0) return current.J;
    return fitJacobian(free, current, {});
}


MissingEffectStudy::Fit MissingEffectStudy::solve
(
    const std::vector<RetuneParameter>& free, const Eigen::VectorXd& start, const ParameterValues& fixed,
    int maxIterations, Eigen::VectorXd startModel
)
{
    Fit f;
    f.x = clamp(free, start);
    f.model = startModel.size() ? startModel : evaluate(values(free, f.x, fixed));
    f.J = Eigen::MatrixXd::Zero(measured_.size(), Eigen::Index(free.size()));
    if (f.model.size() == 0) return f;
    f.chi2 = chi2(f.model);
    if (free.empty() || maxIterations <= 0) return f;
    f.J = fitJacobian(free, f, fixed);
    const Eigen::Index p = Eigen::Index(free.size());
    bool refined = false;
    for (int it = 0; it < maxIterations; ++it)
    {
        const Eigen::MatrixXd Jw = whitenedColumns(f.J);
        const Eigen::VectorXd rw = whitenedResidual(f.model);
        // bounded Gauss-Newton: a parameter on a bound that the step pushes outward is
        // held there and the step solved again for the others
        std::vector<Eigen::Index> active;
        for (Eigen::Index i = 0; i < p; ++i) active.push_back(i);
        Eigen::VectorXd delta = Eigen::VectorXd::Zero(p);
        for (int pass = 0; pass < 2 && !active.empty(); ++pass)
        {
            const Eigen::VectorXd d = Jw(Eigen::all, active).colPivHouseholderQr().solve(rw);
            delta.setZero();
            for (std::size_t k = 0; k < active.size(); ++k) delta(active[k]) = d(Eigen::Index(k));
            std::vector<Eigen::Index> inside;
            for (Eigen::Index i : active)
            {
                const RetuneParameter& q = free[std::size_t(i)];
                const bool out = (atBound(f.x(i), q.maximum) && delta(i) > 0.0)
                              || (atBound(f.x(i), q.minimum) && delta(i) < 0.0);
                if (!out) inside.push_back(i);
            }
            if (inside.size() == active.size()) break;
            active = inside;
            if (active.empty()) delta.setZero();
        }
        bool improved = false;
        for (int halving = 0; halving < 5 && !improved && delta.norm() > 0.0; ++halving, delta *= 0.5)
        {
            const Eigen::VectorXd x = clamp(free, f.x + delta);
            const Eigen::VectorXd m = evaluate(values(free, x, fixed));
            const double value = chi2(m);
            if (value < f.chi2)
            {
                f.x = x;
                f.model = m;
                f.chi2 = value;
                improved = true;
            }
        }
        if (!improved && settings_.attribution.runnerMustFit && !refined && !exactJacobian(free))
        {
            f.J = jacobian(free, f, fixed, exactStepFraction, true);
            refined = true;
            continue;
        }
        bool small = true;
        for (Eigen::Index i = 0; i < p; ++i)
        {
            small &= std::abs(delta(i)) < 0.02*std::abs(free[std::size_t(i)].step);
        }
        if (!improved || small) break;
        refined = false;
        f.J = fitJacobian(free, f, fixed);
    }
    return f;
}


double MissingEffectStudy::SizeProfile::operator()(double s)
{
    const std::pair<double, Fit>* nearest = nullptr;
    const std::pair<double, Fit>* below = nullptr;
    const std::pair<double, Fit>* above = nullptr;
    for (const auto& t : trials)
    {
        if (t.first == s) return t.second.chi2;
        if (!std::isfinite(t.second.chi2)) continue;
        if (!nearest || std::abs(t.first - s) < std::abs(nearest->first - s)) nearest = &t;
        if (t.first < s && (!below || t.first > below->first)) below = &t;
        if (t.first > s && (!above || t.first < above->first)) above = &t;
    }
    // inside: the free parameters along the valley the trials have found (a large
    // effect traded against μ_s bends far from the linear response of the first probe)
    const Eigen::VectorXd start = below && above
        ? Eigen::VectorXd(below->second.x + (s - below->first)/(above->first - below->first)
                                           *(above->second.x - below->second.x))
        : Eigen::VectorXd(nearest->second.x + (s - nearest->first)*perSize);
    Fit f = study.solve(free, start, {{key, base + s}}, study.settings_.candidateRetuneIterations);
    trials.emplace_back(s, std::move(f));
    return trials.back().second.chi2;
}


MissingEffectStudy::SizeProfile::Trials::const_iterator MissingEffectStudy::SizeProfile::bestTrial() const
{
    return std::min_element(trials.begin(), trials.end(),
        [](const auto& a, const auto& b) { return a.second.chi2 < b.second.chi2; });
}


std::vector<double> MissingEffectStudy::probeSides(std::size_t c) const
{
    // both sides of zero within the range, the probe's own side first
    const Effect& e = *expressible_[c];
    const double lo = e.minimumSize(), hi = e.maximumSize();
    const double h = std::abs(probeStep(c));
    std::vector<double> sides;
    const double first = probeStep(c) > 0.0 ? std::min(h, hi) : std::max(-h, lo);
    const double second = probeStep(c) > 0.0 ? std::max(-h, lo) : std::min(h, hi);
    if (first != 0.0) sides.push_back(first);
    if (second != 0.0 && second*first < 0.0) sides.push_back(second);
    return sides;
}


Eigen::VectorXd MissingEffectStudy::linearResponse
(
    std::size_t c, const std::vector<RetuneParameter>& free, const Fit& current, double side
)
{
    // the free parameters' linear response to the effect, -s J⁺g, from one run of the
    // effect alone: each trial starts from the nearest trial shifted by it, so that a
    // large effect is fitted where the free parameters compensate it
    Eigen::VectorXd perSize = Eigen::VectorXd::Zero(Eigen::Index(free.size()));
    if (free.empty() || side == 0.0 || !current.J.cols())
    {
        return perSize;
    }
    const std::string& key = keys_[c];
    const Eigen::VectorXd m = evaluate(values(free, current.x, {{key, model_.baseline(key) + side}}));
    if (m.size())
    {
        const Eigen::VectorXd g = (m - current.model)/side;
        perSize = -whitenedColumns(current.J).colPivHouseholderQr().solve(
                      Eigen::VectorXd(whitenedColumns(g)));
    }
    return perSize;
}


std::pair<double, double> MissingEffectStudy::bracket(std::size_t c, SizeProfile& profile)
{
    // expand the downhill side by doubling until χ² rises or the range ends
    const Effect& e = *expressible_[c];
    const double lo = e.minimumSize(), hi = e.maximumSize();
    const double h = std::abs(probeStep(c));
    const double best = profile.best();
    auto ordered = [](double a, double b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
    if (best == 0.0)
    {
        return ordered(std::max(-h, lo), std::min(h, hi));
    }
    double previous = 0.0, at = best;
    for (int k = 0; k < settings_.bracketSteps; ++k)
    {
        const double next = std::clamp(2.0*at, lo, hi);
        if (next == at) break;
        if (profile(next) >= profile(at))
        {
            return ordered(previous, next);
        }
        previous = at;
        at = next;
    }
    return ordered(previous, at);
}


std::string MissingEffectStudy::boundNote
(
    std::size_t c, const std::vector<RetuneParameter>& free, const CandidateFit& cf
) const
{
    // a fit on a bound is never named: of the effect's range, or of a free parameter
    const Effect& e = *expressible_[c];
    std::ostringstream note;
    if (cf.size != 0.0 && (atBound(cf.size, e.maximumSize()) || atBound(cf.size, e.minimumSize())))
    {
        note << "fit on the bound of its range (" << cf.size << "): the effect would be larger";
    }
    for (std::size_t i = 0; i < free.size() && cf.size != 0.0; ++i)
    {
        const double x = cf.fit.x(Eigen::Index(i));
        if (onBound(free, i, x))
        {
            note << (note.tellp() > 0 ? "; " : "") << "pushes " << free[i].key << " onto its bound ("
                 << x << ")";
        }
    }
    return note.str();
}


MissingEffectStudy::CandidateFit MissingEffectStudy::fitCandidate
(
    std::size_t c, const std::vector<RetuneParameter>& free, const Fit& current, int refine
)
{
    const std::vector<double> sides = probeSides(c);
    const std::string& key = keys_[c];
    SizeProfile profile{*this, free, key, model_.baseline(key), {{0.0, current}},
                        linearResponse(c, free, current, sides.empty() ? 0.0 : sides.front())};
    CandidateFit cf;
    for (double s : sides) profile(s);
    // signature from the first probe (re-fitted: its projection is the effect's own)
    for (const auto& t : profile.trials)
    {
        if (t.first != 0.0 && t.second.model.size())
        {
            cf.signature = (t.second.model - current.model)/t.first;
            break;
        }
    }
    if (cf.signature.size() == 0) cf.signature = Eigen::VectorXd::Zero(measured_.size());
    // a model without sampling noise whose one probe of a one-sided effect raised χ² though
    // its secant, less what a re-fit of the free parameters takes of it, promises a gain a
    // detection test could see (z > shortProbeZ): the probe overshot a narrow valley (near
    // a flow that nearly stops, a second friction's response after the first is far from
    // linear, probe steps far too long), so up to two probes, each a quarter as long
    if (settings_.attribution.runnerMustFit && expressible_[c]->oneSided() && !sides.empty()
     && profile.best() == 0.0)
    {
        // z = g̃·r⊥/|g̃|, from the probe's linear Δχ² as the selection step computes it
        const Eigen::VectorXd r = whitenedResidual(current.model);
        const GapStatistics linear = GapStatistics::compute
        (
            r, current.J.cols() ? whitenedColumns(current.J) : Eigen::MatrixXd(r.size(), 0),
            Eigen::MatrixXd(r.size(), 0), whitenedColumns(cf.signature)
        );
        const double z = std::copysign(std::sqrt(linear.deltaChi2.front()), linear.size.front());
        for (double shorter = 0.25*sides.front(); z > shortProbeZ && profile.best() == 0.0
             && std::abs(shorter) >= 0.05*std::abs(sides.front()); shorter *= 0.25)
        {
            profile(shorter);
        }
    }

    // a one-sided effect that only raises χ² has nothing to refine
    const bool nothing = profile.best() == 0.0 && expressible_[c]->oneSided();
    const auto [a, b] = bracket(c, profile);
    if (refine >= 2 && b > a && !nothing)
    {
        // by reference: the trials it makes are the profile's
        SizeSearch(refine).minimise([&profile](double s) { return profile(s); }, a, b, 1.0);
    }

    const double best = profile.best();
    for (const auto& t : profile.trials)
    {
        cf.trials.trace.emplace_back(t.first, t.second.chi2);
        if (t.first == best) { cf.size = best; cf.fit = t.second; cf.chi2 = t.second.chi2; }
    }
    cf.trials.evaluations = int(profile.trials.size()) - 1;
    cf.trialFits = std::move(profile.trials);
    cf.perSize = profile.perSize;
    cf.trials.size = cf.size;
    cf.trials.chi2 = cf.chi2;
    if (cf.size != 0.0 && cf.fit.model.size())
    {
        cf.signature = (cf.fit.model - current.model)/cf.size;
    }
    cf.note = boundNote(c, free, cf);
    return cf;
}

} // namespace gf
