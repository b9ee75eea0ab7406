/*---------------------------------------------------------------------------*\
Description
    gf::FftCorrelator (see FftCorrelator.hpp). One workspace (buffers and
    plans) per plane size per thread, held in a thread_local cache.
\*---------------------------------------------------------------------------*/
#include "piv/FftCorrelator.hpp"

#include "caseDict/Error.hpp"
#include "piv/CpuFeatures.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GF_DIRECT8 1
#endif

namespace gf
{

namespace
{

// Plans chosen by FFTW's heuristics, not by timing: FFTW_MEASURE times
// candidate algorithms, and on a loaded machine picks different ones from run
// to run (7 of 8 processes planned 176/88/44/22/10 differently here), whose
// round-off differs, so two runs on the same images gave different vectors
// (issue 17). The estimated plans cost no planning time; the chain's cost
// with them is measured in docs/pivFoam.md.
constexpr unsigned planFlags = FFTW_ESTIMATE;

std::mutex& plannerMutex()
{
    static std::mutex m;
    return m;
}

struct Workspace
{
    int P = 0;
    int nc = 0;                      // complex columns: P/2 + 1
    int stride = 0;                  // image row length of the in-place plan (0: none)
    float* real = nullptr;
    fftwf_complex* specA = nullptr;
    fftwf_complex* specB = nullptr;
    fftwf_plan forward = nullptr;    // real -> specA
    fftwf_plan inverse = nullptr;    // specA -> real
    fftwf_plan forwardInPlace = nullptr;   // a window read in place, rows `stride` apart
    // correlateRawPair's complex transforms, P x P (made on first use)
    fftwf_complex* packed = nullptr;       // a + i b of one window
    fftwf_complex* spec0 = nullptr;        // its transform, first window
    fftwf_complex* spec1 = nullptr;        // second window
    fftwf_complex* product = nullptr;      // P0 + i P1, shifted and scaled
    fftwf_complex* planes = nullptr;       // R0 + i R1
    fftwf_plan complexForward = nullptr;   // packed -> spec0
    fftwf_plan complexInverse = nullptr;   // product -> planes
    std::vector<float> mirrored;           // combinePair: a mirrored row of each window

    explicit Workspace(int planeSize)
    :
        P(planeSize), nc(planeSize / 2 + 1)
    {
        std::lock_guard<std::mutex> lock(plannerMutex());
        real = fftwf_alloc_real(static_cast<std::size_t>(P) * P);
        specA = fftwf_alloc_complex(static_cast<std::size_t>(P) * nc);
        specB = fftwf_alloc_complex(static_cast<std::size_t>(P) * nc);
        if (!real || !specA || !specB)
        {
            throw Error("FFTW could not allocate a " + std::to_string(P) + "^2 workspace");
        }
        forward = fftwf_plan_dft_r2c_2d(P, P, real, specA, planFlags);
        inverse = fftwf_plan_dft_c2r_2d(P, P, specA, real, planFlags);
        if (!forward || !inverse)
        {
            throw Error("FFTW could not plan a " + std::to_string(P) + "^2 transform");
        }
    }

    //- The forward plan reading a window in place from an image whose rows are
    //  `rowLength` floats apart (made on first use per row length; the windows
    //  then need no copy). Null when FFTW cannot make one.
    fftwf_plan inPlaceFor(int rowLength)
    {
        if (rowLength == stride) return forwardInPlace;
        std::lock_guard<std::mutex> lock(plannerMutex());
        if (forwardInPlace) fftwf_destroy_plan(forwardInPlace);
        forwardInPlace = nullptr;
        stride = rowLength;
        float* scratch = fftwf_alloc_real(static_cast<std::size_t>(P) * rowLength);
        if (!scratch) return nullptr;
        const int n[2] = {P, P};
        const int inembed[2] = {P, rowLength};
        const int onembed[2] = {P, nc};
        forwardInPlace = fftwf_plan_many_dft_r2c
        (
            2, n, 1, scratch, inembed, 1, 0, specA, onembed, 1, 0, planFlags
        );
        fftwf_free(scratch);
        return forwardInPlace;
    }

