/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation AVX2 kernels of gf::FftCorrelator, compiled with target
    attributes (x86-64, GCC or Clang: GF_FFT_AVX2_KERNELS is defined) and
    called only when gf::haveAvx2Fma():

        directCircular8     the 8 x 8 circular correlation computed directly,
                            8 lags at a time (faster than three 8 x 8 transforms)
        correlatePairAvx2   fftCorrelation::correlatePair for P a multiple of
                            4, four complex bins per vector

Usage
    #ifdef GF_FFT_AVX2_KERNELS
    if (gf::haveAvx2Fma()) gf::fftCorrelation::directCircular8(a, 8, b, 8, plane, true, ma, mb, ea, eb);
    #endif
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/FftWorkspace.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#define GF_FFT_AVX2_KERNELS 1
#endif

#ifdef GF_FFT_AVX2_KERNELS

namespace gf
{
namespace fftCorrelation
{

//- R(s) = sum_x a(x) b(x + s) of two 8 x 8 windows with the wrap-around, the
//  plane as the transforms make it (zero lag at (4, 4)); with `removeMeans`
//  the means are taken off first (as the zeroed zero-frequency bins do).
//  Means and, like Parseval, the sums of squares about them are returned.
__attribute__((target("avx2,fma")))
void directCircular8
(
    const float* a, int strideA, const float* b, int strideB, float* plane,
    bool removeMeans, double& meanA, double& meanB, double& energyA, double& energyB
);

//- correlatePair (FftPairCorrelation.hpp) for ws.P a multiple of 4
__attribute__((target("avx2,fma")))
void correlatePairAvx2
(
    Workspace& ws, const float* a0, const float* b0, const float* a1, const float* b1,
    int stride, float* plane0, float* plane1, double means[4], double energy[4]
);

} // namespace fftCorrelation
} // namespace gf

#endif
