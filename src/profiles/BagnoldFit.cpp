#include "profiles/BagnoldFit.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

namespace
{

double shape(double h, double z)
{
    return std::pow(h, 1.5) - std::pow(std::max(h - z, 0.0), 1.5);
}

//- Best prefactor for depth h and its residual sum of squares
double residual(const std::vector<double>& z, const std::vector<double>& v, double h,
                double* prefactor)
{
    double sfv = 0, sff = 0;
    for (std::size_t i = 0; i < z.size(); ++i)
    {
        const double f = shape(h, z[i]);
        sfv += f*v[i];
        sff += f*f;
    }
    const double a = sff > 0 ? sfv/sff : 0.0;
    double ss = 0;
    for (std::size_t i = 0; i < z.size(); ++i)
    {
        const double r = v[i] - a*shape(h, z[i]);
        ss += r*r;
    }
    if (prefactor)
    {
        *prefactor = a;
    }
    return ss;
}

} // namespace


double BagnoldFit::velocity(double z) const
{
    return prefactor*shape(depth, std::clamp(z, 0.0, depth));
}


BagnoldFit BagnoldFit::fit(const std::vector<double>& zIn, const std::vector<double>& vIn)
{
    std::vector<double> z, v;
    for (std::size_t i = 0; i < std::min(zIn.size(), vIn.size()); ++i)
    {
        if (std::isfinite(zIn[i]) && std::isfinite(vIn[i]))
        {
            z.push_back(zIn[i]);
            v.push_back(vIn[i]);
        }
    }
    if (z.size() < 3)
    {
        throw Error("Bagnold fit needs at least 3 finite points, got " + std::to_string(z.size()));
    }
    const double zMax = *std::max_element(z.begin(), z.end());
    if (!(zMax > 0))
    {
        throw Error("Bagnold fit needs heights above the base");
    }

    constexpr int scanPoints = 200;
    double lo = zMax, hi = 4.0*zMax;
    double best = lo, bestSs = residual(z, v, lo, nullptr);
    for (int k = 1; k <= scanPoints; ++k)
    {
        const double h = lo + (hi - lo)*k/scanPoints;
        const double ss = residual(z, v, h, nullptr);
        if (ss < bestSs)
        {
            bestSs = ss;
            best = h;
        }
    }
    const double step = (hi - lo)/scanPoints;
    double a = std::max(lo, best - step), b = std::min(hi, best + step);
    const double ratio = 0.5*(std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 100 && b - a > 1e-12*zMax; ++it)
    {
        const double c = b - ratio*(b - a), d = a + ratio*(b - a);
        if (residual(z, v, c, nullptr) < residual(z, v, d, nullptr))
        {
            b = d;
        }
        else
        {
            a = c;
        }
    }
    BagnoldFit f;
    f.depth = 0.5*(a + b);
    const double ss = residual(z, v, f.depth, &f.prefactor);
    double mean = 0;
    for (double x : v)
    {
        mean += x/v.size();
    }
    double ssTot = 0;
    for (double x : v)
    {
        ssTot += (x - mean)*(x - mean);
    }
    f.r2 = ssTot > 0 ? 1.0 - ss/ssTot : NAN;
    f.points = z.size();
    return f;
}

} // namespace gf
