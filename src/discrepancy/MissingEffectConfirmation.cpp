/*---------------------------------------------------------------------------*\
Description
    gf::MissingEffectStudy (see the header): the run, the confirmation gate
    of the selected set (the residual per observable, held-out observables)
    and the final verdict.
\*---------------------------------------------------------------------------*/
#include "discrepancy/MissingEffectStudy.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/Format.hpp"
#include "discrepancy/GapStatistics.hpp"
#include "discrepancy/NullCalibration.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

//- The predictive covariance of a held-out block, Σ_HH + J_H Cov J_Hᵀ with Cov the
//  fitted parameters' covariance from the fitted rows, and (in `response`) the
//  parameters' response to the noise of the fitted rows, δx = Cov J_Fwᵀ W e_F
Eigen::MatrixXd predictiveCovariance
(
    const Eigen::MatrixXd& sigma, const Eigen::MatrixXd& J, const std::vector<Eigen::Index>& fitRows,
    const std::vector<Eigen::Index>& rows, Eigen::MatrixXd* response
)
{
    Eigen::MatrixXd C = sigma(rows, rows);
    if (J.cols() == 0) return C;
    const Eigen::MatrixXd JH = J(rows, Eigen::all);
    const Eigen::LLT<Eigen::MatrixXd> llt(Eigen::MatrixXd(sigma(fitRows, fitRows)));
    const Eigen::MatrixXd LJ = llt.matrixL().solve(Eigen::MatrixXd(J(fitRows, Eigen::all)));
    const Eigen::MatrixXd cov = (LJ.transpose()*LJ).completeOrthogonalDecomposition().pseudoInverse();
    C += JH*cov*JH.transpose();
    if (response)
    {
        const Eigen::Index n = Eigen::Index(fitRows.size());
        *response = cov*LJ.transpose()*Eigen::MatrixXd(llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n)));
    }
    return C;
}

//- p of a held-out block's predictive χ² dᵀC⁻¹d, calibrated by redrawing the noise and
//  its estimate as gf::NullCalibration does
double heldOutP
(
    const NoiseModel& noise, const NoiseCovariance& estimate, const Eigen::VectorXd& d,
    const std::vector<Eigen::Index>& fitRows, const std::vector<Eigen::Index>& rows,
    const Eigen::MatrixXd& J, int samples, unsigned seed, double& chi2
)
{
    chi2 = d.dot(predictiveCovariance(estimate.matrix, J, fitRows, rows, nullptr).ldlt().solve(d));
    std::mt19937_64 rng(seed);
    std::vector<double> null;
    for (int s = 0; s < samples; ++s)
    {
        Eigen::VectorXd e;
        const NoiseCovariance again = noise.simulate(rng, e);
        Eigen::MatrixXd response;
        const Eigen::MatrixXd C = predictiveCovariance(again.matrix, J, fitRows, rows, &response);
        Eigen::VectorXd r = e(rows);
        if (J.cols() > 0) r -= J(rows, Eigen::all)*(response*Eigen::VectorXd(e(fitRows)));
        null.push_back(r.dot(C.ldlt().solve(r)));
    }
    return ScaledChiSquared::matchWithEstimatedNoise(null, double(rows.size())).survival(chi2);
}


} // namespace


void MissingEffectStudy::confirm(StudyReport& report, const Selection& s)
{
    const Eigen::MatrixXd S = structureBasis(fitLayout_, settings_.structureDegree);
    const Eigen::MatrixXd Jrows = s.fit.J(fitRows_, Eigen::all);
    const NullCalibration null(noise_, Jrows, S, Eigen::MatrixXd(Eigen::Index(fitRows_.size()), 0),
                               settings_.nullSamples, settings_.seed + 7, fitRows_, &fitLayout_,
                               settings_.structureDegree);
    const Eigen::MatrixXd Jw = whitenedColumns(s.fit.J);
    const Eigen::MatrixXd Sw = fitCholeskyL_.triangularView<Eigen::Lower>().solve(S);
    const GapStatistics g = GapStatistics::compute(whitenedResidual(s.fit.model), Jw, Sw,
                                                   Eigen::MatrixXd(Eigen::Index(fitRows_.size()), 0));
    report.omnibusPAfter = null.omnibus.survival(g.omnibus);
    report.structurePAfter = null.structure.survival(g.structure);
    const BlockGaps blocks = blockGaps(g.projectedResidual, Jw, fitLayout_, settings_.structureDegree);

    // the same tests as the detection, overall at α/2 each, per observable at α/2
    // shared over the observables (fitted and held out)
    const double alpha = settings_.attribution.significance;
    const double perBlock = 0.5*alpha/double(layout_.blocks().size());
    for (ObservableGap& gap : report.gaps)
    {
        gap.heldOut = !fitLayout_.has(gap.name);
        if (!gap.heldOut)
        {
            std::size_t k = 0;
            while (fitLayout_.blocks()[k].name != gap.name) ++k;
            gap.pAfter = null.blockOmnibus[k].survival(blocks.omnibus[k]);
            gap.structurePAfter = null.blockStructure[k].survival(blocks.structure[k]);
            gap.passed = gap.pAfter >= perBlock && gap.structurePAfter >= perBlock;
            continue;
        }
        const ObservableBlock& b = layout_.block(gap.name);
        std::vector<Eigen::Index> rows;
        for (std::size_t k = 0; k < b.size; ++k) rows.push_back(Eigen::Index(b.begin + k));
        const Eigen::VectorXd d = measured_(rows) - s.fit.model(rows);
        double chi2 = 0.0;
        gap.pAfter = heldOutP(noise_, covariance_, d, fitRows_, rows, s.fit.J, settings_.nullSamples,
                              settings_.seed + 11, chi2);
        gap.structurePAfter = gap.pAfter;
        gap.passed = gap.pAfter >= perBlock;
    }
}


