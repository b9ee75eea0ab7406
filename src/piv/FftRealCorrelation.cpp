/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation real-transform correlation (see FftRealCorrelation.hpp).
    `Size` template arguments are the plane (or window) size when known at
    compile time (the usual ones, so that the short loops of small planes
    unroll), 0 otherwise.
\*---------------------------------------------------------------------------*/
#include "piv/FftRealCorrelation.hpp"

#include <algorithm>
#include <cstring>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace gf
{
namespace fftCorrelation
{

namespace
{

//- W x W floats, rows `stride` apart, into rows P apart; W known at compile
//  time for the usual sizes, so that the copy of a row is a few vector moves
template<int W>
void copyWindow(const float* src, int stride, float* dst, int P)
{
    for (int y = 0; y < W; ++y)
        for (int x = 0; x < W; ++x) dst[y * P + x] = src[static_cast<std::size_t>(y) * stride + x];
}

void copyWindow(const float* src, int W, int stride, float* dst, int P)
{
    switch (W)
    {
        case 8: copyWindow<8>(src, stride, dst, P); return;
        case 16: copyWindow<16>(src, stride, dst, P); return;
        case 32: copyWindow<32>(src, stride, dst, P); return;
        case 64: copyWindow<64>(src, stride, dst, P); return;
        default: break;
    }
    for (int y = 0; y < W; ++y)
    {
        const float* s = src + static_cast<std::size_t>(y) * stride;
        float* d = dst + static_cast<std::size_t>(y) * P;
        for (int x = 0; x < W; ++x) d[x] = s[x];
    }
}

//- The mean of the W x W window at the start of `real` (rows P apart) taken off it
void subtractMean(float* real, int W, int P)
{
    double sum = 0.0;
    for (int y = 0; y < W; ++y)
        for (int x = 0; x < W; ++x) sum += real[y * P + x];
    const float mean = static_cast<float>(sum / (static_cast<double>(W) * W));
    for (int y = 0; y < W; ++y)
        for (int x = 0; x < W; ++x) real[y * P + x] -= mean;
}

//- Sums of |F|^2 over the columns 0 and P/2 of the half spectra (the
//  real-valued columns, which count once in the full spectrum; the others twice)
template<int Size>
void edgeEnergies(const float* fa, const float* fb, int size, double& edgeA, double& edgeB)
{
    const int P = Size ? Size : size;
    const int nc = P / 2 + 1;
    edgeA = 0.0;
    edgeB = 0.0;
    for (int y = 0; y < P; ++y)
    {
        for (int x : {0, nc - 1})
        {
            const std::size_t i = 2 * (static_cast<std::size_t>(y) * nc + x);
            edgeA += fa[i] * fa[i] + fa[i + 1] * fa[i + 1];
            edgeB += fb[i] * fb[i] + fb[i + 1] * fb[i + 1];
        }
    }
}

#ifdef __SSE2__
//- multiplyBins for the bins 0 .. n - 1 two at a time (k even: the shift is
//  +scale, -scale in every vector), |A|^2 and |B|^2 summed per lane and then
//  into allA, allB; returns the first bin not done (n - 1 for odd n)
int multiplyBinPairsSse(float* fa, const float* fb, int n, float scale, double& allA, double& allB)
{
    int k = 0;
    __m128 ea = _mm_setzero_ps(), eb = _mm_setzero_ps();
    const __m128 sign = _mm_set_ps(-1.0f, -1.0f, 1.0f, 1.0f);
    const __m128 shift = _mm_set_ps(-scale, -scale, scale, scale);   // bins k (even), k + 1
    for (; k + 2 <= n; k += 2)
    {
        const __m128 va = _mm_loadu_ps(fa + 2 * k);           // ar0 ai0 ar1 ai1
        const __m128 vb = _mm_loadu_ps(fb + 2 * k);           // br0 bi0 br1 bi1
        ea = _mm_add_ps(ea, _mm_mul_ps(va, va));
        eb = _mm_add_ps(eb, _mm_mul_ps(vb, vb));
        const __m128 p = _mm_mul_ps(va, vb);                  // ar br, ai bi
        const __m128 q = _mm_mul_ps(va, _mm_shuffle_ps(vb, vb, _MM_SHUFFLE(2, 3, 0, 1)));   // ar bi, ai br
        const __m128 lo = _mm_shuffle_ps(p, q, _MM_SHUFFLE(2, 0, 2, 0));   // p0 p2 q0 q2
        const __m128 hi = _mm_shuffle_ps(p, q, _MM_SHUFFLE(3, 1, 3, 1));   // p1 p3 q1 q3
        const __m128 r = _mm_add_ps(lo, _mm_mul_ps(hi, sign));           // re0 re1 im0 im1
        _mm_storeu_ps(fa + 2 * k, _mm_mul_ps(_mm_shuffle_ps(r, r, _MM_SHUFFLE(3, 1, 2, 0)), shift));
    }
    float la[4], lb[4];
    _mm_storeu_ps(la, ea);
    _mm_storeu_ps(lb, eb);
    allA = (static_cast<double>(la[0]) + la[1]) + (static_cast<double>(la[2]) + la[3]);
    allB = (static_cast<double>(lb[0]) + lb[1]) + (static_cast<double>(lb[2]) + lb[3]);
    return k;
}
#endif

//- conj(A) B into A for the bins k .. n - 1 of the half spectra (nc columns),
//  times the shift (-1)^(kx + ky) and the scale; |A|^2 and |B|^2 added to allA, allB
template<int Size>
void multiplyBins
(
    float* fa, const float* fb, int k, int size, float scale, double& allA, double& allB
)
{
    const int P = Size ? Size : size;
    const int nc = P / 2 + 1;
    const int n = P * nc;
    const bool alternating = nc % 2 == 1;
    for (; k < n; ++k)
    {
        const float ar = fa[2 * k], ai = fa[2 * k + 1];
        const float br = fb[2 * k], bi = fb[2 * k + 1];
        allA += ar * ar + ai * ai;
        allB += br * br + bi * bi;
        const int parity = alternating ? k : k / nc + k % nc;
        const float f = parity % 2 == 0 ? scale : -scale;
        fa[2 * k] = (ar * br + ai * bi) * f;
        fa[2 * k + 1] = (ar * bi - ai * br) * f;
    }
}

//- The inverse of ws.specA into the plane (through ws.real when the plane
//  has not the alignment the plan was made with)
void inverseIntoPlane(Workspace& ws, float* plane)
{
    if (planAligned(plane))
    {
        fftwf_execute_dft_c2r(ws.inverse, ws.specA, plane);
    }
    else
    {
        fftwf_execute_dft_c2r(ws.inverse, ws.specA, ws.real);
        std::memcpy(plane, ws.real, sizeof(float) * ws.P * ws.P);
    }
}

//- conj(A) B into A, with the energies of both half spectra (Parseval: sum
//  of |F|^2, columns 0 and P/2 once, the others twice) in the same pass;
//  inverse transform straight into the plane. The fftshift is done in the
//  spectrum: a shift by P/2 in both directions is the factor (-1)^(kx + ky),
//  which for P/2 even (nc odd) is (-1)^k of the flat index k; FFTW's factor
//  P^2 is undone there too (a power of 2 for the usual sizes: exact). The
//  product does not care about columns: one pass over the whole spectrum,
//  two complex values at a time, with the sums of |A|^2 and |B|^2 of every
//  bin; the columns counted once are taken off afterwards.
template<int Size>
void crossCorrelate(Workspace& ws, float* plane, double& sumA, double& sumB)
{
    const int P = Size ? Size : ws.P;
    float* fa = ws.specA[0];
    const float* fb = ws.specB[0];
    double edgeA, edgeB;
    edgeEnergies<Size>(fa, fb, P, edgeA, edgeB);
    int k = 0;
    double allA = 0.0, allB = 0.0;
    const float scale = 1.0f / (static_cast<float>(P) * P);
#ifdef __SSE2__
    const bool alternating = (P / 2 + 1) % 2 == 1;
    if (alternating) k = multiplyBinPairsSse(fa, fb, P * (P / 2 + 1), scale, allA, allB);
#endif
    multiplyBins<Size>(fa, fb, k, P, scale, allA, allB);
    sumA = 2.0 * allA - edgeA;
    sumB = 2.0 * allB - edgeB;
    inverseIntoPlane(ws, plane);
}

} // namespace


void loadWindow(Workspace& ws, const float* window, int W, int stride, bool subtract)
{
    const int P = ws.P;
    if (P != W) std::fill(ws.real, ws.real + static_cast<std::size_t>(P) * P, 0.0f);
    copyWindow(window, W, stride, ws.real, P);
    if (subtract) subtractMean(ws.real, W, P);
}

void transformWindow
(
    Workspace& ws, fftwf_plan inPlace, const float* w, int W, int stride, bool linear,
    fftwf_complex* spec, double& mean
)
{
    if (inPlace)
    {
        fftwf_execute_dft_r2c(inPlace, const_cast<float*>(w), spec);
    }
    else
    {
        loadWindow(ws, w, W, stride, linear);
        fftwf_execute_dft_r2c(ws.forward, ws.real, spec);
    }
    if (!linear)
    {
        mean = spec[0][0] / (static_cast<double>(W) * W);
        spec[0][0] = 0.0f;
        spec[0][1] = 0.0f;
    }
}

void crossCorrelate(Workspace& ws, float* plane, double& sumA, double& sumB)
{
    switch (ws.P)
    {
        case 8: crossCorrelate<8>(ws, plane, sumA, sumB); return;
        case 16: crossCorrelate<16>(ws, plane, sumA, sumB); return;
        case 32: crossCorrelate<32>(ws, plane, sumA, sumB); return;
        case 64: crossCorrelate<64>(ws, plane, sumA, sumB); return;
        default: crossCorrelate<0>(ws, plane, sumA, sumB); return;
    }
}

} // namespace fftCorrelation
} // namespace gf
