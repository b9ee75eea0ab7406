/*---------------------------------------------------------------------------*\
Description
    gf::NormalisedMedianTest (see NormalisedMedianTest.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/NormalisedMedianTest.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace gf
{

namespace
{

//- Median of at most 24 values: insertion sort beats nth_element at this size
double median(double* begin, double* end)
{
    const std::ptrdiff_t n = end - begin;
    for (std::ptrdiff_t i = 1; i < n; ++i)
    {
        const double v = begin[i];
        std::ptrdiff_t j = i - 1;
        while (j >= 0 && begin[j] > v) { begin[j + 1] = begin[j]; --j; }
        begin[j + 1] = v;
    }
    return n % 2 == 1 ? begin[n / 2] : 0.5 * (begin[n / 2 - 1] + begin[n / 2]);
}

inline void sortPair(double& a, double& b)
{
    const double lo = std::min(a, b), hi = std::max(a, b);
    a = lo;
    b = hi;
}

//- Median of exactly 8 values (a full 3x3 neighbourhood, the common case):
//  Batcher's odd-even merge network, 19 branch-free compare-exchanges (on
//  random data the insertion sort above mispredicts a branch per element);
//  the same value as median()
double median8(double* v)
{
    sortPair(v[0], v[1]); sortPair(v[2], v[3]); sortPair(v[4], v[5]); sortPair(v[6], v[7]);
    sortPair(v[0], v[2]); sortPair(v[1], v[3]); sortPair(v[4], v[6]); sortPair(v[5], v[7]);
    sortPair(v[1], v[2]); sortPair(v[5], v[6]);
    sortPair(v[0], v[4]); sortPair(v[1], v[5]); sortPair(v[2], v[6]); sortPair(v[3], v[7]);
    sortPair(v[2], v[4]); sortPair(v[3], v[5]);
    sortPair(v[1], v[2]); sortPair(v[3], v[4]); sortPair(v[5], v[6]);
    return 0.5 * (v[3] + v[4]);
}

inline double medianOf(double* v, int n)
{
    return n == 8 ? median8(v) : median(v, v + n);
}

} // namespace

NormalisedMedianTest::NormalisedMedianTest(double threshold, double epsilon, int neighbourhood)
:
    threshold_(threshold), epsilon_(epsilon), radius_(neighbourhood / 2)
{
    if (neighbourhood != 3 && neighbourhood != 5)
    {
        throw Error
        (
            "normalised median neighbourhood " + std::to_string(neighbourhood)
          + " is not one of 3, 5"
        );
    }
    if (!(threshold > 0.0)) throw Error("normalised median threshold must be > 0");
    if (!(epsilon >= 0.0)) throw Error("normalised median epsilon must be >= 0");
}

double NormalisedMedianTest::residual(const VectorField& f, int i, int j) const
{
    double us[24], vs[24], du[24], dv[24];
    int n = 0;
    for (int b = j - radius_; b <= j + radius_; ++b)
    {
        if (b < 0 || b >= f.ny()) continue;
        for (int a = i - radius_; a <= i + radius_; ++a)
        {
            if (a < 0 || a >= f.nx() || (a == i && b == j)) continue;
            const std::size_t k = f.index(a, b);
            if (f.flag[k] != VectorFlag::valid) continue;
            us[n] = f.u[k];
            vs[n] = f.v[k];
            ++n;
        }
    }
    if (n < 3) return std::numeric_limits<double>::quiet_NaN();
    std::copy(us, us + n, du);
    std::copy(vs, vs + n, dv);
    const double um = medianOf(du, n);
    const double vm = medianOf(dv, n);
    for (int k = 0; k < n; ++k)
    {
        du[k] = std::abs(us[k] - um);
        dv[k] = std::abs(vs[k] - vm);
    }
    const double ru = medianOf(du, n);
    const double rv = medianOf(dv, n);
    const std::size_t k = f.index(i, j);
    const double nu = std::abs(f.u[k] - um) / (ru + epsilon_);
    const double nv = std::abs(f.v[k] - vm) / (rv + epsilon_);
    return std::sqrt(nu * nu + nv * nv);
}

std::size_t NormalisedMedianTest::apply(VectorField& f) const
{
    std::vector<char> reject(f.size(), 0);
    #pragma omp parallel for schedule(static)
    for (int j = 0; j < f.ny(); ++j)
    {
        for (int i = 0; i < f.nx(); ++i)
        {
            const std::size_t k = f.index(i, j);
            if (f.flag[k] != VectorFlag::valid) continue;
            const double r = residual(f, i, j);
            reject[k] = (r > threshold_);
        }
    }
    std::size_t n = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        if (reject[k]) { f.flag[k] = VectorFlag::rejected; ++n; }
    }
    return n;
}

} // namespace gf
