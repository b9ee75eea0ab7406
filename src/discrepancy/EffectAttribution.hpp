/*---------------------------------------------------------------------------*\
Description
    gf::EffectAttribution: detection and naming from the gap statistics and
    their null distributions.

    Detection: the omnibus χ² of the whitened gap (after re-tuning) and the
    structure statistic (its smooth part along depth), each at significance
    α/2 (Bonferroni over the two tests).

    Naming, over the K candidates the model can express: candidate c
        - is significant when p_c < α/K (Bonferroni),
        - has a valid sign when its fitted size lies on the allowed side
          (positive for one-sided effects),
        - explains share_c = Δχ²_c / (structured gap - its null mean
          + the null mean of Δχ²_c), at most 1: the share of the structured
          gap in excess of the noise,
    and is eligible when all three hold with share_c >= shareThreshold. The
    best eligible candidate is named when it beats the runner-up (the next
    best candidate with a valid sign) by at least beatMargin in Δχ² and
    their signatures are not nearly parallel (|cos| < ambiguityCosine);
    for a model with sampling noise of its own (runnerMustFit off) also when
    the lead exceeds decisiveLead standard deviations of the difference of
    the two fits' residual χ² (two large fits have parallel secants: both
    point at the data; their residuals still tell them apart), and only for
    a gap a detection test saw (its candidates' Δχ² are the best of several
    noisy runs, which their null does not know); otherwise the verdict is "ambiguous: A or B" with the observable in
    which their fitted signatures differ most. No eligible candidate: a
    detected gap is "unexplained", an undetected one "none" (no missing
    effect detectable). When a significant candidate of the wrong sign beats
    the best eligible one by beatMargin, the gap has the shape of an effect
    run backwards, which the catalogue cannot hold: "unexplained".

    Detectable size of c: the size whose signal √(Δχ²) passes the test with the
    power of detectionMargin standard deviations beyond its critical value,
    z_{1-α/(2K)} + detectionMargin for an exactly known noise; with an estimated
    one (null c F(1, ν₂)) the margin grows with the spread of that estimate.

Usage
    gf::Verdict v = gf::EffectAttribution(settings).decide(stats, null, candidates, layout, scores);
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"
#include "discrepancy/GapStatistics.hpp"
#include "discrepancy/NullCalibration.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gf
{

struct AttributionSettings
{
    double significance = 0.01;       //!< α, family-wise
    double shareThreshold = 0.5;
    double beatMargin = 4.0;          //!< Δχ² lead over the runner-up
    double ambiguityCosine = 0.95;
    double detectionMargin = 2.5;     //!< z above the critical value for "detectable"
    //- A runner-up whose own fit leaves a residual the noise cannot explain is no
    //  alternative. Only for a deterministic model: the trial χ² of a model with sampling
    //  noise of its own (the DEM chain) differ from run to run by more than Δχ² margins
    bool runnerMustFit = true;
    //- Such a model (runnerMustFit off): a lead larger than this many standard deviations
    //  of the difference of the two fits' residual χ² (each a non-central χ² over the
    //  omnibus entries, variance 2n + 4λ) names the better one even when the signatures
    //  are parallel; 0 turns the rule off
    double decisiveLead = 3.0;
};

struct CandidateScore
{
    std::string name, key, note;
    bool expressible = false;
    double probeStep = 0.0;
    double size = 0.0;                //!< fitted size (joint fit)
    double deltaChi2 = 0.0;
    double pValue = 1.0;
    double share = 0.0;
    double detectableSize = 0.0;
    double linearSize = 0.0;          //!< from the first probe alone
    double residualP = 1.0;           //!< omnibus p of the residual with it fitted
    bool onBound = false;             //!< fit on a bound of the range (or a nuisance's)
    std::vector<std::pair<double, double>> trials;   //!< (size, χ²) of the joint fit
    bool significant = false, signOk = false, eligible = false;
};

struct Verdict
{
    std::string kind;                 //!< named, partly, ambiguous, unexplained, none
    std::string effect, alternative;  //!< (first) named effect; the other of an ambiguous pair
    std::vector<std::string> effects; //!< named or partly: the selected set
    std::vector<std::string> residualIn;     //!< partly: observables whose residual is structured
    std::vector<std::string> contradictedBy; //!< held-out observables that contradict the fit
    std::string separatingObservable;
    //- named: the one observable every named effect changes alone ("": several)
    std::string changesAlone;
    std::string message;
    double omnibusP = 1.0, structureP = 1.0;
    bool detected = false;
    //- ambiguous: the |cosine| of the two fitted signatures (below ambiguityCosine: the
    //  pair differs in shape and was ambiguous only for lack of a Δχ² lead)
    double cosine = 0.0;
    //- A model with sampling noise of its own: the lead over the runner-up in standard
    //  deviations of the two fits' residual χ² (0 when not computed)
    double leadSigmas = 0.0;
    //- ambiguous: the alternative fits better but on a bound (of its range or a
    //  nuisance's); the pair is resolved only if both are selected
    bool boundedRival = false;
    //- ambiguous: the alternative is a look-alike outside the candidates (StudySettings::lookAlikes)
    bool lookAlike = false;
};

class EffectAttribution
{
public:
    explicit EffectAttribution(AttributionSettings settings) : settings_(settings) {}

    //- `candidates` and the columns of the statistics' signatures correspond;
    //  fills `scores` (one per candidate, in order). A non-empty `vetoes[c]`
    //  (e.g. "fit on the bound of its range") makes candidate c ineligible and
    //  becomes its note. "ambiguous" needs a detection test to have fired, and a
    //  runner-up that is a viable explanation: `residualP[c]`, the p of the omnibus
    //  test of the residual with candidate c fitted, at least α/2 (empty: all viable).
    //  `family`: the number K of candidates α is shared over (0: those given); a later
    //  step of a forward selection keeps the first step's K, so that an effect added
    //  after others is tested as strictly as the first.
    Verdict decide
    (
        const GapStatistics& stats, const NullCalibration& null,
        const std::vector<const Effect*>& candidates, const std::vector<std::string>& keys,
        const ObservableLayout& layout, std::vector<CandidateScore>& scores,
        const std::vector<std::string>& vetoes = {}, const std::vector<double>& residualP = {},
        std::size_t family = 0
    ) const;

    //- " (omnibus p = .., structure p = ..)": both detection tests, for every message
    static std::string tests(const Verdict& v);

private:
    //- The whitened signal √Δχ² at which a candidate whose Δχ² has `null` passes its test
    //  at `perCandidate` with the power of detectionMargin standard deviations
    double detectableSignal(const ScaledChiSquared& null, double perCandidate) const;

    //- Candidate c's score (its tests at α/K = perCandidate, detectable size, note)
    CandidateScore score(std::size_t c, const Effect& e, const std::string& key,
                         const GapStatistics& stats, const NullCalibration& null, double perCandidate,
                         const std::vector<std::string>& vetoes, const std::vector<double>& residualP) const;
    //- No eligible candidate: "unexplained" when a detection test fired, else "none"
    Verdict withoutEligible(Verdict v, const std::vector<std::size_t>& order,
                            const std::vector<CandidateScore>& scores) const;
    //- Is the runner-up a look-alike of the best (signature cosine, Δχ² lead, viability,
    //  decisiveLead)? Sets cosine and v.leadSigmas
    bool lookAlike(const GapStatistics& stats, const std::vector<CandidateScore>& scores,
                   std::size_t best, std::size_t runner, double& cosine, Verdict& v) const;
    Verdict named(Verdict v, const std::vector<CandidateScore>& scores, std::size_t best, int runner,
                  double cosine) const;
    //- "ambiguous: A or B" with the observable that separates them (or "none" undetected)
    Verdict ambiguousPair(Verdict v, const GapStatistics& stats, const std::vector<const Effect*>& candidates,
                          const ObservableLayout& layout, const std::vector<CandidateScore>& scores,
                          std::size_t best, std::size_t runner, double cosine) const;

    AttributionSettings settings_;
};

} // namespace gf
