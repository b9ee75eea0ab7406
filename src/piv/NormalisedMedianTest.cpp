/*---------------------------------------------------------------------------*\
Description
    gf::NormalisedMedianTest (see NormalisedMedianTest.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/NormalisedMedianTest.hpp"

#include "caseDict/Error.hpp"
#include "piv/CpuFeatures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GF_MEDIAN_AVX2 1
#endif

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
constexpr int network8[19][2] =
{
    {0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {1, 2}, {5, 6},
    {0, 4}, {1, 5}, {2, 6}, {3, 7}, {2, 4}, {3, 5}, {1, 2}, {3, 4}, {5, 6}
};

double median8(double* v)
{
#pragma GCC unroll 19
    for (const auto& p : network8) sortPair(v[p[0]], v[p[1]]);
    return 0.5 * (v[3] + v[4]);
}

inline double medianOf(double* v, int n)
{
    return n == 8 ? median8(v) : median(v, v + n);
}

#ifdef GF_MEDIAN_AVX2
__attribute__((target("avx2"))) inline void sortPair(__m256d& a, __m256d& b)
{
    const __m256d lo = _mm256_min_pd(a, b);
    b = _mm256_max_pd(a, b);
    a = lo;
}

//- median8 for four vectors at once (the same network, so the same values)
__attribute__((target("avx2"))) inline __m256d median8(__m256d* v)
{
#pragma GCC unroll 19
    for (const auto& p : network8) sortPair(v[p[0]], v[p[1]]);
    return _mm256_mul_pd(_mm256_set1_pd(0.5), _mm256_add_pd(v[3], v[4]));
}

//- |w(centre) - median| / (median residual + epsilon) of one component for
//  four vectors, from their eight neighbours' values
__attribute__((target("avx2"))) inline
__m256d normalised4(const double* w, std::size_t centre, const __m256d* values, double epsilon)
{
    const __m256d sign = _mm256_set1_pd(-0.0);
    __m256d d[8];
    for (int n = 0; n < 8; ++n) d[n] = values[n];
    const __m256d m = median8(d);
    for (int n = 0; n < 8; ++n) d[n] = _mm256_andnot_pd(sign, _mm256_sub_pd(values[n], m));
    const __m256d r = median8(d);
    const __m256d c = _mm256_andnot_pd(sign, _mm256_sub_pd(_mm256_loadu_pd(w + centre), m));
    return _mm256_div_pd(c, _mm256_add_pd(r, _mm256_set1_pd(epsilon)));
}

//- The residuals of the four vectors (i .. i+3, j) of a 3x3 test whose
//  neighbourhoods are all valid: each neighbour offset is one load of four
//  consecutive values. The same operations as residual(), so the same values.
__attribute__((target("avx2")))
void residuals4(const double* u, const double* v, std::size_t centre, std::size_t nx, double epsilon, double* out)
{
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(nx);
    const std::ptrdiff_t offsets[8] = {-row - 1, -row, -row + 1, -1, 1, row - 1, row, row + 1};
    __m256d us[8], vs[8];
    for (int n = 0; n < 8; ++n)
    {
        us[n] = _mm256_loadu_pd(u + centre + offsets[n]);
        vs[n] = _mm256_loadu_pd(v + centre + offsets[n]);
    }
    const __m256d nu = normalised4(u, centre, us, epsilon);
    const __m256d nv = normalised4(v, centre, vs, epsilon);
    _mm256_storeu_pd(out, _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(nu, nu), _mm256_mul_pd(nv, nv))));
}

#endif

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
#ifdef GF_MEDIAN_AVX2
    const bool fourAtOnce = radius_ == 1 && haveAvx2();
#endif
    #pragma omp parallel for schedule(static)
    for (int j = 0; j < f.ny(); ++j)
    {
        int i = 0;
#ifdef GF_MEDIAN_AVX2
        // inside the field, four vectors at a time where their 3 x 6 block is all valid
        if (fourAtOnce && j > 0 && j + 1 < f.ny())
        {
            for (i = 1; i + 4 < f.nx(); i += 4)
            {
                bool allValid = true;
                for (int b = j - 1; b <= j + 1 && allValid; ++b)
                {
                    for (int a = i - 1; a <= i + 4; ++a)
                    {
                        if (f.flag[f.index(a, b)] != VectorFlag::valid) { allValid = false; break; }
                    }
                }
                double r[4];
                if (allValid)
                {
                    residuals4(f.u.data(), f.v.data(), f.index(i, j), f.nx(), epsilon_, r);
                }
                for (int c = 0; c < 4; ++c)
                {
                    const std::size_t k = f.index(i + c, j);
                    if (f.flag[k] != VectorFlag::valid) continue;
                    reject[k] = ((allValid ? r[c] : residual(f, i + c, j)) > threshold_);
                }
            }
            // the first column, then the rest of the row, one by one
            const std::size_t k = f.index(0, j);
            if (f.flag[k] == VectorFlag::valid) reject[k] = (residual(f, 0, j) > threshold_);
        }
#endif
        for (; i < f.nx(); ++i)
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
