/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation AVX2 kernels (see FftAvx2Kernels.hpp). The helpers are
    always inlined into the two kernels, so that their vectors stay in
    registers.
\*---------------------------------------------------------------------------*/
#include "piv/FftAvx2Kernels.hpp"

#ifdef GF_FFT_AVX2_KERNELS

#include "piv/FftPairCorrelation.hpp"

#include <immintrin.h>

#include <cstddef>

#define GF_AVX2_INLINE __attribute__((target("avx2,fma"), always_inline)) inline

namespace gf
{
namespace fftCorrelation
{

namespace
{

//- The sum of the eight lanes, in double, pairwise
GF_AVX2_INLINE
double total(__m256 v)
{
    alignas(32) float l[8];
    _mm256_store_ps(l, v);
    return ((static_cast<double>(l[0]) + l[1]) + (static_cast<double>(l[2]) + l[3]))
         + ((static_cast<double>(l[4]) + l[5]) + (static_cast<double>(l[6]) + l[7]));
}

// ---- directCircular8 ----

//- The eight rows of a and b; their means
GF_AVX2_INLINE
void loadRows8
(
    const float* a, int strideA, const float* b, int strideB, __m256 ra[8], __m256 rb[8],
    double& meanA, double& meanB
)
{
    __m256 sa = _mm256_setzero_ps(), sb = _mm256_setzero_ps();
    for (int y = 0; y < 8; ++y)
    {
        ra[y] = _mm256_loadu_ps(a + static_cast<std::size_t>(y) * strideA);
        rb[y] = _mm256_loadu_ps(b + static_cast<std::size_t>(y) * strideB);
        sa = _mm256_add_ps(sa, ra[y]);
        sb = _mm256_add_ps(sb, rb[y]);
    }
    meanA = total(sa) / 64.0;
    meanB = total(sb) / 64.0;
}

//- a less ma into ca (row-major), b less mb in place; their sums of squares
GF_AVX2_INLINE
void centreRows8
(
    const __m256 ra[8], __m256 rb[8], __m256 ma, __m256 mb, float* ca,
    double& energyA, double& energyB
)
{
    __m256 ea = _mm256_setzero_ps(), eb = _mm256_setzero_ps();
    for (int y = 0; y < 8; ++y)
    {
        const __m256 va = _mm256_sub_ps(ra[y], ma);
        rb[y] = _mm256_sub_ps(rb[y], mb);
        ea = _mm256_fmadd_ps(va, va, ea);
        eb = _mm256_fmadd_ps(rb[y], rb[y], eb);
        _mm256_store_ps(ca + 8 * y, va);
    }
    energyA = total(ea);
    energyB = total(eb);
}

//- r[sy] lane sx: the lag (sx, sy) of the circular correlation of ca and rb.
//  Per column offset x, the rows of b rotated by x (lane l holds column
//  x + l mod 8) by a permute in registers: an earlier version stored each
//  row twice and read it back with unaligned loads across the two stores,
//  which cannot be forwarded and, depending on where the stack fell
//  against the planes (address layout), cost 0.030 or 0.040 s per pass
GF_AVX2_INLINE
void lags8(const float* ca, const __m256 rb[8], __m256 r[8])
{
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i seven = _mm256_set1_epi32(7);
    for (int sy = 0; sy < 8; ++sy) r[sy] = _mm256_setzero_ps();
    for (int x = 0; x < 8; ++x)
    {
        const __m256i idx = _mm256_and_si256(_mm256_add_epi32(lane, _mm256_set1_epi32(x)), seven);
        __m256 rot[8];
        for (int y = 0; y < 8; ++y) rot[y] = _mm256_permutevar8x32_ps(rb[y], idx);
        for (int y = 0; y < 8; ++y)
        {
            const __m256 va = _mm256_broadcast_ss(ca + 8 * y + x);
            for (int sy = 0; sy < 8; ++sy)
            {
                r[sy] = _mm256_fmadd_ps(va, rot[(y + sy) & 7], r[sy]);
            }
        }
    }
}

// ---- correlatePairAvx2 ----

//- packWindows (FftPairCorrelation.cpp) with AVX2, P a multiple of 4
GF_AVX2_INLINE
void packAvx2(const float* a, const float* b, int stride, int P, fftwf_complex* out)
{
    for (int y = 0; y < P; ++y)
    {
        const float* ra = a + static_cast<std::size_t>(y) * stride;
        const float* rb = b + static_cast<std::size_t>(y) * stride;
        float* d = out[static_cast<std::size_t>(y) * P];
        int x = 0;
        for (; x + 8 <= P; x += 8)
        {
            const __m256 va = _mm256_loadu_ps(ra + x), vb = _mm256_loadu_ps(rb + x);
            const __m256 lo = _mm256_unpacklo_ps(va, vb);   // a0 b0 a1 b1 | a4 b4 a5 b5
            const __m256 hi = _mm256_unpackhi_ps(va, vb);   // a2 b2 a3 b3 | a6 b6 a7 b7
            _mm256_storeu_ps(d + 2 * x, _mm256_permute2f128_ps(lo, hi, 0x20));
            _mm256_storeu_ps(d + 2 * x + 8, _mm256_permute2f128_ps(lo, hi, 0x31));
        }
        if (x < P)   // the last four of P = 4 mod 8
        {
            const __m128 va = _mm_loadu_ps(ra + x), vb = _mm_loadu_ps(rb + x);
            _mm_storeu_ps(d + 2 * x, _mm_unpacklo_ps(va, vb));
            _mm_storeu_ps(d + 2 * x + 4, _mm_unpackhi_ps(va, vb));
        }
    }
}

//- conj(A) B of four bins from u = Z(k) and m = Z(-k): A' = u + conj m = 2A,
//  B' = -i (u - conj m) = 2B; their squares summed into ea, eb
GF_AVX2_INLINE
__m256 productAvx2(__m256 u, __m256 m, __m256& ea, __m256& eb)
{
    const __m256 conjSign = _mm256_setr_ps(0.0f, -0.0f, 0.0f, -0.0f, 0.0f, -0.0f, 0.0f, -0.0f);
    const __m256 cm = _mm256_xor_ps(m, conjSign);
    const __m256 A = _mm256_add_ps(u, cm);
    const __m256 d = _mm256_sub_ps(u, cm);                                  // dr di
    const __m256 B = _mm256_xor_ps(_mm256_permute_ps(d, 0xB1), conjSign);  // di -dr
    ea = _mm256_fmadd_ps(A, A, ea);
    eb = _mm256_fmadd_ps(B, B, eb);
    // conj(A) B = (Ar Br + Ai Bi) + i (Ar Bi - Ai Br)
    const __m256 bSwap = _mm256_permute_ps(B, 0xB1);
    return _mm256_fmsubadd_ps(_mm256_moveldup_ps(A), B, _mm256_mul_ps(_mm256_movehdup_ps(A), bSwap));
}

//- Z(-x), Z(-x - 1), Z(-x - 2), Z(-x - 3) of the row r (P complex, indices mod
//  P) for x a multiple of 4: r[P - x - 3 .. P - x] reversed; for x = 0 the
//  first is r[0] (read straight from the spectrum: a copy of the row extended
//  by r[0] would make these unaligned loads wait on the stores of the copy)
GF_AVX2_INLINE
__m256 mirroredAvx2(const float* r, int P, int x)
{
    if (x == 0)
    {
        const __m256d v = _mm256_castps_pd(_mm256_loadu_ps(r + 2 * (P - 4)));   // r[P-4] .. r[P-1]
        const __m256d first = _mm256_broadcast_sd(reinterpret_cast<const double*>(r));
        return _mm256_castpd_ps(_mm256_blend_pd(_mm256_permute4x64_pd(v, 0x6C), first, 0x1));
    }
    const __m256 v = _mm256_loadu_ps(r + 2 * (P - x - 3));
    return _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(v), 0x1B));
}

//- The four bins m (complex, as doubles) of the mirrored row at -x .. -x - 3
//  (indices mod P): the store of mirroredAvx2's load
GF_AVX2_INLINE
void storeMirroredAvx2(float* mirror, int P, int x, __m256d m)
{
    if (x > 0)
    {
        _mm256_storeu_ps(mirror + 2 * (P - x - 3), _mm256_castpd_ps(_mm256_permute4x64_pd(m, 0x1B)));
        return;
    }
    alignas(32) double lanes[4];
    _mm256_store_pd(lanes, m);
    double* d = reinterpret_cast<double*>(mirror);
    d[0] = lanes[0];
    d[P - 1] = lanes[1];
    d[P - 2] = lanes[2];
    d[P - 3] = lanes[3];
}

//- Row ky of P0 + i P1 (times `shift`) into ws.product and, unless the row is
//  its own mirror my, row my too: Q(-k) = conj P0(k) + i conj P1(k), with the
//  same shift, (-1)^(ky + kx) = (-1)^(-ky - kx). |A0|^2, |B0|^2, |A1|^2,
//  |B1|^2 summed into acc.
GF_AVX2_INLINE
void combineRowAvx2(Workspace& ws, int ky, int my, __m256 shift, __m256 acc[4])
{
    const int P = ws.P;
    const bool own = my == ky;
    const __m256 conjSign = _mm256_setr_ps(0.0f, -0.0f, 0.0f, -0.0f, 0.0f, -0.0f, 0.0f, -0.0f);
    const float* u0 = ws.spec0[static_cast<std::size_t>(ky) * P];
    const float* u1 = ws.spec1[static_cast<std::size_t>(ky) * P];
    const float* r0 = ws.spec0[static_cast<std::size_t>(my) * P];
    const float* r1 = ws.spec1[static_cast<std::size_t>(my) * P];
    float* q = ws.product[0];
    float* out = q + 2 * static_cast<std::size_t>(ky) * P;
    float* mirror = q + 2 * static_cast<std::size_t>(my) * P;
    for (int x = 0; x < P; x += 4)
    {
        const __m256 p0 = productAvx2(_mm256_loadu_ps(u0 + 2 * x), mirroredAvx2(r0, P, x), acc[0], acc[1]);
        const __m256 p1 = productAvx2(_mm256_loadu_ps(u1 + 2 * x), mirroredAvx2(r1, P, x), acc[2], acc[3]);
        const __m256 p1Swap = _mm256_permute_ps(p1, 0xB1);
        // P0 + i P1 = (P0r - P1i) + i (P0i + P1r)
        _mm256_storeu_ps(out + 2 * x, _mm256_mul_ps(_mm256_addsub_ps(p0, p1Swap), shift));
        if (own) continue;
        // conj P0 + i conj P1 = (P0r + P1i) + i (P1r - P0i), at the bins -x .. -x - 3
        const __m256d m = _mm256_castps_pd
        (
            _mm256_mul_ps(_mm256_add_ps(_mm256_xor_ps(p0, conjSign), p1Swap), shift)
        );
        storeMirroredAvx2(mirror, P, x, m);
    }
}

//- combinePair (FftPairCorrelation.cpp) with AVX2: the rows 1 .. P/2 - 1 give
//  the rows P - 1 .. P/2 + 1 too. Products 4 P (A, B taken as 2A, 2B): the
//  factor 1/4 is in the shift's scale and the energies'.
GF_AVX2_INLINE
void combinePairAvx2(Workspace& ws, double energy[4])
{
    const int P = ws.P;
    const double n = static_cast<double>(P) * P;
    const float scale = 0.25f / (static_cast<float>(P) * P);
    // shift (-1)^(kx + ky) for x = 0, 1, 2, 3 mod 4, even rows; odd rows negated
    const __m256 shiftEven = _mm256_setr_ps(scale, scale, -scale, -scale, scale, scale, -scale, -scale);
    const __m256 shiftOdd = _mm256_sub_ps(_mm256_setzero_ps(), shiftEven);
    // energies of the rows 0 and P/2 (their own mirrors) and of the others
    // (each bin stands for itself and its mirror, which has the same |A|, |B|)
    __m256 e[2][4];
    for (auto& row : e)
        for (auto& v : row) v = _mm256_setzero_ps();
    for (int ky = 0; ky <= P / 2; ++ky)
    {
        const int my = ky == 0 ? 0 : P - ky;
        combineRowAvx2(ws, ky, my, (ky & 1) ? shiftOdd : shiftEven, e[my == ky ? 0 : 1]);
    }
    const double e4 = 0.25 / n;
    for (int i = 0; i < 4; ++i) energy[i] = (total(e[0][i]) + 2.0 * total(e[1][i])) * e4;
}

//- unpackPlanes (FftPairCorrelation.cpp) with AVX2: R0 + i R1 (P^2 complex, a
//  multiple of 8) into the two planes
GF_AVX2_INLINE
void unpackPlanesAvx2(const float* v, int P, float* plane0, float* plane1)
{
    for (int i = 0; i < P * P; i += 8)
    {
        const __m256 c0 = _mm256_loadu_ps(v + 2 * i), c1 = _mm256_loadu_ps(v + 2 * i + 8);
        const __m256 re = _mm256_shuffle_ps(c0, c1, _MM_SHUFFLE(2, 0, 2, 0));   // r0 r1 r4 r5 | r2 r3 r6 r7
        const __m256 im = _mm256_shuffle_ps(c0, c1, _MM_SHUFFLE(3, 1, 3, 1));
        _mm256_storeu_ps(plane0 + i, _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(re), 0xD8)));
        _mm256_storeu_ps(plane1 + i, _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(im), 0xD8)));
    }
}

} // namespace