MissingEffectStudy::Fit MissingEffectStudy::retunedBaseline(StudyReport& report, Eigen::VectorXd& original)
{
    Eigen::VectorXd theta0(Eigen::Index(retune_.size()));
    for (std::size_t i = 0; i < retune_.size(); ++i) theta0(Eigen::Index(i)) = model_.baseline(retune_[i].key);
    original = evaluate(values(retune_, theta0, {}));
    if (original.size() == 0)
    {
        throw Error("the model case has no solution at its baseline parameters");
    }
    Fit base = solve(retune_, theta0, {}, settings_.maxRetuneIterations, original);
    if (!retune_.empty() && base.J.cols() && settings_.maxRetuneIterations <= 0)
    {
        base.J = jacobian(retune_, base, {});
    }
    report.retuned = values(retune_, base.x, {});
    for (std::size_t i = 0; i < retune_.size(); ++i)
    {
        const double x = base.x(Eigen::Index(i));
        if (onBound(retune_, i, x))
        {
            std::ostringstream m;
            m << retune_[i].key << " is on its bound (" << x << ") after re-tuning the baseline";
            report.boundNotes.push_back(m.str());
        }
    }
    return base;
}


void MissingEffectStudy::recordCalibration(StudyReport& report, const Selection& s) const
{
    for (const auto& e : effects_)
    {
        if (!e->expressibleBy(model_.kind()))
        {
            report.notExpressible.push_back(e->name());
            CandidateScore c;
            c.name = e->name();
            c.note = "not expressible by this model (" + model_.kind() + ")";
            report.candidates.push_back(c);
        }
    }
    for (const SelectedEffect& e : report.effects)
    {
        report.calibratedBaseline[e.key] = model_.baseline(e.key) + e.fit.size;
    }
    for (std::size_t i = 0; i < retune_.size(); ++i)
    {
        report.calibratedBaseline[retune_[i].key] = s.fit.x(Eigen::Index(i));
    }
    if (!report.effects.empty())
    {
        report.fit = report.effects.front().fit;
        report.fittedKey = report.effects.front().key;
    }

}


void MissingEffectStudy::recordGaps(StudyReport& report, const Eigen::VectorXd& original, const Fit& base,
                                    const Selection& s) const
{
    const Eigen::Index n = measured_.size();
    const auto L = choleskyL_.triangularView<Eigen::Lower>();
    // the gap per observable before and after
    const Eigen::VectorXd wOriginal = L.solve(measured_ - original);
    const Eigen::VectorXd wBefore = L.solve(measured_ - base.model);
    const Eigen::VectorXd wAfter = L.solve(measured_ - s.fit.model);
    for (ObservableGap& g : report.gaps)
    {
        const ObservableBlock& b = layout_.block(g.name);
        const Eigen::Index i0 = Eigen::Index(b.begin), m = Eigen::Index(b.size);
        g.original = wOriginal.segment(i0, m).squaredNorm();
        g.before = wBefore.segment(i0, m).squaredNorm();
        g.after = wAfter.segment(i0, m).squaredNorm();
    }
    report.measured = measured_;
    report.modelOriginal = original;
    report.modelBefore = base.model;
    report.modelAfter = s.fit.model;
    report.chi2Before = wBefore.squaredNorm();
    report.chi2After = wAfter.squaredNorm();
    const Eigen::MatrixXd S = structureBasis(layout_, settings_.structureDegree);
    const Eigen::MatrixXd Sw = L.solve(S);
    const Eigen::MatrixXd none(n, 0);
    const Eigen::MatrixXd Jb = base.J.cols() ? Eigen::MatrixXd(L.solve(base.J)) : none;
    report.structureBefore = GapStatistics::compute(wBefore, Jb, Sw, none).structure;
    report.structureAfter = GapStatistics::compute(wAfter, Jb, Sw, none).structure;
}