    void makeComplexPlans()
    {
        if (complexForward) return;
        std::lock_guard<std::mutex> lock(plannerMutex());
        const std::size_t n = static_cast<std::size_t>(P) * P;
        for (fftwf_complex** b : {&packed, &spec0, &spec1, &product, &planes})
        {
            *b = fftwf_alloc_complex(n);
            if (!*b) throw Error("FFTW could not allocate a " + std::to_string(P) + "^2 workspace");
        }
        mirrored.assign(4 * static_cast<std::size_t>(P), 0.0f);
        complexForward = fftwf_plan_dft_2d(P, P, packed, spec0, FFTW_FORWARD, planFlags);
        complexInverse = fftwf_plan_dft_2d(P, P, product, planes, FFTW_BACKWARD, planFlags);
        if (!complexForward || !complexInverse)
        {
            throw Error("FFTW could not plan a " + std::to_string(P) + "^2 complex transform");
        }
    }

    ~Workspace()
    {
        std::lock_guard<std::mutex> lock(plannerMutex());
        fftwf_destroy_plan(forward);
        fftwf_destroy_plan(inverse);
        if (forwardInPlace) fftwf_destroy_plan(forwardInPlace);
        if (complexForward) fftwf_destroy_plan(complexForward);
        if (complexInverse) fftwf_destroy_plan(complexInverse);
        for (fftwf_complex* b : {packed, spec0, spec1, product, planes}) fftwf_free(b);
        fftwf_free(real);
        fftwf_free(specA);
        fftwf_free(specB);
    }

