/*---------------------------------------------------------------------------*\
Description
    gf::CorrelationPeak (see CorrelationPeak.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/CorrelationPeak.hpp"

#include "piv/CpuFeatures.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>

#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GF_PEAK_AVX2 1
#endif

namespace gf
{

double CorrelationPeak::peakRatio() const
{
    const double first = value - minValue;
    const double second = secondValue - minValue;
    if (first <= 0.0) return 0.0;
    constexpr double maxRatio = 1e6;
    if (second <= first / maxRatio) return maxRatio;
    return first / second;
}

namespace
{

//- Highest and lowest of n floats (n > 0), four lanes at a time
inline void maxMin(const float* v, int n, float& high, float& low)
{
    int k = 0;
    high = v[0];
    low = v[0];
#ifdef __SSE2__
    if (n >= 4)
    {
        __m128 h = _mm_loadu_ps(v), l = h;
        for (k = 4; k + 4 <= n; k += 4)
        {
            const __m128 x = _mm_loadu_ps(v + k);
            h = _mm_max_ps(h, x);
            l = _mm_min_ps(l, x);
        }
        float hs[4], ls[4];
        _mm_storeu_ps(hs, h);
        _mm_storeu_ps(ls, l);
        high = std::max(std::max(hs[0], hs[1]), std::max(hs[2], hs[3]));
        low = std::min(std::min(ls[0], ls[1]), std::min(ls[2], ls[3]));
    }
#endif
    for (; k < n; ++k)
    {
        high = std::max(high, v[k]);
        low = std::min(low, v[k]);
    }
}

//- Highest of `start` and v[0..n): four lanes for long runs, plain for short
inline float maxFrom(float start, const float* v, int n)
{
    if (n >= 16)
    {
        float high, low;
        maxMin(v, n, high, low);
        return std::max(high, start);
    }
    float high = start;
    for (int k = 0; k < n; ++k) high = std::max(high, v[k]);
    return high;
}

//- The exclusion box about the first peak: rows [top, bottom), columns [left, right)
struct Box { int top, bottom, left, right; };

//- The first peak at the flat index bestIndex of a P x P plane, and its box
Box placePeak(CorrelationPeak& p, int bestIndex, int P, float best, float lowest, int r)
{
    p.ix = bestIndex % P;
    p.iy = bestIndex / P;
    p.value = best;
    p.minValue = lowest;
    p.onBorder = (p.ix == 0 || p.iy == 0 || p.ix == P - 1 || p.iy == P - 1);
    return {std::max(0, p.iy - r), std::min(P, p.iy + r + 1), std::max(0, p.ix - r), std::min(P, p.ix + r + 1)};
}

//- The search for a plane size known at compile time (the usual ones: the
//  short loops of small planes unroll), or 0 for any
template<int Size>
CorrelationPeak findPeak(const float* plane, int planeSize, int exclusionRadius)
{
    const int P = Size ? Size : planeSize;
    CorrelationPeak p;
    const int n = P * P;
    float best, lowest;
    maxMin(plane, n, best, lowest);
    // the first cell holding the highest value (as a scan with '>' finds it);
    // a plane with a NaN has no such cell: scan the plain way
    int bestIndex = -1;
    int k = 0;
#ifdef __SSE2__
    const __m128 target = _mm_set1_ps(best);
    for (; k + 4 <= n; k += 4)
    {
        const int hit = _mm_movemask_ps(_mm_cmpeq_ps(_mm_loadu_ps(plane + k), target));
        if (hit) { bestIndex = k + __builtin_ctz(static_cast<unsigned>(hit)); break; }
    }
#endif
    for (; bestIndex < 0 && k < n; ++k)
    {
        if (plane[k] == best) bestIndex = k;
    }
    if (bestIndex < 0)
    {
        best = -std::numeric_limits<float>::infinity();
        lowest = std::numeric_limits<float>::infinity();
        bestIndex = 0;
        for (int k = 0; k < n; ++k)
        {
            if (plane[k] > best) { best = plane[k]; bestIndex = k; }
            if (plane[k] < lowest) lowest = plane[k];
        }
    }
    const auto [top, bottom, left, right] = placePeak(p, bestIndex, P, best, lowest, exclusionRadius);
    // second peak: the rows above and below the exclusion band as two blocks,
    // the two sides of the band row by row
    float second = lowest;
    second = maxFrom(second, plane, top * P);
    second = maxFrom(second, plane + bottom * P, (P - bottom) * P);
    for (int y = top; y < bottom; ++y)
    {
        const float* row = plane + y * P;
        second = maxFrom(second, row, left);
        second = maxFrom(second, row + right, P - right);
    }
    p.secondValue = second;
    return p;
}

#ifdef GF_PEAK_AVX2
//- The highest (Max) or lowest of the eight lanes
template<bool Max>
__attribute__((target("avx2")))
float reduceLanes(__m256 v)
{
    auto pick = [](__m128 x, __m128 y) { return Max ? _mm_max_ps(x, y) : _mm_min_ps(x, y); };
    __m128 m = pick(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
    m = pick(m, _mm_movehl_ps(m, m));
    m = pick(m, _mm_shuffle_ps(m, m, 1));
    return _mm_cvtss_f32(m);
}

//- findPeak for P a multiple of 8, eight cells at a time: one pass for the
//  highest and lowest values, the first cell holding the highest, and one
//  pass for the second peak with the cells of the exclusion box replaced by
//  the lowest value. The same result as findPeak; false for a plane with a
//  NaN (no cell equals the highest), which findPeak then scans the plain way.
__attribute__((target("avx2")))
bool findPeakAvx2(const float* plane, int P, int exclusionRadius, CorrelationPeak& p)
{
    const int n = P * P;
    __m256 h = _mm256_loadu_ps(plane), l = h;
    for (int k = 8; k < n; k += 8)
    {
        const __m256 x = _mm256_loadu_ps(plane + k);
        h = _mm256_max_ps(h, x);
        l = _mm256_min_ps(l, x);
    }
    const float best = reduceLanes<true>(h), lowest = reduceLanes<false>(l);
    const __m256 target = _mm256_set1_ps(best);
    int bestIndex = -1;
    for (int k = 0; k < n; k += 8)
    {
        const int hit = _mm256_movemask_ps(_mm256_cmp_ps(_mm256_loadu_ps(plane + k), target, _CMP_EQ_OQ));
        if (hit) { bestIndex = k + __builtin_ctz(static_cast<unsigned>(hit)); break; }
    }
    if (bestIndex < 0) return false;
    const auto [top, bottom, left, right] = placePeak(p, bestIndex, P, best, lowest, exclusionRadius);
    const __m256 low = _mm256_set1_ps(lowest);
    __m256 s = low;
    for (int k = 0; k < top * P; k += 8) s = _mm256_max_ps(s, _mm256_loadu_ps(plane + k));
    for (int k = bottom * P; k < n; k += 8) s = _mm256_max_ps(s, _mm256_loadu_ps(plane + k));
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    for (int x0 = 0; x0 < P; x0 += 8)
    {
        const __m256i column = _mm256_add_epi32(_mm256_set1_epi32(x0), lane);
        // inside the box: left <= column < right
        const __m256 inside = _mm256_castsi256_ps(_mm256_andnot_si256
        (
            _mm256_cmpgt_epi32(_mm256_set1_epi32(left), column),
            _mm256_cmpgt_epi32(_mm256_set1_epi32(right), column)
        ));
        for (int y = top; y < bottom; ++y)
        {
            s = _mm256_max_ps(s, _mm256_blendv_ps(_mm256_loadu_ps(plane + y * P + x0), low, inside));
        }
    }
    p.secondValue = reduceLanes<true>(s);
    return true;
}

#endif

} // namespace

CorrelationPeak CorrelationPeak::find(const float* plane, int P, int exclusionRadius)
{
#ifdef GF_PEAK_AVX2
    if (P % 8 == 0 && haveAvx2())
    {
        CorrelationPeak p;
        if (findPeakAvx2(plane, P, exclusionRadius, p)) return p;
    }
#endif
    switch (P)
    {
        case 8: return findPeak<8>(plane, P, exclusionRadius);
        case 16: return findPeak<16>(plane, P, exclusionRadius);
        case 32: return findPeak<32>(plane, P, exclusionRadius);
        case 64: return findPeak<64>(plane, P, exclusionRadius);
        default: return findPeak<0>(plane, P, exclusionRadius);
    }
}

} // namespace gf