StudyReport MissingEffectStudy::run()
{
    StudyReport report;
    report.noise = covariance_;
    runsAtStart_ = model_.runs();

    // 1. baseline and the nuisance parameters
    Eigen::VectorXd original;
    const Fit base = retunedBaseline(report, original);
    // 2. forward selection with joint fits
    for (const ObservableBlock& b : layout_.blocks())
    {
        ObservableGap g;
        g.name = b.name;
        g.entries = int(b.size);
        report.gaps.push_back(g);
    }
    const Selection baselineAlone{retune_, base, Verdict(), Verdict(), {}};
    Selection s = candidates_ == 0 ? baselineAlone : select(report, base);
    if (candidates_ == 0)
    {
        std::vector<CandidateScore> scores;
        CandidateFit none;
        double omnibus = 0.0, structure = 0.0;
        std::vector<std::size_t> remaining;
        report.verdict = selectionStep(s.free, s.fit, remaining, scores, none, omnibus, structure);
        report.omnibus = omnibus;
        report.structure = structure;
        report.omnibusDof = lastDof_.first;
        report.structureDof = lastDof_.second;
        report.structuredGap = lastStructuredGap_;
    }
    // 3. confirmation of the selected set, and the verdict
    confirm(report, s);
    if (!report.effects.empty()) decideSelected(report, s);
    if (report.verdict.kind == "named") checkLookAlikes(report, s);
    if (report.verdict.kind == "none" && !report.effects.empty())
    {
        // a look-alike took the name back (checkLookAlikes): the report is that of the
        // baseline re-tuned alone, its tests "after" included
        report.effects.clear();
        report.verdict.effects.clear();
        s = baselineAlone;
        confirm(report, s);
    }
    recordCalibration(report, s);
    recordGaps(report, original, base, s);
    report.runs = model_.runs() - runsAtStart_;
    return report;
}


void MissingEffectStudy::decideSelected(StudyReport& report, const Selection& s)
{
    Verdict& v = report.verdict;
    const std::string firstStep = v.message;
    std::vector<std::string> names, residual, contradicted;
    std::ostringstream sizes;
    for (const SelectedEffect& e : report.effects)
    {
        names.push_back(e.name);
        sizes << (sizes.tellp() > 0 ? ", " : "") << e.name << " " << e.fit.size << " ("
              << e.fit.lower << " … " << e.fit.upper << ")";
    }
    std::ostringstream where;
    for (const ObservableGap& g : report.gaps)
    {
        if (g.passed) continue;
        (g.heldOut ? contradicted : residual).push_back(g.name);
        where << (where.tellp() > 0 ? ", " : "") << g.name << " (p = " << g.pAfter;
        if (!g.heldOut) where << ", structure p = " << g.structurePAfter;
        where << ")";
    }
    const double halfAlpha = 0.5*settings_.attribution.significance;
    if (report.omnibusPAfter < halfAlpha || report.structurePAfter < halfAlpha)
    {
        if (residual.empty()) residual.push_back("all observables together");
    }
    v.effects = names;
    v.effect = names.front();
    v.alternative.clear();
    v.residualIn = residual;
    v.contradictedBy = contradicted;
    std::ostringstream m;
    if (!s.onBound.empty())
    {
        // a fit on a bound is never named
        v.kind = "unexplained";
        v.effect.clear();
        m << "unexplained (closest " << joined(names, " + ") << ": " << joined(s.onBound, "; ")
          << "; the model cannot follow the data inside the parameters' ranges)";
    }
    else if (!contradicted.empty())
    {
        v.kind = "unexplained";
        v.effect.clear();
        m << "unexplained (closest " << joined(names, " + ") << ", contradicted by "
          << joined(contradicted) << "): the fit of " << sizes.str() << " leaves the held-out "
          << joined(contradicted) << " outside its noise: " << where.str();
    }
    else if (!residual.empty() || s.stopped.kind == "ambiguous" || s.stopped.kind == "unexplained")
    {
        v.kind = "partly";
        m << "partly explained by " << joined(names, " + ") << " (" << sizes.str() << ")";
        if (!residual.empty())
        {
            m << ": residual structure remains in " << joined(residual);
            if (where.tellp() > 0) m << " — " << where.str();
        }
        if (s.stopped.kind == "ambiguous" || (s.stopped.kind == "unexplained" && s.stopped.detected))
        {
            m << "; then " << s.stopped.message;
        }
    }
    else
    {
        v.kind = "named";
        m << "named " << joined(names, " + ") << " (" << sizes.str() << "); the residual is"
          << " consistent with the noise in every observable (omnibus p = " << report.omnibusPAfter
          << ", structure p = " << report.structurePAfter << ")";
        // a name on one observable alone: what it measured is that observable's change
        const auto changesAlone = [this](const SelectedEffect& e)
        {
            return expressible_[index(e.name)]->changesAlone(model_.kind());
        };
        const std::string alone = changesAlone(report.effects.front());
        if (!alone.empty() && std::all_of(report.effects.begin(), report.effects.end(),
                                          [&](const SelectedEffect& e) { return changesAlone(e) == alone; }))
        {
            v.changesAlone = alone;
            m << "; named on " << alone << " alone: " << joined(names, " + ") << " changes nothing"
              << " else compared, so any cause that changes " << alone << " as it does fits as well";
        }
    }
    m << EffectAttribution::tests(v) << ". First step: " << firstStep;
    v.message = m.str();
}

} // namespace gf
