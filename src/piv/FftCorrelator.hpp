/*---------------------------------------------------------------------------*\
Description
    gf::FftCorrelator: cross-correlation of two interrogation windows through
    FFTW single-precision real-to-complex transforms,
        R(s) = sum_x a(x) b(x + s) = IFFT( conj(FFT a) . FFT b ),
    so the peak sits at the displacement of b relative to a.

    Modes (run-time selection by keyword):
        circular   window size P = W (periodic wrap-around; PIVlab's default)
        linear     windows zero-padded to P = 2W (no wrap-around)

    The plane is P x P, row-major, zero displacement at index (P/2, P/2).
    Plans are made once per plane size and per thread (FFTW's planner is
    serialised by a mutex; execution is thread-safe), and reused. Windows
    read in place from an image (correlateRaw, circular) are transformed
    there, with a plan for the image's row length, without a copy. The 8 px
    circular correlation is computed directly instead (AVX2, 8 lags at a
    time; faster than three 8 x 8 transforms), unless allowDirect is false or
    the processor has no AVX2.

    Two windows at once (correlateRawPair, circular): the real windows a and
    b of each are one complex transform of a + i b (A and B are its
    Hermitian and anti-Hermitian parts), and the two products are one complex
    inverse of P0 + i P1 (both correlations are real): two correlations for
    three complex transforms instead of six real ones. FFTW's complex
    transforms of these sizes are vectorised and its real ones much less:
    the three complex transforms take 0.31-0.36 of the time of the six real
    ones for 16-64 px here (bench/piv/fftFloor prints both).

Usage
    gf::FftCorrelator corr(32, gf::FftCorrelator::Mode::circular);
    std::vector<float> plane(corr.planeSize() * corr.planeSize());
    corr.correlate(windowA, windowB, plane.data());   // W*W floats each
\*---------------------------------------------------------------------------*/
#pragma once

#include <string>
#include <vector>

namespace gf
{

class FftCorrelator
{
public:
    enum class Mode { circular, linear };

    //- allowDirect: an 8 px circular correlation is computed directly (AVX2,
    //  when the processor has it), which is faster than the transforms; the
    //  same plane within float rounding. false: always the transforms.
    FftCorrelator(int windowSize, Mode mode = Mode::circular, bool allowDirect = true);

    int windowSize() const { return windowSize_; }
    int planeSize() const { return planeSize_; }
    Mode mode() const { return mode_; }

    //- a, b: windowSize^2 floats (mean already removed); plane: planeSize^2 floats
    void correlate(const float* a, const float* b, float* plane) const;

    //- Means and energies (sum of squares about the mean) of the two windows
    struct Energies { double meanA = 0, meanB = 0, energyA = 0, energyB = 0; };

    //- Raw windows read in place (row `stride` floats apart); the means are
    //  removed in the transform (the zero-frequency bins; explicitly for the
    //  linear mode) and the energies come from Parseval's theorem, so that no
    //  copy or pass over the pixels is needed besides the transform's input
    Energies correlateRaw
    (
        const float* a, int strideA, const float* b, int strideB, float* plane
    ) const;

    //- Whether correlateRawPair can be used (circular, not the direct 8 px)
    bool pairs() const { return pairs_; }

    //- Two window pairs (a0, b0) and (a1, b1) read in place, rows `stride`
    //  floats apart: planes, means and energies as two correlateRaw calls,
    //  within float rounding; requires pairs()
    void correlateRawPair
    (
        const float* a0, const float* b0, const float* a1, const float* b1, int stride,
        float* plane0, float* plane1, Energies& e0, Energies& e1
    ) const;

    static Mode modeFromName(const std::string& name);
    static std::vector<std::string> modeNames();   //!< sorted

    //- Plan the transforms for this size on the calling thread now (optional):
    //  the complex ones of correlateRawPair when pairs(), the real ones
    //  otherwise (correlateRaw makes its plan for windows read in place from an
    //  image on first use)
    void prepare() const;

private:
    int windowSize_;
    int planeSize_;
    Mode mode_;
    bool direct_ = false;
    bool pairs_ = false;
};

} // namespace gf