__attribute__((target("avx2,fma")))
void directCircular8
(
    const float* a, int strideA, const float* b, int strideB, float* plane,
    bool removeMeans, double& meanA, double& meanB, double& energyA, double& energyB
)
{
    __m256 ra[8], rb[8];
    loadRows8(a, strideA, b, strideB, ra, rb, meanA, meanB);
    const __m256 ma = _mm256_set1_ps(removeMeans ? static_cast<float>(meanA) : 0.0f);
    const __m256 mb = _mm256_set1_ps(removeMeans ? static_cast<float>(meanB) : 0.0f);
    alignas(32) float ca[64];
    centreRows8(ra, rb, ma, mb, ca, energyA, energyB);
    __m256 r[8];
    lags8(ca, rb, r);
    // lag (sx, sy) at (sx + 4, sy + 4) mod 8: swap the halves of each row
    for (int sy = 0; sy < 8; ++sy)
    {
        _mm256_storeu_ps(plane + 8 * ((sy + 4) & 7), _mm256_permute2f128_ps(r[sy], r[sy], 1));
    }
}

__attribute__((target("avx2,fma")))
void correlatePairAvx2
(
    Workspace& ws, const float* a0, const float* b0, const float* a1, const float* b1,
    int stride, float* plane0, float* plane1, double means[4], double energy[4]
)
{
    packAvx2(a0, b0, stride, ws.P, ws.packed);
    fftwf_execute_dft(ws.complexForward, ws.packed, ws.spec0);
    packAvx2(a1, b1, stride, ws.P, ws.packed);
    fftwf_execute_dft(ws.complexForward, ws.packed, ws.spec1);
    takeMeans(ws, means);
    combinePairAvx2(ws, energy);
    fftwf_execute_dft(ws.complexInverse, ws.product, ws.planes);
    unpackPlanesAvx2(ws.planes[0], ws.P, plane0, plane1);
}

} // namespace fftCorrelation
} // namespace gf

#endif
