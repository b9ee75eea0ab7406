/*---------------------------------------------------------------------------*\
Description
    gf::SizeSearch (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/SizeSearch.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

void parabolaInterval(SizeFit& fit, double deltaChi2, double lower, double upper)
{
    auto points = fit.trace;
    std::sort(points.begin(), points.end(),
              [](const auto& p, const auto& q) { return p.second < q.second; });
    fit.lower = lower;
    fit.upper = upper;
    std::vector<std::pair<double, double>> best;
    for (const auto& p : points)
    {
        if (!std::isfinite(p.second)) continue;
        bool distinct = true;
        for (const auto& q : best) distinct &= std::abs(p.first - q.first) > 1e-12*(1.0 + std::abs(p.first));
        if (distinct) best.push_back(p);
        if (best.size() == 3) break;
    }
    if (best.size() < 3) return;
    const double xa = best[0].first, xb = best[1].first, xc = best[2].first;
    const double ya = best[0].second, yb = best[1].second, yc = best[2].second;
    const double curvature = 2.0*((yb - ya)/(xb - xa) - (yc - ya)/(xc - xa))/(xb - xc);
    if (curvature > 0.0)
    {
        const double halfWidth = std::sqrt(2.0*deltaChi2/curvature);
        fit.lower = std::max(lower, fit.size - halfWidth);
        fit.upper = std::min(upper, fit.size + halfWidth);
    }
}


SizeFit SizeSearch::minimise
(
    const std::function<double(double)>& chi2, double lower, double upper, double deltaChi2
) const
{
    if (!(upper > lower))
    {
        throw Error("size search needs lower < upper");
    }
    SizeFit fit;
    auto f = [&](double s)
    {
        const double value = chi2(s);
        fit.trace.emplace_back(s, value);
        ++fit.evaluations;
        return value;
    };
    const double ratio = 0.5*(std::sqrt(5.0) - 1.0);
    double a = lower, b = upper;
    double x1 = b - ratio*(b - a), x2 = a + ratio*(b - a);
    double f1 = f(x1), f2 = f(x2);
    while (fit.evaluations < evaluations_)
    {
        if (f1 <= f2)
        {
            b = x2; x2 = x1; f2 = f1;
            x1 = b - ratio*(b - a);
            f1 = f(x1);
        }
        else
        {
            a = x1; x1 = x2; f1 = f2;
            x2 = a + ratio*(b - a);
            f2 = f(x2);
        }
    }

    auto points = fit.trace;
    std::sort(points.begin(), points.end(),
              [](const auto& p, const auto& q) { return p.second < q.second; });
    fit.size = points.front().first;
    fit.chi2 = points.front().second;

    parabolaInterval(fit, deltaChi2, lower, upper);
    return fit;
}

} // namespace gf
