/*---------------------------------------------------------------------------*\
Description
    gf::ImageDeformer (see ImageDeformer.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/ImageDeformer.hpp"

#include "caseDict/Error.hpp"
#include "piv/CpuFeatures.hpp"
#include "piv/DisplacementPredictor.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GF_SPLINE_AVX2 1
#endif

namespace gf
{

namespace
{

inline float bilinear(const PivImage& in, float x, float y)
{
    const int w = in.width(), h = in.height();
    x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
    int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    x0 = std::min(x0, w - 2 < 0 ? 0 : w - 2);
    y0 = std::min(y0, h - 2 < 0 ? 0 : h - 2);
    const float fx = x - x0, fy = y - y0;
    const float* r0 = in.row(y0) + x0;
    const float* r1 = in.row(std::min(y0 + 1, h - 1)) + x0;
    const int dx = (w > 1) ? 1 : 0;
    const float top = r0[0] + fx * (r0[dx] - r0[0]);
    const float bottom = r1[0] + fx * (r1[dx] - r1[0]);
    return top + fy * (bottom - top);
}

inline void cubicWeights(float t, float w[4])
{
    constexpr float a = -0.5f;   // Keys 1981
    const float t2 = t * t, t3 = t2 * t;
    w[0] = a * (t3 - 2 * t2 + t);
    w[1] = (a + 2) * t3 - (a + 3) * t2 + 1;
    w[2] = -(a + 2) * t3 + (2 * a + 3) * t2 - a * t;
    w[3] = -a * (t3 - t2);
}

//- Cubic B-spline coefficients of an image (Unser 1999: pole sqrt(3) - 2,
//  mirror boundaries), so that the spline interpolates the pixels exactly.
//  Rows are filtered one by one; columns all at once, row after row, so
//  that memory is read in order.
PivImage splineCoefficients(const PivImage& in)
{
    const double z = std::sqrt(3.0) - 2.0;
    const double lambda = (1.0 - z) * (1.0 - 1.0 / z);
    const int w = in.width(), h = in.height();
    PivImage c(w, h);
    // rows: eight at a time, transposed into a buffer so that the recursion
    // along the row runs over eight independent lanes (the same operations per
    // element as one row at a time, so the same values, without waiting on
    // each multiply-add of the recursion in turn)
    constexpr int lanes = 8;
    #pragma omp parallel
    {
        std::vector<double> buffer(static_cast<std::size_t>(w) * lanes);
        #pragma omp for schedule(static)
        for (int y0 = 0; y0 < h; y0 += lanes)
        {
            const int ny = std::min(lanes, h - y0);
            auto at = [&](int k, int i) -> double& { return buffer[static_cast<std::size_t>(k) * lanes + i]; };
            for (int i = 0; i < lanes; ++i)
            {
                const float* src = in.row(y0 + std::min(i, ny - 1));
                for (int k = 0; k < w; ++k) at(k, i) = src[k] * lambda;
            }
            if (w > 1)
            {
                const int horizon = std::min(w, 30);
                double zk = z;
                for (int k = 1; k < horizon; ++k)
                {
                    for (int i = 0; i < lanes; ++i) at(0, i) += zk * at(k, i);
                    zk *= z;
                }
                for (int k = 1; k < w; ++k)
                    for (int i = 0; i < lanes; ++i) at(k, i) += z * at(k - 1, i);
                for (int i = 0; i < lanes; ++i)
                    at(w - 1, i) = (z / (z * z - 1.0)) * (at(w - 1, i) + z * at(w - 2, i));
                for (int k = w - 2; k >= 0; --k)
                    for (int i = 0; i < lanes; ++i) at(k, i) = z * (at(k + 1, i) - at(k, i));
            }
            for (int i = 0; i < ny; ++i)
            {
                float* dst = c.row(y0 + i);
                for (int k = 0; k < w; ++k) dst[k] = static_cast<float>(at(k, i));
            }
        }
    }
    if (h < 2) return c;
    // columns: the same recursions with whole rows as the running state, in
    // column strips so that each thread owns its columns
    #pragma omp parallel
    {
        std::vector<double> buffer(static_cast<std::size_t>(h) * 64);
        #pragma omp for schedule(static)
        for (int x0 = 0; x0 < w; x0 += 64)
        {
            const int nx = std::min(64, w - x0);
            auto at = [&](int y, int i) -> double& { return buffer[static_cast<std::size_t>(y) * 64 + i]; };
            for (int y = 0; y < h; ++y)
            {
                const float* r = c.row(y) + x0;
                for (int i = 0; i < nx; ++i) at(y, i) = r[i] * lambda;
            }
            const int horizon = std::min(h, 30);
            double zk = z;
            for (int k = 1; k < horizon; ++k)
            {
                for (int i = 0; i < nx; ++i) at(0, i) += zk * at(k, i);
                zk *= z;
            }
            for (int y = 1; y < h; ++y)
                for (int i = 0; i < nx; ++i) at(y, i) += z * at(y - 1, i);
            for (int i = 0; i < nx; ++i)
                at(h - 1, i) = (z / (z * z - 1.0)) * (at(h - 1, i) + z * at(h - 2, i));
            for (int y = h - 2; y >= 0; --y)
                for (int i = 0; i < nx; ++i) at(y, i) = z * (at(y + 1, i) - at(y, i));
            for (int y = 0; y < h; ++y)
            {
                float* r = c.row(y) + x0;
                for (int i = 0; i < nx; ++i) r[i] = static_cast<float>(at(y, i));
            }
        }
    }
    return c;
}

inline void splineWeights(float t, float w[4])
{
    constexpr float sixth = 1.0f / 6.0f;
    const float t2 = t * t, t3 = t2 * t, u = 1.0f - t;
    w[0] = u * u * u * sixth;
    w[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) * sixth;
    w[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) * sixth;
    w[3] = t3 * sixth;
}

inline int mirror(int k, int n)
{
    if (n == 1) return 0;
    while (k < 0 || k >= n)
    {
        if (k < 0) k = -k;
        if (k >= n) k = 2 * n - 2 - k;
    }
    return k;
}

//- Evaluate the spline of coefficients `c` at (x, y)
inline float spline(const PivImage& c, float x, float y)
{
    const int w = c.width(), h = c.height();
    x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
    const int x0 = std::min(static_cast<int>(x), w - 1);
    const int y0 = std::min(static_cast<int>(y), h - 1);
    float wx[4], wy[4];
    splineWeights(x - x0, wx);
    splineWeights(y - y0, wy);
    if (x0 >= 1 && y0 >= 1 && x0 + 2 < w && y0 + 2 < h)
    {
        const float* r = c.row(y0 - 1) + (x0 - 1);
        float sum = 0.0f;
        for (int m = 0; m < 4; ++m, r += w)
        {
            sum += wy[m] * (wx[0] * r[0] + wx[1] * r[1] + wx[2] * r[2] + wx[3] * r[3]);
        }
        return sum;
    }
    int xs[4];
    for (int k = 0; k < 4; ++k) xs[k] = mirror(x0 - 1 + k, w);
    float sum = 0.0f;
    for (int m = 0; m < 4; ++m)
    {
        const float* r = c.row(mirror(y0 - 1 + m, h));
        sum += wy[m] * (wx[0] * r[xs[0]] + wx[1] * r[xs[1]] + wx[2] * r[xs[2]] + wx[3] * r[xs[3]]);
    }
    return sum;
}

#ifdef GF_SPLINE_AVX2
//- The four cubic B-spline weights of the fractions t (as spline() computes them)
__attribute__((target("avx2")))
void splineWeightsAvx2(__m256 t, __m256 wt[4])
{
    const __m256 sixth = _mm256_set1_ps(1.0f / 6.0f);
    const __m256 one = _mm256_set1_ps(1.0f), three = _mm256_set1_ps(3.0f);
    const __m256 four = _mm256_set1_ps(4.0f), six = _mm256_set1_ps(6.0f);
    const __m256 minusThree = _mm256_set1_ps(-3.0f);
    const __m256 t2 = _mm256_mul_ps(t, t), t3 = _mm256_mul_ps(t2, t), u = _mm256_sub_ps(one, t);
    wt[0] = _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(u, u), u), sixth);
    wt[1] = _mm256_mul_ps(_mm256_add_ps(_mm256_sub_ps(_mm256_mul_ps(three, t3), _mm256_mul_ps(six, t2)), four), sixth);
    wt[2] = _mm256_mul_ps
    (
        _mm256_add_ps
        (
            _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(minusThree, t3), _mm256_mul_ps(three, t2)), _mm256_mul_ps(three, t)),
            one
        ),
        sixth
    );
    wt[3] = _mm256_mul_ps(t3, sixth);
}

//- Eight samples (sx, sy) whose cells (ix, iy) are x + lane + d and e with d
//  and e each taking at most two neighbouring values over the run: the four
//  weights of each lane placed on five taps (a zero before or after), so that
//  every lane reads the same five columns and rows. Adding the zero-weighted
//  taps changes no float: the same values as spline(). False when the run is
//  more staggered or too close to the image edge.
__attribute__((target("avx2")))
bool splineRunAvx2Staggered
(
    const PivImage& c, int x, __m256 sx, __m256 sy, __m256i ix, __m256i iy, float* out
)
{
    const int w = c.width(), h = c.height();
    const __m256i lane = _mm256_set_epi32(7, 6, 5, 4, 3, 2, 1, 0);
    alignas(32) int dx[8], ys[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(dx), _mm256_sub_epi32(ix, _mm256_add_epi32(_mm256_set1_epi32(x), lane)));
    _mm256_store_si256(reinterpret_cast<__m256i*>(ys), iy);
    int dMin = dx[0], dMax = dx[0], yMin = ys[0], yMax = ys[0];
    for (int k = 1; k < 8; ++k)
    {
        dMin = std::min(dMin, dx[k]);
        dMax = std::max(dMax, dx[k]);
        yMin = std::min(yMin, ys[k]);
        yMax = std::max(yMax, ys[k]);
    }
    const int col = x + dMin - 1;   // first of the five columns of lane 0
    if (dMax - dMin > 1 || yMax - yMin > 1 || col < 0 || col + 11 >= w || yMin < 1 || yMin + 3 >= h)
    {
        return false;
    }
    __m256 wx[4], wy[4];
    splineWeightsAvx2(_mm256_sub_ps(sx, _mm256_cvtepi32_ps(ix)), wx);
    splineWeightsAvx2(_mm256_sub_ps(sy, _mm256_cvtepi32_ps(iy)), wy);
    const __m256 zero = _mm256_setzero_ps();
    // lanes one cell further on: their weights one tap later
    const __m256 laterX = _mm256_castsi256_ps(_mm256_cmpgt_epi32(ix, _mm256_add_epi32(_mm256_set1_epi32(x + dMin), lane)));
    const __m256 laterY = _mm256_castsi256_ps(_mm256_cmpgt_epi32(iy, _mm256_set1_epi32(yMin)));
    __m256 wx5[5], wy5[5];
    for (int k = 0; k < 5; ++k)
    {
        wx5[k] = _mm256_blendv_ps(k < 4 ? wx[k] : zero, k > 0 ? wx[k - 1] : zero, laterX);
        wy5[k] = _mm256_blendv_ps(k < 4 ? wy[k] : zero, k > 0 ? wy[k - 1] : zero, laterY);
    }
    const float* r = c.row(yMin - 1) + col;
    __m256 sum = zero;
    for (int m = 0; m < 5; ++m, r += w)
    {
        __m256 row = _mm256_mul_ps(wx5[0], _mm256_loadu_ps(r));
        for (int k = 1; k < 5; ++k) row = _mm256_add_ps(row, _mm256_mul_ps(wx5[k], _mm256_loadu_ps(r + k)));
        sum = _mm256_add_ps(sum, _mm256_mul_ps(wy5[m], row));
    }
    _mm256_storeu_ps(out, sum);
    return true;
}

//- splineRow's four-pixel runs (below) eight pixels at a time, for processors
//  with AVX2 (selected at run time). AVX2 without FMA: the same operations in
//  the same order as spline(), so the same floats. Returns the first pixel not
//  done (the rest of the row goes to the four-pixel and scalar loops).
__attribute__((target("avx2")))
int splineRowAvx2
(
    const PivImage& c, int y, const float* du, const float* dv, float f, float* out
)
{
    const int w = c.width(), h = c.height();
    int x = 0;
    const __m256 zero = _mm256_setzero_ps();
    const __m256 xMax = _mm256_set1_ps(static_cast<float>(w - 1));
    const __m256 yMax = _mm256_set1_ps(static_cast<float>(h - 1));
    const __m256 vf = _mm256_set1_ps(f);
    const __m256 vy = _mm256_set1_ps(static_cast<float>(y));
    const __m256i lane = _mm256_set_epi32(7, 6, 5, 4, 3, 2, 1, 0);
    for (; x + 8 <= w; x += 8)
    {
        const __m256 xs = _mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), lane));
        __m256 sx = _mm256_add_ps(xs, _mm256_mul_ps(vf, _mm256_loadu_ps(du + x)));
        __m256 sy = _mm256_add_ps(vy, _mm256_mul_ps(vf, _mm256_loadu_ps(dv + x)));
        sx = _mm256_min_ps(_mm256_max_ps(sx, zero), xMax);
        sy = _mm256_min_ps(_mm256_max_ps(sy, zero), yMax);
        const __m256i ix = _mm256_cvttps_epi32(sx), iy = _mm256_cvttps_epi32(sy);
        const int x0 = _mm_cvtsi128_si32(_mm256_castsi256_si128(ix));
        const int y0 = _mm_cvtsi128_si32(_mm256_castsi256_si128(iy));
        const __m256i sameRun = _mm256_and_si256
        (
            _mm256_cmpeq_epi32(ix, _mm256_add_epi32(_mm256_set1_epi32(x0), lane)),
            _mm256_cmpeq_epi32(iy, _mm256_set1_epi32(y0))
        );
        if (_mm256_movemask_epi8(sameRun) != -1 || x0 < 1 || y0 < 1 || x0 + 9 >= w || y0 + 2 >= h)
        {
            // a displacement near a whole pixel (a still bed, v ~ 0) puts the
            // run's samples in two neighbouring cells: five taps per direction
            if (!splineRunAvx2Staggered(c, x, sx, sy, ix, iy, out + x))
            {
                for (int k = 0; k < 8; ++k) out[x + k] = spline(c, x + k + f * du[x + k], y + f * dv[x + k]);
            }
            continue;
        }
        __m256 wx[4], wy[4];
        splineWeightsAvx2(_mm256_sub_ps(sx, _mm256_cvtepi32_ps(ix)), wx);
        splineWeightsAvx2(_mm256_sub_ps(sy, _mm256_cvtepi32_ps(iy)), wy);
        const float* r = c.row(y0 - 1) + (x0 - 1);
        __m256 sum = zero;
        for (int m = 0; m < 4; ++m, r += w)
        {
            const __m256 row = _mm256_add_ps
            (
                _mm256_add_ps
                (
                    _mm256_add_ps(_mm256_mul_ps(wx[0], _mm256_loadu_ps(r)), _mm256_mul_ps(wx[1], _mm256_loadu_ps(r + 1))),
                    _mm256_mul_ps(wx[2], _mm256_loadu_ps(r + 2))
                ),
                _mm256_mul_ps(wx[3], _mm256_loadu_ps(r + 3))
            );
            sum = _mm256_add_ps(sum, _mm256_mul_ps(wy[m], row));
        }
        _mm256_storeu_ps(out + x, sum);
    }
    return x;
}

#endif

//- A row of spline samples: out[x] = spline(c, x + f du[x], y + f dv[x]).
//  Four pixels at a time where their 4x4 neighbourhoods are the same rows and
//  consecutive columns (the predictor is smooth, so that is almost everywhere;
//  elsewhere and at the image border the scalar spline()): each tap is then
//  one unaligned 4-float load. Same operations in the same order as spline(),
//  so the same floats.
void splineRow
(
    const PivImage& c, int y, const float* du, const float* dv, float f, float* out
)
{
    const int w = c.width(), h = c.height();
    int x = 0;
#ifdef GF_SPLINE_AVX2
    if (haveAvx2()) x = splineRowAvx2(c, y, du, dv, f, out);
#endif
#ifdef __SSE2__
    const __m128 zero = _mm_setzero_ps();
    const __m128 xMax = _mm_set1_ps(static_cast<float>(w - 1));
    const __m128 yMax = _mm_set1_ps(static_cast<float>(h - 1));
    const __m128 vf = _mm_set1_ps(f);
    const __m128 vy = _mm_set1_ps(static_cast<float>(y));
    const __m128 sixth = _mm_set1_ps(1.0f / 6.0f);
    const __m128 one = _mm_set1_ps(1.0f), three = _mm_set1_ps(3.0f);
    const __m128 four = _mm_set1_ps(4.0f), six = _mm_set1_ps(6.0f);
    const __m128i lane = _mm_set_epi32(3, 2, 1, 0);
    // weights of splineWeights(), four pixels at once
    auto weights = [&](__m128 t, __m128 wt[4])
    {
        const __m128 t2 = _mm_mul_ps(t, t), t3 = _mm_mul_ps(t2, t), u = _mm_sub_ps(one, t);
        wt[0] = _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(u, u), u), sixth);
        wt[1] = _mm_mul_ps(_mm_add_ps(_mm_sub_ps(_mm_mul_ps(three, t3), _mm_mul_ps(six, t2)), four), sixth);
        wt[2] = _mm_mul_ps
        (
            _mm_add_ps
            (
                _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(-3.0f), t3), _mm_mul_ps(three, t2)), _mm_mul_ps(three, t)),
                one
            ),
            sixth
        );
        wt[3] = _mm_mul_ps(t3, sixth);
    };
    for (; x + 4 <= w; x += 4)
    {
        const __m128 xs = _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(x), lane));
        __m128 sx = _mm_add_ps(xs, _mm_mul_ps(vf, _mm_loadu_ps(du + x)));
        __m128 sy = _mm_add_ps(vy, _mm_mul_ps(vf, _mm_loadu_ps(dv + x)));
        sx = _mm_min_ps(_mm_max_ps(sx, zero), xMax);
        sy = _mm_min_ps(_mm_max_ps(sy, zero), yMax);
        const __m128i ix = _mm_cvttps_epi32(sx), iy = _mm_cvttps_epi32(sy);
        const int x0 = _mm_cvtsi128_si32(ix), y0 = _mm_cvtsi128_si32(iy);
        const __m128i sameRun = _mm_and_si128
        (
            _mm_cmpeq_epi32(ix, _mm_add_epi32(_mm_set1_epi32(x0), lane)),
            _mm_cmpeq_epi32(iy, _mm_set1_epi32(y0))
        );
        if (_mm_movemask_epi8(sameRun) != 0xFFFF || x0 < 1 || y0 < 1 || x0 + 5 >= w || y0 + 2 >= h)
        {
            for (int k = 0; k < 4; ++k) out[x + k] = spline(c, x + k + f * du[x + k], y + f * dv[x + k]);
            continue;
        }
        __m128 wx[4], wy[4];
        weights(_mm_sub_ps(sx, _mm_cvtepi32_ps(ix)), wx);
        weights(_mm_sub_ps(sy, _mm_cvtepi32_ps(iy)), wy);
        const float* r = c.row(y0 - 1) + (x0 - 1);
        __m128 sum = zero;
        for (int m = 0; m < 4; ++m, r += w)
        {
            const __m128 row = _mm_add_ps
            (
                _mm_add_ps
                (
                    _mm_add_ps(_mm_mul_ps(wx[0], _mm_loadu_ps(r)), _mm_mul_ps(wx[1], _mm_loadu_ps(r + 1))),
                    _mm_mul_ps(wx[2], _mm_loadu_ps(r + 2))
                ),
                _mm_mul_ps(wx[3], _mm_loadu_ps(r + 3))
            );
            sum = _mm_add_ps(sum, _mm_mul_ps(wy[m], row));
        }
        _mm_storeu_ps(out + x, sum);
    }
#endif
    for (; x < w; ++x) out[x] = spline(c, x + f * du[x], y + f * dv[x]);
}

inline float bicubic(const PivImage& in, float x, float y)
{
    const int w = in.width(), h = in.height();
    x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
    const int x0 = std::min(static_cast<int>(x), w - 1);
    const int y0 = std::min(static_cast<int>(y), h - 1);
    float wx[4], wy[4];
    cubicWeights(x - x0, wx);
    cubicWeights(y - y0, wy);
    int xs[4];
    for (int k = 0; k < 4; ++k) xs[k] = std::clamp(x0 - 1 + k, 0, w - 1);
    float sum = 0.0f;
    for (int m = 0; m < 4; ++m)
    {
        const float* r = in.row(std::clamp(y0 - 1 + m, 0, h - 1));
        sum += wy[m] * (wx[0] * r[xs[0]] + wx[1] * r[xs[1]] + wx[2] * r[xs[2]] + wx[3] * r[xs[3]]);
    }
    return sum;
}

} // namespace

float ImageDeformer::sample(const PivImage& in, double x, double y) const
{
    return samplePrepared(prepare(in), x, y);
}

float ImageDeformer::samplePrepared(const PivImage& prepared, double x, double y) const
{
    const float fx = static_cast<float>(x), fy = static_cast<float>(y);
    switch (method_)
    {
        case Interpolation::bicubic: return bicubic(prepared, fx, fy);
        case Interpolation::spline: return spline(prepared, fx, fy);
        default: return bilinear(prepared, fx, fy);
    }
}

PivImage ImageDeformer::prepare(const PivImage& in) const
{
    return method_ == Interpolation::spline ? splineCoefficients(in) : in;
}

PivImage ImageDeformer::deform
(
    const PivImage& in, const PivImage& du, const PivImage& dv, double fraction
) const
{
    return deformPrepared(prepare(in), du, dv, fraction);
}

PivImage ImageDeformer::deformPrepared
(
    const PivImage& source, const PivImage& du, const PivImage& dv, double fraction
) const
{
    PivImage out(source.width(), source.height());
    #pragma omp parallel for schedule(static)
    for (int y = 0; y < source.height(); ++y)
    {
        resampleRow(source, y, du.row(y), dv.row(y), fraction, out.row(y));
    }
    return out;
}

void ImageDeformer::deformPrepared
(
    const PivImage& source, const DisplacementPredictor& predictor, double fraction, PivImage& out
) const
{
    const int w = source.width(), h = source.height();
    if (out.width() != w || out.height() != h) out = PivImage(w, h);
    predictor.forEachPixelRow(w, h, [&](int y, const float* du, const float* dv)
    {
        resampleRow(source, y, du, dv, fraction, out.row(y));
    });
}

void ImageDeformer::resampleRow
(
    const PivImage& source, int y, const float* du, const float* dv, double fraction, float* out
) const
{
    const int w = source.width();
    const float f = static_cast<float>(fraction);
    if (method_ == Interpolation::spline)
    {
        splineRow(source, y, du, dv, f, out);
        return;
    }
    auto resample = [&](auto kernel)
    {
        for (int x = 0; x < w; ++x) out[x] = kernel(source, x + f * du[x], y + f * dv[x]);
    };
    switch (method_)
    {
        case Interpolation::spline:
            resample([](const PivImage& c, float x, float y) { return spline(c, x, y); });
            break;
        case Interpolation::bicubic:
            resample([](const PivImage& c, float x, float y) { return bicubic(c, x, y); });
            break;
        case Interpolation::bilinear:
            resample([](const PivImage& c, float x, float y) { return bilinear(c, x, y); });
            break;
    }
}

ImageDeformer::Interpolation ImageDeformer::interpolationFromName(const std::string& name)
{
    if (name == "bilinear") return Interpolation::bilinear;
    if (name == "bicubic") return Interpolation::bicubic;
    if (name == "spline") return Interpolation::spline;
    throw Error
    (
        "unknown deformation interpolation '" + name + "'; valid: bicubic bilinear spline"
    );
}

std::vector<std::string> ImageDeformer::interpolationNames()
{
    return {"bicubic", "bilinear", "spline"};
}

} // namespace gf
