/*---------------------------------------------------------------------------*\
Description
    gf::SizeSearch (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/SizeSearch.hpp"

#include "caseDict/Error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace gf
{

namespace
{
//- The finite trials of `trace` with χ² at most `ceiling`, one per size, best first
std::vector<std::pair<double, double>> distinctTrials
(
    const std::vector<std::pair<double, double>>& trace, double ceiling = HUGE_VAL
)
{
    auto points = trace;
    std::sort(points.begin(), points.end(),
              [](const auto& p, const auto& q) { return p.second < q.second; });
    std::vector<std::pair<double, double>> kept;
    for (const auto& p : points)
    {
        if (!std::isfinite(p.second) || p.second > ceiling) continue;
        bool distinct = true;
        for (const auto& q : kept) distinct &= std::abs(p.first - q.first) > 1e-12*(1.0 + std::abs(p.first));
        if (distinct) kept.push_back(p);
    }
    return kept;
}
} // namespace


void parabolaInterval(SizeFit& fit, double deltaChi2, double lower, double upper)
{
    fit.lower = lower;
    fit.upper = upper;
    const std::vector<std::pair<double, double>> best = distinctTrials(fit.trace);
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


void regressionInterval
(
    SizeFit& fit, double deltaChi2, double lower, double upper, double share, double entries
)
{
    // a weighted least-squares parabola through the trials within regressionWindow ×
    // deltaChi2 of the best (sizes scaled about it). A trial's χ² carries its own run's
    // noise ε (whitened, share = m/(1 + m) per entry): the cross term 2 rᵀε has variance
    // 4 share χ², and |ε|² adds 2 n share². The half-width where the parabola rises by
    // deltaChi2 is combined with the spread of its vertex (the delta method), the
    // variances raised to the trials' own scatter where that is larger
    fit.lower = lower;
    fit.upper = upper;
    const std::vector<std::pair<double, double>> finite = distinctTrials(fit.trace);
    if (finite.empty()) return;
    const std::vector<std::pair<double, double>> points =
        distinctTrials(fit.trace, finite.front().second + regressionWindow*deltaChi2);
    double spread = 0.0;
    for (const auto& p : points) spread = std::max(spread, std::abs(p.first - fit.size));
    const Eigen::Index k = Eigen::Index(points.size());
    if (k < 3 || spread <= 0.0) return;
    Eigen::MatrixXd X(k, 3);
    Eigen::VectorXd y(k), w(k);
    for (Eigen::Index i = 0; i < k; ++i)
    {
        const double u = (points[std::size_t(i)].first - fit.size)/spread;
        X.row(i) << 1.0, u, u*u;
        y(i) = points[std::size_t(i)].second;
        w(i) = 1.0/(4.0*share*std::max(y(i), 0.0) + 2.0*entries*share*share + 1e-300);
    }
    const Eigen::Matrix3d XtWX = X.transpose()*w.asDiagonal()*X;
    const Eigen::Vector3d c = XtWX.ldlt().solve(X.transpose()*w.asDiagonal()*y);
    if (!(c(2) > 0.0)) return;
    const double scatter = k > 5 ? (y - X*c).cwiseAbs2().dot(w)/double(k - 3) : 1.0;
    const Eigen::Matrix3d cov = std::max(1.0, scatter)*XtWX.inverse();
    const double vertex = -c(1)/(2.0*c(2));
    const Eigen::Vector2d g(-1.0/(2.0*c(2)), c(1)/(2.0*c(2)*c(2)));
    const double vertexVariance = g.dot(cov.bottomRightCorner<2, 2>()*g);
    const double rise = std::sqrt(deltaChi2/c(2));
    const double half = spread*std::sqrt(rise*rise + 3.84*vertexVariance);
    const double centre = fit.size + spread*std::clamp(vertex, -1.0, 1.0);
    fit.lower = std::max(lower, std::min(centre, fit.size) - half);
    fit.upper = std::min(upper, std::max(centre, fit.size) + half);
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
