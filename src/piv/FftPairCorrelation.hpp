/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation: two window pairs (a0, b0) and (a1, b1) correlated at
    once (gf::FftCorrelator::correlateRawPair, circular): the real windows
    of each pair are one complex transform of a + i b, and the two products
    one complex inverse of P0 + i P1. correlatePair takes the AVX2 kernel
    (FftAvx2Kernels.hpp) when the processor has it and P is a multiple of 4,
    the portable steps otherwise: packWindows, the forward transforms,
    takeMeans, combinePair (the products and energies), the inverse,
    unpackPlanes.

Usage
    gf::fftCorrelation::Workspace& ws = gf::fftCorrelation::workspaceFor(P);
    ws.makeComplexPlans();
    double means[4], energy[4];   // a0, b0, a1, b1
    gf::fftCorrelation::correlatePair(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/FftWorkspace.hpp"

namespace gf
{
namespace fftCorrelation
{

//- Planes R0, R1 of the pairs (a0, b0), (a1, b1) (P x P windows, rows `stride`
//  apart; needs ws.makeComplexPlans()); means and energies of a0, b0, a1, b1
void correlatePair
(
    Workspace& ws, const float* a0, const float* b0, const float* a1, const float* b1,
    int stride, float* plane0, float* plane1, double means[4], double energy[4]
);

//- The means of a0, b0, a1, b1 from the zero-frequency bins of the transforms
//  ws.spec0, ws.spec1 of a0 + i b0 and a1 + i b1, and those bins zeroed (the
//  means removed)
void takeMeans(Workspace& ws, double means[4]);

} // namespace fftCorrelation
} // namespace gf
