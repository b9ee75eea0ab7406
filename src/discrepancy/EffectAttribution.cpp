/*---------------------------------------------------------------------------*\
Description
    gf::EffectAttribution (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/EffectAttribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

namespace
{
std::string percent(double share)
{
    std::ostringstream s;
    s << int(std::lround(100.0*share)) << " %";
    return s.str();
}

//- Candidates by Δχ², valid sign first
std::vector<std::size_t> byFit(const std::vector<CandidateScore>& scores)
{
    std::vector<std::size_t> order(scores.size());
    for (std::size_t c = 0; c < order.size(); ++c) order[c] = c;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b)
    {
        if (scores[a].signOk != scores[b].signOk) return scores[a].signOk;
        return scores[a].deltaChi2 > scores[b].deltaChi2;
    });
    return order;
}

int firstEligible(const std::vector<std::size_t>& order, const std::vector<CandidateScore>& scores)
{
    for (std::size_t c : order)
    {
        if (scores[c].eligible) return int(c);
    }
    return -1;
}

//- The significant candidate of the wrong sign that fits best (-1: none)
int bestBackwards(const std::vector<std::size_t>& order, const std::vector<CandidateScore>& scores)
{
    int backwards = -1;
    for (std::size_t c : order)
    {
        if (!scores[c].signOk && scores[c].significant
         && (backwards < 0 || scores[c].deltaChi2 > scores[std::size_t(backwards)].deltaChi2))
        {
            backwards = int(c);
        }
    }
    return backwards;
}

//- The runner-up (the next candidate of valid sign whose fit is not on a bound) and the
//  first significant candidate of valid sign on a bound, after `best` (-1: none)
std::pair<int, int> runnerAndBounded
(
    const std::vector<std::size_t>& order, const std::vector<CandidateScore>& scores, int best
)
{
    int runner = -1, bounded = -1;
    for (std::size_t c : order)
    {
        if (int(c) == best || !scores[c].signOk) continue;
        if (scores[c].onBound)
        {
            if (bounded < 0 && scores[c].significant) bounded = int(c);
            continue;
        }
        if (runner < 0) runner = int(c);
    }
    return {runner, bounded};
}
} // namespace


CandidateScore EffectAttribution::score
(
    std::size_t c, const Effect& e, const std::string& key, const GapStatistics& stats,
    const NullCalibration& null, double perCandidate, const std::vector<std::string>& vetoes,
    const std::vector<double>& residualP
) const
{
    CandidateScore s;
    s.name = e.name();
    s.key = key;
    s.expressible = true;
    s.probeStep = e.probeStep();
    s.size = stats.size[c];
    s.deltaChi2 = stats.deltaChi2[c];
    s.pValue = null.candidates[c].survival(s.deltaChi2);
    // share of the structured gap in excess of its noise (the candidate's own
    // noise expectation stays in the denominator)
    const double excess = stats.structuredGap - null.structuredGapMean + null.candidates[c].mean();
    s.share = s.deltaChi2 > 0.0 ? s.deltaChi2/std::max(excess, s.deltaChi2) : 0.0;
    s.significant = s.pValue < perCandidate;
    s.signOk = e.oneSided() ? s.size > 0.0 : (s.size >= e.minimumSize() && s.size <= e.maximumSize());
    const std::string veto = c < vetoes.size() ? vetoes[c] : std::string();
    s.onBound = !veto.empty();
    s.residualP = c < residualP.size() ? residualP[c] : 1.0;
    s.eligible = s.significant && s.signOk && s.share >= settings_.shareThreshold && veto.empty();
    const double norm = stats.signatureNorm[c];
    s.detectableSize = norm > 0.0 ? detectableSignal(null.candidates[c], perCandidate)/norm : HUGE_VAL;
    if (norm <= 0.0) s.note = "no signature left after re-tuning the baseline";
    else if (!veto.empty()) s.note = veto;
    else if (!s.signOk) s.note = "fitted size has the wrong sign";
    if (s.detectableSize > std::max(std::abs(e.minimumSize()), std::abs(e.maximumSize())))
    {
        s.note += std::string(s.note.empty() ? "" : "; ")
                + "detectable size outside the effect's range";
    }
    return s;
}


double EffectAttribution::detectableSignal(const ScaledChiSquared& null, double perCandidate) const
{
    // the null is c F(1, ν₂) = c t²_ν₂ (c χ²_1 when ν₂ is 0): an effect of whitened size δ√c
    // gives c ((Z + δ)/√V)², V = χ²_ν₂/ν₂. It passes t_crit with the power of a margin of m
    // standard deviations when δ = t_crit E[√V] + m sd(Z - t_crit √V) (normal approximation,
    // E √V ≈ 1 - 1/(4ν₂), var √V ≈ 1/(2ν₂)): z_{1-α/(2K)} + m for an exactly known noise
    const double c = null.scale*null.dof;
    const double t = std::sqrt(null.criticalValue(perCandidate)/c);
    const double m = settings_.detectionMargin;
    const double nu2 = null.denominatorDof;
    const double delta = nu2 > 0.0
        ? t*(1.0 - 0.25/nu2) + m*std::sqrt(1.0 + 0.5*t*t/nu2)
        : t + m;
    return std::sqrt(c)*delta;
}


Verdict EffectAttribution::withoutEligible
(
    Verdict v, const std::vector<std::size_t>& order, const std::vector<CandidateScore>& scores
) const
{
    std::ostringstream m;
    if (v.detected)
    {
        v.kind = "unexplained";
        m << "the gap is larger than the noise (omnibus p = " << v.omnibusP
          << ", structure p = " << v.structureP << ") but no candidate explains it";
        if (!order.empty())
        {
            const CandidateScore& top = scores[order.front()];
            m << "; the best, " << top.name << ", explains " << percent(top.share)
              << " of the structured gap (p = " << top.pValue << ")";
        }
    }
    else
    {
        v.kind = "none";
        m << "no missing effect detectable (omnibus p = " << v.omnibusP
          << ", structure p = " << v.structureP << ")";
    }
    v.message = m.str();
    return v;
}


bool EffectAttribution::lookAlike
(
    const GapStatistics& stats, const std::vector<CandidateScore>& scores, std::size_t best,
    std::size_t runner, double& cosine, Verdict& v
) const
{
    const CandidateScore& b = scores[best];
    const Eigen::VectorXd gb = stats.projectedSignatures.col(Eigen::Index(best));
    const Eigen::VectorXd gr = stats.projectedSignatures.col(Eigen::Index(runner));
    cosine = std::abs(gb.dot(gr))/(gb.norm()*gr.norm() + 1e-300);
    // a look-alike is an alternative only while its own fit leaves a residual the
    // noise can explain (secant signatures of two large fits are parallel by
    // construction: both point at the data)
    const bool viable = !settings_.runnerMustFit || scores[runner].residualP >= 0.5*settings_.significance;
    const double lead = b.deltaChi2 - scores[runner].deltaChi2;
    bool ambiguous = (cosine >= settings_.ambiguityCosine || lead < settings_.beatMargin)
                  && (viable || lead < settings_.beatMargin);
    // a model with sampling noise of its own: each fit's residual χ² (omnibus minus its
    // Δχ²) is a non-central χ² over the omnibus entries, variance 2n + 4λ with λ its
    // excess over n; a lead beyond decisiveLead standard deviations of their difference
    // is not the noise of the runs (the measured noise they share makes this conservative)
    if (!settings_.runnerMustFit && settings_.decisiveLead > 0.0)
    {
        const double n = stats.omnibusDof;
        const auto variance = [&](double deltaChi2)
        {
            const double residual = std::max(stats.omnibus - deltaChi2, 0.0);
            return 2.0*n + 4.0*std::max(residual - n, 0.0);
        };
        const double sd = std::sqrt(variance(b.deltaChi2) + variance(scores[runner].deltaChi2));
        v.leadSigmas = sd > 0.0 ? lead/sd : 0.0;
        if (lead >= settings_.beatMargin && v.leadSigmas >= settings_.decisiveLead) ambiguous = false;
    }
    return ambiguous;
}


Verdict EffectAttribution::named
(
    Verdict v, const std::vector<CandidateScore>& scores, std::size_t best, int runner, double cosine
) const
{
    const CandidateScore& b = scores[best];
    std::ostringstream m;
    v.kind = "named";
    v.effect = b.name;
    m << b.name << " explains " << percent(b.share) << " of the structured gap (p = "
      << b.pValue << ", fitted size " << b.size << ")" << tests(v);
    if (runner >= 0)
    {
        m << "; runner-up " << scores[std::size_t(runner)].name << " Δχ² "
          << scores[std::size_t(runner)].deltaChi2 << " against " << b.deltaChi2;
        if (v.leadSigmas > 0.0)
        {
            m << " (a lead of " << v.leadSigmas << " standard deviations of the two fits' residual χ²"
              << ", signature cosine " << cosine << ")";
        }
    }
    v.message = m.str();
    return v;
}


Verdict EffectAttribution::ambiguousPair
(
    Verdict v, const GapStatistics& stats, const std::vector<const Effect*>& candidates,
    const ObservableLayout& layout, const std::vector<CandidateScore>& scores, std::size_t best,
    std::size_t runner, double cosine
) const
{
    const CandidateScore& b = scores[best];
    const CandidateScore& r = scores[runner];
    std::ostringstream m;
    if (!v.detected)
    {
        // look-alikes that neither detection test saw: nothing to report as ambiguous
        v.kind = "none";
        m << "no missing effect detectable" << tests(v) << "; " << b.name << " and " << r.name
          << " would fit alike (signature cosine " << cosine << ")";
        v.message = m.str();
        return v;
    }
    v.kind = "ambiguous";
    v.cosine = cosine;
    v.effect = b.name;
    v.alternative = r.name;
    // where do the two fitted signatures differ most?
    const Eigen::VectorXd diff = b.size*stats.projectedSignatures.col(Eigen::Index(best))
                               - r.size*stats.projectedSignatures.col(Eigen::Index(runner));
    double largest = 0.0;
    for (const ObservableBlock& block : layout.blocks())
    {
        const double d2 = diff.segment(Eigen::Index(block.begin), Eigen::Index(block.size)).squaredNorm();
        if (d2 > largest) { largest = d2; v.separatingObservable = block.name; }
    }
    m << "ambiguous: " << b.name << " or " << r.name << " (signature cosine " << cosine
      << ", Δχ² " << b.deltaChi2 << " and " << r.deltaChi2;
    if (v.leadSigmas > 0.0)
    {
        m << ", a lead of " << v.leadSigmas << " standard deviations of the two fits' residual χ², "
          << settings_.decisiveLead << " needed";
    }
    m << ")" << tests(v) << "; ";
    if (largest >= 1.0)
    {
        m << "they differ most in " << v.separatingObservable << " (Δχ² " << largest
          << " between the two fits): measure it more precisely";
    }
    else
    {
        v.separatingObservable.clear();
        m << "no compared observable separates them (difference Δχ² " << largest
          << " below the noise)";
    }
    const Effect* eb = candidates[best];
    const Effect* er = candidates[runner];
    m << "; " << eb->name() << ": " << eb->separationHint()
      << "; " << er->name() << ": " << er->separationHint();
    v.message = m.str();
    return v;
}


Verdict EffectAttribution::decide
(
    const GapStatistics& stats, const NullCalibration& null,
    const std::vector<const Effect*>& candidates, const std::vector<std::string>& keys,
    const ObservableLayout& layout, std::vector<CandidateScore>& scores,
    const std::vector<std::string>& vetoes, const std::vector<double>& residualP, std::size_t family
) const
{
    Verdict v;
    const double alpha = settings_.significance;
    v.omnibusP = null.omnibus.survival(stats.omnibus);
    v.structureP = null.structure.survival(stats.structure);
    v.detected = v.omnibusP < 0.5*alpha || v.structureP < 0.5*alpha;

    const std::size_t K = std::max(family, candidates.size());
    const double perCandidate = K > 0 ? alpha/double(K) : alpha;
    scores.clear();
    for (std::size_t c = 0; c < candidates.size(); ++c)
    {
        scores.push_back(score(c, *candidates[c], keys[c], stats, null, perCandidate, vetoes, residualP));
    }
    const std::vector<std::size_t> order = byFit(scores);
    const int best = firstEligible(order, scores);
    if (best < 0) return withoutEligible(v, order, scores);
    const CandidateScore& b = scores[std::size_t(best)];

    // a model with sampling noise of its own: a candidate's Δχ² is the best of several noisy
    // runs, which its null (one linear fit) does not know; a gap neither detection test sees
    // is named by nothing
    if (!settings_.runnerMustFit && !v.detected)
    {
        std::ostringstream m;
        v.kind = "none";
        m << "no missing effect detectable (omnibus p = " << v.omnibusP << ", structure p = "
          << v.structureP << "); " << b.name << " alone passes its own test (p = "
          << b.pValue << "), which a model with sampling noise of its own"
          << " does not calibrate (its fit keeps the best of several noisy runs)";
        v.message = m.str();
        return v;
    }

    // a look-alike of the wrong sign that fits clearly better: the gap has the shape of
    // an effect run backwards (e.g. T raised where PIV averaging can only lower it),
    // which no candidate of the catalogue can be; naming the valid one would be wrong
    const int backwards = bestBackwards(order, scores);
    if (backwards >= 0 && scores[std::size_t(backwards)].deltaChi2 >= b.deltaChi2 + settings_.beatMargin)
    {
        const CandidateScore& w = scores[std::size_t(backwards)];
        std::ostringstream m;
        v.kind = "unexplained";
        m << "the gap is larger than the noise but its shape is that of " << w.name
          << " with a size of the wrong sign (" << w.size << ", Δχ² " << w.deltaChi2 << "), which"
          << " fits better than the best valid candidate, " << b.name << " (Δχ² " << b.deltaChi2
          << "): an effect outside the catalogue" << tests(v);
        v.message = m.str();
        return v;
    }

    // a candidate on a bound that fits clearly better than the best is a rival of its own
    const auto [runner, bounded] = runnerAndBounded(order, scores, best);
    if (bounded >= 0 && scores[std::size_t(bounded)].deltaChi2 >= b.deltaChi2 + settings_.beatMargin
     && v.detected)
    {
        // e.g. one effect of two present: alone, the other pushes a nuisance parameter
        // onto its bound. The study adds the best tentatively and names it only if the
        // bounded one joins it later
        const CandidateScore& o = scores[std::size_t(bounded)];
        std::ostringstream m;
        v.kind = "ambiguous";
        v.effect = b.name;
        v.alternative = o.name;
        v.boundedRival = true;
        m << "unexplained: " << o.name << " fits better than " << b.name << " (Δχ² " << o.deltaChi2
          << " against " << b.deltaChi2 << ") but " << o.note << tests(v);
        v.message = m.str();
        return v;
    }
    double cosine = 0.0;
    const bool ambiguous = runner >= 0
        && lookAlike(stats, scores, std::size_t(best), std::size_t(runner), cosine, v);
    if (!ambiguous) return named(v, scores, std::size_t(best), runner, cosine);
    return ambiguousPair(v, stats, candidates, layout, scores, std::size_t(best), std::size_t(runner), cosine);
}


std::string EffectAttribution::tests(const Verdict& v)
{
    std::ostringstream m;
    m << " (omnibus p = " << v.omnibusP << ", structure p = " << v.structureP << ")";
    return m.str();
}

} // namespace gf
