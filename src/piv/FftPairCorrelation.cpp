/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation pair correlation (see FftPairCorrelation.hpp). `Size`
    template arguments are the plane size when known at compile time (16,
    32, 64), 0 otherwise.
\*---------------------------------------------------------------------------*/
#include "piv/FftPairCorrelation.hpp"

#include "piv/CpuFeatures.hpp"
#include "piv/FftAvx2Kernels.hpp"

#include <cstddef>

namespace gf
{
namespace fftCorrelation
{

namespace
{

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

//- The row r (P complex values) mirrored: m(x) = r(-x), indices mod P
template<int Size>
void mirrorRow(const float* r, int size, float* m)
{
    const int P = Size ? Size : size;
    for (int x = 0; x < P; ++x)
    {
        const int mx = x == 0 ? 0 : P - x;
        m[2 * x] = r[2 * mx];
        m[2 * x + 1] = r[2 * mx + 1];
    }
}

//- Row ky of P0 + i P1 into `out` from the rows u = Z(ky, x) of both
//  transforms and their mirrors m = Z(-ky, -x); the row's sums of |A0|^2,
//  |B0|^2, |A1|^2, |B1|^2 into e
template<int Size>
void combineRow
(
    const float* u0, const float* u1, const float* m0, const float* m1, int ky, int size,
    float scale, float* out, float e[4]
)
{
    const int P = Size ? Size : size;
    const float half = 0.5f;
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
    e[0] = ea0;
    e[1] = eb0;
    e[2] = ea1;
    e[3] = eb1;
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
    const float scale = 1.0f / (static_cast<float>(P) * P);
    float* q = ws.product[0];
    double sums[4] = {0, 0, 0, 0};
    float* m0 = ws.mirrored.data();
    float* m1 = m0 + 2 * P;
    for (int ky = 0; ky < P; ++ky)
    {
        const int my = ky == 0 ? 0 : P - ky;
        mirrorRow<Size>(ws.spec0[static_cast<std::size_t>(my) * P], P, m0);
        mirrorRow<Size>(ws.spec1[static_cast<std::size_t>(my) * P], P, m1);
        float e[4];
        combineRow<Size>
        (
            ws.spec0[static_cast<std::size_t>(ky) * P], ws.spec1[static_cast<std::size_t>(ky) * P],
            m0, m1, ky, P, scale, q + 2 * static_cast<std::size_t>(ky) * P, e
        );
        for (int i = 0; i < 4; ++i) sums[i] += e[i];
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

} // namespace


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

void correlatePair
(
    Workspace& ws, const float* a0, const float* b0, const float* a1, const float* b1,
    int stride, float* plane0, float* plane1, double means[4], double energy[4]
)
{
#ifdef GF_FFT_AVX2_KERNELS
    if (ws.P % 4 == 0 && haveAvx2Fma())
    {
        correlatePairAvx2(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy);
        return;
    }
#endif
    switch (ws.P)
    {
        case 16: correlatePair<16>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
        case 32: correlatePair<32>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
        case 64: correlatePair<64>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
        default: correlatePair<0>(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy); break;
    }
}

} // namespace fftCorrelation
} // namespace gf