    Workspace(const Workspace&) = delete;
    Workspace& operator=(const Workspace&) = delete;
};

//- FFTW executes a plan on new arrays only with the alignment it was planned
//  with (fftwf_alloc: 0)
inline bool planAligned(const void* p)
{
    return fftwf_alignment_of(static_cast<float*>(const_cast<void*>(p))) == 0;
}

Workspace& workspaceFor(int planeSize)
{
    // the last size used on this thread first: one lookup per window otherwise
    thread_local int lastSize = 0;
    thread_local Workspace* last = nullptr;
    if (planeSize == lastSize) return *last;
    thread_local std::map<int, std::unique_ptr<Workspace>> cache;
    auto it = cache.find(planeSize);
    if (it == cache.end())
    {
        it = cache.emplace(planeSize, std::make_unique<Workspace>(planeSize)).first;
    }
    lastSize = planeSize;
    last = it->second.get();
    return *last;
}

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

//- Copy a window (rows `stride` apart) into the transform input, zero-padded
//  to P; with `subtract` the window mean is removed first (linear mode)
void loadWindow(Workspace& ws, const float* window, int W, int stride, bool subtract = false)
{
    const int P = ws.P;
    if (P != W) std::fill(ws.real, ws.real + static_cast<std::size_t>(P) * P, 0.0f);
    copyWindow(window, W, stride, ws.real, P);
    if (subtract)
    {
        double sum = 0.0;
        for (int y = 0; y < W; ++y)
            for (int x = 0; x < W; ++x) sum += ws.real[y * P + x];
        const float mean = static_cast<float>(sum / (static_cast<double>(W) * W));
        for (int y = 0; y < W; ++y)
            for (int x = 0; x < W; ++x) ws.real[y * P + x] -= mean;
    }
}

//- conj(A) B into A, with the energies of both half spectra (Parseval: sum
//  of |F|^2, columns 0 and P/2 once, the others twice) in the same pass;
//  inverse transform straight into the plane. The fftshift is done in the
//  spectrum: a shift by P/2 in both directions is the factor (-1)^(kx + ky),
//  which for P/2 even (nc odd) is (-1)^k of the flat index k; FFTW's factor
//  P^2 is undone there too (a power of 2 for the usual sizes: exact). `Size` is the plane size when
//  known at compile time (the usual ones, so that the short loops of small
//  planes unroll), 0 otherwise.
template<int Size>
void crossCorrelate(Workspace& ws, float* plane, double& sumA, double& sumB)
{
    const int P = Size ? Size : ws.P;
    const int nc = P / 2 + 1;
    const int n = P * nc;                     // complex values of a half spectrum
    float* fa = ws.specA[0];
    const float* fb = ws.specB[0];
    // The product does not care about columns: one pass over the whole
    // spectrum, two complex values at a time, with the sums of |A|^2 and |B|^2
    // of every bin; the columns counted once are taken off afterwards
    // columns 0 and P/2 (the real-valued ones) count once, the others twice
    double edgeA = 0.0, edgeB = 0.0;
    for (int y = 0; y < P; ++y)
    {
        for (int x : {0, nc - 1})
        {
            const std::size_t i = 2 * (static_cast<std::size_t>(y) * nc + x);
            edgeA += fa[i] * fa[i] + fa[i + 1] * fa[i + 1];
            edgeB += fb[i] * fb[i] + fb[i + 1] * fb[i + 1];
        }
    }
    int k = 0;
    double allA = 0.0, allB = 0.0;
    const float scale = 1.0f / (static_cast<float>(P) * P);
    const bool alternating = nc % 2 == 1;
#ifdef __SSE2__
    __m128 ea = _mm_setzero_ps(), eb = _mm_setzero_ps();
    const __m128 sign = _mm_set_ps(-1.0f, -1.0f, 1.0f, 1.0f);
    const __m128 shift = _mm_set_ps(-scale, -scale, scale, scale);   // bins k (even), k + 1
    for (; alternating && k + 2 <= n; k += 2)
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
#endif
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
    sumA = 2.0 * allA - edgeA;
    sumB = 2.0 * allB - edgeB;
    if (planAligned(plane))
    {
        fftwf_execute_dft_c2r(ws.inverse, ws.specA, plane);
    }
    else
    {
        fftwf_execute_dft_c2r(ws.inverse, ws.specA, ws.real);
        std::memcpy(plane, ws.real, sizeof(float) * P * P);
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

//- The means of a0, b0, a1, b1 from the zero-frequency bins of the transforms
//  of a0 + i b0 and a1 + i b1, and those bins zeroed (the means removed)
void takeMeans(Workspace& ws, double means[4])
{
    const double n = static_cast<double>(ws.P) * ws.P;
    fftwf_complex* spec[2] = {ws.spec0, ws.spec1};
    for (int w = 0; w < 2; ++w)
    {
        means[2 * w] = spec[w][0][0] / n;
        means[2 * w + 1] = spec[w][0][1] / n;
        spec[w][0][0] = spec[w][0][1] = 0.0f;
    }
}

//- Window a (real part) and b (imaginary part), rows `stride` apart, into the
//  P x P complex input
template<int Size>
void packWindows(const float* a, const float* b, int stride, int size, fftwf_complex* out)
{
    const int P = Size ? Size : size;
    for (int y = 0; y < P; ++y)
    {
        const float* ra = a + static_cast<std::size_t>(y) * stride;
        const float* rb = b + static_cast<std::size_t>(y) * stride;
        float* d = out[static_cast<std::size_t>(y) * P];
        for (int x = 0; x < P; ++x)
        {
            d[2 * x] = ra[x];
            d[2 * x + 1] = rb[x];
        }
    }
}

//- From the transforms Z0, Z1 of a0 + i b0 and a1 + i b1: with u = Z(k) and
//  w = Z(-k), A = (u + conj w)/2 and B = (u - conj w)/(2i); the product
//  conj(A) B of each window, P0 + i P1 into `product`, times the shift
//  (-1)^(kx + ky) (zero lag to (P/2, P/2)) and 1/P^2, and the energies
//  sum |A|^2, sum |B|^2 of each (the zero-frequency bins, zeroed by the caller
//  so that the means are removed, add nothing). A and B are formed per bin
//  (not from sums of |u|^2 and Re(u w)), so that a flat window next to a
//  textured one keeps an energy of float round-off squared.
template<int Size>
void combinePair(Workspace& ws, double energy[4])
{
    const int P = Size ? Size : ws.P;
    const float half = 0.5f;
    const float scale = 1.0f / (static_cast<float>(P) * P);
    float* q = ws.product[0];
    double sums[4] = {0, 0, 0, 0};
    float* m0 = ws.mirrored.data();
    float* m1 = m0 + 2 * P;
    for (int ky = 0; ky < P; ++ky)
    {
        const int my = ky == 0 ? 0 : P - ky;
        const float* u0 = ws.spec0[static_cast<std::size_t>(ky) * P];
        const float* u1 = ws.spec1[static_cast<std::size_t>(ky) * P];
        const float* r0 = ws.spec0[static_cast<std::size_t>(my) * P];
        const float* r1 = ws.spec1[static_cast<std::size_t>(my) * P];
        // the mirrored row, reversed: m(x) = Z(my, -x)
        for (int x = 0; x < P; ++x)
        {
            const int mx = x == 0 ? 0 : P - x;
            m0[2 * x] = r0[2 * mx];
            m0[2 * x + 1] = r0[2 * mx + 1];
            m1[2 * x] = r1[2 * mx];
            m1[2 * x + 1] = r1[2 * mx + 1];
        }
        float* out = q + 2 * static_cast<std::size_t>(ky) * P;
        float ea0 = 0, eb0 = 0, ea1 = 0, eb1 = 0;
        for (int x = 0; x < P; ++x)
        {
            const float s = ((x + ky) & 1) ? -scale : scale;
            const float ar0 = half * (u0[2 * x] + m0[2 * x]), ai0 = half * (u0[2 * x + 1] - m0[2 * x + 1]);
            const float br0 = half * (u0[2 * x + 1] + m0[2 * x + 1]), bi0 = half * (m0[2 * x] - u0[2 * x]);
            const float ar1 = half * (u1[2 * x] + m1[2 * x]), ai1 = half * (u1[2 * x + 1] - m1[2 * x + 1]);
            const float br1 = half * (u1[2 * x + 1] + m1[2 * x + 1]), bi1 = half * (m1[2 * x] - u1[2 * x]);
            ea0 += ar0 * ar0 + ai0 * ai0;
            eb0 += br0 * br0 + bi0 * bi0;
            ea1 += ar1 * ar1 + ai1 * ai1;
            eb1 += br1 * br1 + bi1 * bi1;
            const float pr0 = ar0 * br0 + ai0 * bi0, pi0 = ar0 * bi0 - ai0 * br0;
            const float pr1 = ar1 * br1 + ai1 * bi1, pi1 = ar1 * bi1 - ai1 * br1;
            out[2 * x] = s * (pr0 - pi1);
            out[2 * x + 1] = s * (pi0 + pr1);
        }
        sums[0] += ea0;
        sums[1] += eb0;
        sums[2] += ea1;
        sums[3] += eb1;
    }
    for (int i = 0; i < 4; ++i) energy[i] = sums[i] * scale;
}

//- R0 + i R1 into the two planes
template<int Size>
void unpackPlanes(const fftwf_complex* in, int size, float* plane0, float* plane1)
{
    const int n = (Size ? Size : size) * (Size ? Size : size);
    const float* v = in[0];
    for (int i = 0; i < n; ++i)
    {
        plane0[i] = v[2 * i];
        plane1[i] = v[2 * i + 1];
    }
}

template<int Size>
void correlatePair
(
    Workspace& ws, const float* a0, const float* b0, const float* a1, const float* b1,
    int stride, float* plane0, float* plane1, double means[4], double energy[4]
)
{
    const int P = Size ? Size : ws.P;
    packWindows<Size>(a0, b0, stride, P, ws.packed);
    fftwf_execute_dft(ws.complexForward, ws.packed, ws.spec0);
    packWindows<Size>(a1, b1, stride, P, ws.packed);
    fftwf_execute_dft(ws.complexForward, ws.packed, ws.spec1);
    takeMeans(ws, means);
    combinePair<Size>(ws, energy);
    fftwf_execute_dft(ws.complexInverse, ws.product, ws.planes);
    unpackPlanes<Size>(ws.planes, P, plane0, plane1);
}

#ifdef GF_DIRECT8
//- The 8 x 8 circular correlation computed directly, R(s) = sum_x a(x) b(x + s)
//  with the wrap-around, 8 lags at a time (AVX2): 512 multiply-adds, fewer
//  cycles than FFTW's three 8 x 8 transforms plus the product. The plane as the
//  transforms make it (zero lag at (4, 4)); with `removeMeans` the means are
//  taken off first (as the zeroed zero-frequency bins do) and, like Parseval,
//  the sums of squares about them are returned.
__attribute__((target("avx2,fma")))
double total(__m256 v)
{
    alignas(32) float l[8];
    _mm256_store_ps(l, v);
    return ((static_cast<double>(l[0]) + l[1]) + (static_cast<double>(l[2]) + l[3]))
         + ((static_cast<double>(l[4]) + l[5]) + (static_cast<double>(l[6]) + l[7]));
}

__attribute__((target("avx2,fma")))
void directCircular8
(
    const float* a, int strideA, const float* b, int strideB, float* plane,
    bool removeMeans, double& meanA, double& meanB, double& energyA, double& energyB
)
{
    __m256 ra[8], rb[8];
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
    const __m256 ma = _mm256_set1_ps(removeMeans ? static_cast<float>(meanA) : 0.0f);
    const __m256 mb = _mm256_set1_ps(removeMeans ? static_cast<float>(meanB) : 0.0f);
    // a and b about their means
    alignas(32) float ca[64];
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
    // per column offset x, the rows of b rotated by x (lane l holds column
    // x + l mod 8) by a permute in registers: an earlier version stored each
    // row twice and read it back with unaligned loads across the two stores,
    // which cannot be forwarded and, depending on where the stack fell
    // against the planes (address layout), cost 0.030 or 0.040 s per pass
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i seven = _mm256_set1_epi32(7);
    __m256 r[8];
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
    // lag (sx, sy) at (sx + 4, sy + 4) mod 8: swap the halves of each row
    for (int sy = 0; sy < 8; ++sy)
    {
        _mm256_storeu_ps(plane + 8 * ((sy + 4) & 7), _mm256_permute2f128_ps(r[sy], r[sy], 1));
    }
}


//- packWindows with AVX2, P a multiple of 4
__attribute__((target("avx2,fma")))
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
__attribute__((target("avx2,fma"), always_inline)) inline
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
__attribute__((target("avx2,fma"), always_inline)) inline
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

//- correlatePair for P a multiple of 4 with AVX2: the same arithmetic, four
//  complex bins per vector (the mirrored bins Z(my, -x) of four consecutive x
//  from mirroredAvx2). Products 4 P (A, B taken as 2A, 2B): the factor 1/4 is
//  in the shift's scale and the energies'.
__attribute__((target("avx2,fma")))
void correlatePairAvx2
(
    Workspace& ws, const float* a0, const float* b0, const float* a1, const float* b1,
    int stride, float* plane0, float* plane1, double means[4], double energy[4]
)
{
    const int P = ws.P;
    const double n = static_cast<double>(P) * P;
    packAvx2(a0, b0, stride, P, ws.packed);
    fftwf_execute_dft(ws.complexForward, ws.packed, ws.spec0);
    packAvx2(a1, b1, stride, P, ws.packed);
    fftwf_execute_dft(ws.complexForward, ws.packed, ws.spec1);
    takeMeans(ws, means);

    const float scale = 0.25f / (static_cast<float>(P) * P);
    // shift (-1)^(kx + ky) for x = 0, 1, 2, 3 mod 4, even rows; odd rows negated
    const __m256 shiftEven = _mm256_setr_ps(scale, scale, -scale, -scale, scale, scale, -scale, -scale);
    const __m256 shiftOdd = _mm256_sub_ps(_mm256_setzero_ps(), shiftEven);
    const __m256 conjSign = _mm256_setr_ps(0.0f, -0.0f, 0.0f, -0.0f, 0.0f, -0.0f, 0.0f, -0.0f);
    // energies of the rows 0 and P/2 (their own mirrors) and of the others
    // (each bin stands for itself and its mirror, which has the same |A|, |B|)
    __m256 e[2][4];
    for (auto& row : e)
        for (auto& v : row) v = _mm256_setzero_ps();
    float* q = ws.product[0];
    // Q(-k) = conj P0(k) + i conj P1(k): the rows 1 .. P/2 - 1 give the rows
    // P - 1 .. P/2 + 1 too, and their shift is the same, (-1)^(ky + kx) = (-1)^(-ky - kx)
    for (int ky = 0; ky <= P / 2; ++ky)
    {
        const int my = ky == 0 ? 0 : P - ky;
        const bool own = my == ky;
        __m256* acc = e[own ? 0 : 1];
        const float* u0 = ws.spec0[static_cast<std::size_t>(ky) * P];
        const float* u1 = ws.spec1[static_cast<std::size_t>(ky) * P];
        const float* r0 = ws.spec0[static_cast<std::size_t>(my) * P];
        const float* r1 = ws.spec1[static_cast<std::size_t>(my) * P];
        const __m256 shift = (ky & 1) ? shiftOdd : shiftEven;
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
            if (x > 0)
            {
                _mm256_storeu_ps(mirror + 2 * (P - x - 3), _mm256_castpd_ps(_mm256_permute4x64_pd(m, 0x1B)));
            }
            else
            {
                alignas(32) double lanes[4];
                _mm256_store_pd(lanes, m);
                double* d = reinterpret_cast<double*>(mirror);
                d[0] = lanes[0];
                d[P - 1] = lanes[1];
                d[P - 2] = lanes[2];
                d[P - 3] = lanes[3];
            }
        }
    }
    const double e4 = 0.25 / n;
    for (int i = 0; i < 4; ++i) energy[i] = (total(e[0][i]) + 2.0 * total(e[1][i])) * e4;
    fftwf_execute_dft(ws.complexInverse, ws.product, ws.planes);
    const float* v = ws.planes[0];
    for (int i = 0; i < P * P; i += 8)
    {
        const __m256 c0 = _mm256_loadu_ps(v + 2 * i), c1 = _mm256_loadu_ps(v + 2 * i + 8);
        const __m256 re = _mm256_shuffle_ps(c0, c1, _MM_SHUFFLE(2, 0, 2, 0));   // r0 r1 r4 r5 | r2 r3 r6 r7
        const __m256 im = _mm256_shuffle_ps(c0, c1, _MM_SHUFFLE(3, 1, 3, 1));
        _mm256_storeu_ps(plane0 + i, _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(re), 0xD8)));
        _mm256_storeu_ps(plane1 + i, _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(im), 0xD8)));
    }
}
#endif

} // namespace

