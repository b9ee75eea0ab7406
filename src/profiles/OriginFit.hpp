/*---------------------------------------------------------------------------*\
Description
    Least-squares line through the origin, y = a x, with the statistics the
    paper reports for its calibration (§3.2.2, Fig 7):

        a      = sum(x y) / sum(x^2)
        R^2    = 1 - sum((y - a x)^2) / sum(y^2)          (uncentred)
        within = share of points with |y - a x| <= f |a x|, f = 10 %, 20 %

    R^2 choice: for a fit forced through the origin the usual definition
    (and the one a spreadsheet trendline with intercept 0, and R's lm(y ~ 0 +
    x), report) measures the residual against sum(y^2), not against the
    spread about the mean; the paper's 0.999 and 0.992 are most likely this.
    The centred 1 - SSres/sum((y - mean y)^2), which is lower and can be
    negative, is reported as r2Centred.

    Bootstrap: pairs resampled with replacement `resamples` times (fixed seed,
    so a rerun gives the same interval), the 2.5 and 97.5 percentiles of a.

    Pairs with a non-finite x or y are skipped (a NaN bin is no measurement).

Usage
    gf::OriginFit fit = gf::OriginFit::fit(tPiv, tDem);
    fit.slope, fit.r2, fit.within10, fit.within20, fit.points
    gf::OriginFit::bootstrap(tPiv, tDem, fit, 2000, 1);   // fills ciLow, ciHigh
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gf
{

struct OriginFit
{
    double slope = 0;
    double r2 = 0;            //!< uncentred
    double r2Centred = 0;
    double within10 = 0;      //!< fraction in [0, 1]
    double within20 = 0;
    double ciLow = 0, ciHigh = 0;   //!< bootstrap 95 % interval of slope (NaN until computed)
    std::size_t points = 0;

    //- Throws gf::Error with fewer than 2 finite pairs or all x zero
    static OriginFit fit(const std::vector<double>& x, const std::vector<double>& y);

    //- Share of pairs within `fraction` of y = slope x
    static double shareWithin(const std::vector<double>& x, const std::vector<double>& y,
                              double slope, double fraction);

    static void bootstrap(const std::vector<double>& x, const std::vector<double>& y,
                          OriginFit& fit, int resamples = 2000, std::uint64_t seed = 1);
};

} // namespace gf
