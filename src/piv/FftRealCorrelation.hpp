/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation: the correlation of one window pair by FFTW's real
    transforms (gf::FftCorrelator::correlate and correlateRaw): a window
    copied into the zero-padded transform input (loadWindow) or read in
    place, its transform (transformWindow), and the product of the two half
    spectra with their energies, shifted and inverted into the plane
    (crossCorrelate).

Usage
    gf::fftCorrelation::Workspace& ws = gf::fftCorrelation::workspaceFor(P);
    gf::fftCorrelation::loadWindow(ws, a, W, W);
    fftwf_execute_dft_r2c(ws.forward, ws.real, ws.specA);
    ... the same for b into ws.specB ...
    double energyA, energyB;
    gf::fftCorrelation::crossCorrelate(ws, plane, energyA, energyB);
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/FftWorkspace.hpp"

namespace gf
{
namespace fftCorrelation
{

//- Copy a window (rows `stride` apart) into the transform input, zero-padded
//  to P; with `subtract` the window mean is removed first (linear mode)
void loadWindow(Workspace& ws, const float* window, int W, int stride, bool subtract = false);

//- The transform of window w (W x W, rows `stride` apart) into spec: with
//  `inPlace` read where it is, otherwise copied by loadWindow (the mean
//  removed first when `linear`). Circular (not `linear`): the mean is the
//  zero-frequency bin over W^2, and that bin is zeroed (the mean removed).
void transformWindow
(
    Workspace& ws, fftwf_plan inPlace, const float* w, int W, int stride, bool linear,
    fftwf_complex* spec, double& mean
);

//- conj(A) B of ws.specA and ws.specB, shifted (zero lag at (P/2, P/2)) and
//  scaled by 1/P^2, inverted into the P x P plane; sumA, sumB: the sums of
//  |F|^2 of the full spectra (Parseval: P^2 times the windows' energies)
void crossCorrelate(Workspace& ws, float* plane, double& sumA, double& sumB);

} // namespace fftCorrelation
} // namespace gf