FftCorrelator::FftCorrelator(int windowSize, Mode mode, bool allowDirect)
:
    windowSize_(windowSize),
    planeSize_(mode == Mode::linear ? 2 * windowSize : windowSize),
    mode_(mode)
{
#ifdef GF_DIRECT8
    direct_ = allowDirect && mode == Mode::circular && windowSize == 8 && haveAvx2Fma();
#else
    (void)allowDirect;
#endif
    pairs_ = mode == Mode::circular && !direct_;
    if (windowSize < 4 || windowSize % 2 != 0)
    {
        throw Error
        (
            "correlation window size " + std::to_string(windowSize)
          + " px must be even and at least 4 px"
        );
    }
}

void FftCorrelator::prepare() const
{
    if (direct_) return;
    Workspace& ws = workspaceFor(planeSize_);   // plans the real transforms
    if (pairs_) ws.makeComplexPlans();
}

void FftCorrelator::correlateRawPair
(
    const float* a0, const float* b0, const float* a1, const float* b1, int stride,
    float* plane0, float* plane1, Energies& e0, Energies& e1
) const
{
    if (!pairs_)
    {
        throw Error("correlateRawPair needs the circular correlation of a transform size");
    }
    Workspace& ws = workspaceFor(planeSize_);
    ws.makeComplexPlans();
    double means[4], energy[4];
#ifdef GF_DIRECT8
    if (ws.P % 4 == 0 && haveAvx2Fma())
    {
        correlatePairAvx2(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy);
    }
    else
#endif
    switch (ws.P)
    {
        case 16: correlatePair<16>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
        case 32: correlatePair<32>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
        case 64: correlatePair<64>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
        default: correlatePair<0>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
    }
    e0.meanA = means[0];
    e0.meanB = means[1];
    e1.meanA = means[2];
    e1.meanB = means[3];
    e0.energyA = energy[0];
    e0.energyB = energy[1];
    e1.energyA = energy[2];
    e1.energyB = energy[3];
}

