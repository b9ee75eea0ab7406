/*---------------------------------------------------------------------------*\
Description
    gf::SizeSearch: the 1-D calibration of an effect's size: golden-section
    search of the gap χ²(s) over [lower, upper], each evaluation a real model
    run (with the baseline re-tuned inside the objective). The interval is
    where a parabola through the three best evaluated points rises by
    `deltaChi2` (1 for a 68 % interval with known noise) above its minimum.

Usage
    gf::SizeFit fit = gf::SizeSearch(14).minimise(chi2, 0.0, 0.1, 1.0);
    // fit.size, fit.lower, fit.upper, fit.chi2, fit.evaluations
\*---------------------------------------------------------------------------*/
#pragma once

#include <functional>
#include <vector>

namespace gf
{

struct SizeFit
{
    double size = 0.0, lower = 0.0, upper = 0.0, chi2 = 0.0;
    int evaluations = 0;
    std::vector<std::pair<double, double>> trace;   //!< (size, χ²) evaluated
};

//- fit.lower/upper: where a parabola through the three best distinct finite points of
//  fit.trace rises by deltaChi2 above its minimum at fit.size, within [lower, upper]
//  (left at the bounds when the three points are not convex)
void parabolaInterval(SizeFit& fit, double deltaChi2, double lower, double upper);

//- For a model with sampling noise of its own, whose every trial carries noise: fit.lower/
//  upper from a parabola fitted by weighted least squares to the distinct finite trials
//  within regressionWindow × deltaChi2 of the best (at least 3), each weighted by the
//  variance its run's noise gives its χ² (share = m/(1 + m) of the gap's noise, `entries`
//  the fitted entries): where it rises by deltaChi2, widened by the 95 % spread of its
//  vertex, around both the vertex and fit.size (left at the bounds when not convex)
void regressionInterval(SizeFit& fit, double deltaChi2, double lower, double upper,
                        double share, double entries);
constexpr double regressionWindow = 25.0;

class SizeSearch
{
public:
    explicit SizeSearch(int evaluations = 14) : evaluations_(evaluations) {}

    //- `chi2` may return +inf where the model has no solution
    SizeFit minimise
    (
        const std::function<double(double)>& chi2, double lower, double upper, double deltaChi2
    ) const;

private:
    int evaluations_;
};

} // namespace gf
