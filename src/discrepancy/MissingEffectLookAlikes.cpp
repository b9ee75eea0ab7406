/*---------------------------------------------------------------------------*\
Description
    gf::MissingEffectStudy (see the header): a named set checked against the
    catalogue effects outside the candidates. Two effects can change the
    compared observables alike (PIV averaging and a lower restitution both
    scale T alone), and the user's candidates need not hold the one that
    made the gap; naming the candidate would then be a confident wrong name.
    Each named effect is replaced by each look-alike, whose size is found by
    the candidates' own bracketing search (the other free parameters
    re-fitted per trial); a look-alike that fits as well (also on a bound of
    its range, where it would never be named) makes the verdict "ambiguous",
    or "none" when neither detection test saw the gap and one effect was named
    on its own test alone.
\*---------------------------------------------------------------------------*/
#include "discrepancy/MissingEffectStudy.hpp"

#include "caseTree/Format.hpp"

#include <sstream>

namespace gf
{

void MissingEffectStudy::replaceByLookAlikes
(
    StudyReport& report, const Selection& s, std::size_t i, std::vector<std::string>& alike,
    std::ostringstream& found
)
{
    const std::string named = report.effects[i - retune_.size()].name;
    const double margin = settings_.attribution.beatMargin*omnibusScale_;
    // the set without this effect (at the model case's value), re-fitted
    std::vector<RetuneParameter> free = s.free;
    free.erase(free.begin() + std::ptrdiff_t(i));
    Eigen::VectorXd start(Eigen::Index(free.size()));
    for (std::size_t k = 0, j = 0; k < s.free.size(); ++k)
    {
        if (k != i) start(Eigen::Index(j++)) = s.fit.x(Eigen::Index(k));
    }
    const Fit without = solve(free, start, {}, settings_.maxRetuneIterations);
    for (std::size_t c = candidates_; c < expressible_.size(); ++c)
    {
        const CandidateFit cf = fitCandidate(c, free, without, settings_.refineEvaluations);
        const std::string& other = expressible_[c]->name();
        std::ostringstream note;
        note << "look-alike outside the candidates: " << other << " in place of " << named;
        if (cf.size == 0.0 || !std::isfinite(cf.chi2))
        {
            note << " explains nothing of the gap";
        }
        else
        {
            // on a bound (of its range, or pushing a re-tuned parameter onto one) it is
            // never named, but a fit that good there explains the data as well
            note << " fitted to " << cf.size << ", χ² " << cf.chi2 << " against " << s.fit.chi2;
            if (!cf.note.empty()) note << " (" << cf.note << ")";
            if (cf.chi2 <= s.fit.chi2 + margin)
            {
                note << ": as good a fit";
                alike.push_back(other);
                found << (found.tellp() > 0 ? "; " : "") << other << " " << cf.size << " in place of "
                      << named << " (χ² " << cf.chi2 << " against " << s.fit.chi2
                      << "; to tell them apart: " << expressible_[c]->separationHint() << ")";
                if (alike.size() == 1)
                {
                    report.verdict.effect = named;
                    report.verdict.alternative = other;
                }
            }
            else note << ": a worse fit";
        }
        report.boundNotes.push_back(note.str());
    }
}


void MissingEffectStudy::checkLookAlikes(StudyReport& report, const Selection& s)
{
    if (expressible_.size() == candidates_) return;
    std::vector<std::string> alike;
    std::ostringstream found;
    try
    {
        for (std::size_t i = retune_.size(); i < s.free.size(); ++i) replaceByLookAlikes(report, s, i, alike, found);
    }
    catch (const RunBudgetExhausted& e)
    {
        // a name not (fully) checked keeps its verdict, which says so, not only the notes
        std::vector<std::string> names;
        for (std::size_t c = candidates_; c < expressible_.size(); ++c) names.push_back(expressible_[c]->name());
        report.boundNotes.push_back("look-alikes outside the candidates not all checked: " + e.message());
        if (alike.empty())
        {
            report.verdict.message += "; not checked against the look-alikes outside the candidates ("
                                    + joined(names) + "): " + e.message();
            return;
        }
    }
    if (alike.empty()) return;
    Verdict& v = report.verdict;
    if (!v.detected && v.effects.size() == 1)
    {
        // neither detection test saw the gap, and what the one candidate's own test saw an
        // effect outside the candidates explains as well: as for two look-alikes among the
        // candidates (EffectAttribution::ambiguousPair), nothing to report as ambiguous
        v.kind = "none";
        v.lookAlike = true;
        v.message = "no missing effect detectable" + EffectAttribution::tests(v) + "; "
                  + v.effects.front() + " alone passes its own test, but outside the candidates "
                  + found.str() + ". With the candidates alone it would be: " + v.message;
        return;
    }
    v.kind = "ambiguous";
    v.lookAlike = true;
    v.message = "ambiguous: " + joined(v.effects, " + ") + ", or outside the candidates " + found.str()
              + ". With the candidates alone: " + v.message;
}

} // namespace gf