void FftCorrelator::correlate(const float* a, const float* b, float* plane) const
{
#ifdef GF_DIRECT8
    if (direct_)
    {
        double ma, mb, ea, eb;
        directCircular8(a, 8, b, 8, plane, false, ma, mb, ea, eb);
        return;
    }
#endif
    Workspace& ws = workspaceFor(planeSize_);
    loadWindow(ws, a, windowSize_, windowSize_);
    fftwf_execute_dft_r2c(ws.forward, ws.real, ws.specA);
    loadWindow(ws, b, windowSize_, windowSize_);
    fftwf_execute_dft_r2c(ws.forward, ws.real, ws.specB);
    double energyA, energyB;
    crossCorrelate(ws, plane, energyA, energyB);
}

FftCorrelator::Energies FftCorrelator::correlateRaw
(
    const float* a, int strideA, const float* b, int strideB, float* plane
) const
{
    Energies e;
#ifdef GF_DIRECT8
    if (direct_)
    {
        directCircular8(a, strideA, b, strideB, plane, true, e.meanA, e.meanB, e.energyA, e.energyB);
        return e;
    }
#endif
    Workspace& ws = workspaceFor(planeSize_);
    const int W = windowSize_;
    const int P = ws.P;
    const double n = static_cast<double>(W) * W;
    const double norm = 1.0 / (static_cast<double>(P) * P);
    const bool linear = mode_ == Mode::linear;

    // circular: the windows read in place, no copy (a contiguous window with the
    // plan of the workspace, windows of one image with a plan for its rows)
    fftwf_plan inPlace = nullptr;
    if (!linear && strideA == strideB && planAligned(a) && planAligned(b))
    {
        inPlace = strideA == W ? ws.forward : ws.inPlaceFor(strideA);
    }
    auto transform = [&](const float* w, int stride, fftwf_complex* spec, double& mean)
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
            mean = spec[0][0] / n;
            spec[0][0] = 0.0f;
            spec[0][1] = 0.0f;
        }
    };
    transform(a, strideA, ws.specA, e.meanA);
    transform(b, strideB, ws.specB, e.meanB);
    if (linear)
    {
        // the means were removed before the transform; report them for the flat test
        double sa = 0.0, sb = 0.0;
        for (int y = 0; y < W; ++y)
            for (int x = 0; x < W; ++x)
            {
                sa += a[static_cast<std::size_t>(y) * strideA + x];
                sb += b[static_cast<std::size_t>(y) * strideB + x];
            }
        e.meanA = sa / n;
        e.meanB = sb / n;
    }
    crossCorrelate(ws, plane, e.energyA, e.energyB);
    e.energyA *= norm;
    e.energyB *= norm;
    return e;
}

FftCorrelator::Mode FftCorrelator::modeFromName(const std::string& name)
{
    if (name == "circular") return Mode::circular;
    if (name == "linear") return Mode::linear;
    throw Error("unknown correlation '" + name + "'; valid: circular linear");
}

std::vector<std::string> FftCorrelator::modeNames()
{
    return {"circular", "linear"};
}

} // namespace gf
