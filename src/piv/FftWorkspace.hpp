/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation::Workspace: the buffers and FFTW plans of
    gf::FftCorrelator for one plane size P, one per size per thread
    (workspaceFor, a thread_local cache). The real transforms are planned
    when the workspace is made; the forward plan reading windows in place
    from an image (inPlaceFor) and the complex transforms of the pair
    correlation (makeComplexPlans) on first use. FFTW's planner is not
    thread-safe: every planning call holds plannerMutex(); execution is.

Usage
    gf::fftCorrelation::Workspace& ws = gf::fftCorrelation::workspaceFor(32);
    fftwf_execute_dft_r2c(ws.forward, ws.real, ws.specA);
\*---------------------------------------------------------------------------*/
#pragma once

#include <fftw3.h>

#include <mutex>
#include <vector>

namespace gf
{
namespace fftCorrelation
{

// Plans chosen by FFTW's heuristics, not by timing: FFTW_MEASURE times
// candidate algorithms, and on a loaded machine picks different ones from run
// to run (7 of 8 processes planned 176/88/44/22/10 differently here), whose
// round-off differs, so two runs on the same images gave different vectors
// (issue 17). The estimated plans cost no planning time; the chain's cost
// with them is measured in docs/pivFoam.md.
constexpr unsigned planFlags = FFTW_ESTIMATE;

//- Held by every call into FFTW's planner (allocation, planning, destruction)
std::mutex& plannerMutex();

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

    //- The buffers and the real transforms of a planeSize^2 plane
    explicit Workspace(int planeSize);

    //- The forward plan reading a window in place from an image whose rows are
    //  `rowLength` floats apart (made on first use per row length; the windows
    //  then need no copy). Null when FFTW cannot make one.
    fftwf_plan inPlaceFor(int rowLength);

    //- The buffers and complex transforms of correlateRawPair (once)
    void makeComplexPlans();

    ~Workspace();

    Workspace(const Workspace&) = delete;
    Workspace& operator=(const Workspace&) = delete;
};

//- This thread's workspace for the plane size (made on first use)
Workspace& workspaceFor(int planeSize);

//- FFTW executes a plan on new arrays only with the alignment it was planned
//  with (fftwf_alloc: 0)
inline bool planAligned(const void* p)
{
    return fftwf_alignment_of(static_cast<float*>(const_cast<void*>(p))) == 0;
}

} // namespace fftCorrelation
} // namespace gf
