/*---------------------------------------------------------------------------*\
Description
    gf::FftCorrelator (see FftCorrelator.hpp): the mode and the path of each
    call. The steps live in gf::fftCorrelation:
        FftWorkspace        buffers and plans, one per plane size per thread
        FftRealCorrelation  one window pair by real transforms
        FftPairCorrelation  two window pairs by complex transforms
        FftAvx2Kernels      the direct 8 px correlation and the AVX2 pair product
\*---------------------------------------------------------------------------*/
#include "piv/FftCorrelator.hpp"

#include "caseDict/Error.hpp"
#include "piv/CpuFeatures.hpp"
#include "piv/FftAvx2Kernels.hpp"
#include "piv/FftPairCorrelation.hpp"
#include "piv/FftRealCorrelation.hpp"

namespace gf
{

using namespace fftCorrelation;

namespace
{

//- The means of two W x W windows (rows strideA, strideB floats apart)
void windowMeans
(
    const float* a, int strideA, const float* b, int strideB, int W, double& meanA, double& meanB
)
{
    const double n = static_cast<double>(W) * W;
    double sa = 0.0, sb = 0.0;
    for (int y = 0; y < W; ++y)
        for (int x = 0; x < W; ++x)
        {
            sa += a[static_cast<std::size_t>(y) * strideA + x];
            sb += b[static_cast<std::size_t>(y) * strideB + x];
        }
    meanA = sa / n;
    meanB = sb / n;
}

//- circular: the forward plan that reads both windows in place, no copy (a
//  contiguous window with the plan of the workspace, windows of one image
//  with a plan for its rows); null when they must be copied
fftwf_plan inPlacePlan(Workspace& ws, const float* a, int strideA, const float* b, int strideB, int W)
{
    if (strideA != strideB || !planAligned(a) || !planAligned(b)) return nullptr;
    return strideA == W ? ws.forward : ws.inPlaceFor(strideA);
}

} // namespace


FftCorrelator::FftCorrelator(int windowSize, Mode mode, bool allowDirect)
:
    windowSize_(windowSize),
    planeSize_(mode == Mode::linear ? 2 * windowSize : windowSize),
    mode_(mode)
{
#ifdef GF_FFT_AVX2_KERNELS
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
    correlatePair(ws, a0, b0, a1, b1, stride, plane0, plane1, means, energy);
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
#ifdef GF_FFT_AVX2_KERNELS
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
#ifdef GF_FFT_AVX2_KERNELS
    if (direct_)
    {
        directCircular8(a, strideA, b, strideB, plane, true, e.meanA, e.meanB, e.energyA, e.energyB);
        return e;
    }
#endif
    Workspace& ws = workspaceFor(planeSize_);
    const int W = windowSize_;
    const bool linear = mode_ == Mode::linear;
    const fftwf_plan inPlace = linear ? nullptr : inPlacePlan(ws, a, strideA, b, strideB, W);
    transformWindow(ws, inPlace, a, W, strideA, linear, ws.specA, e.meanA);
    transformWindow(ws, inPlace, b, W, strideB, linear, ws.specB, e.meanB);
    // linear: the means were removed before the transform; reported for the flat test
    if (linear) windowMeans(a, strideA, b, strideB, W, e.meanA, e.meanB);
    crossCorrelate(ws, plane, e.energyA, e.energyB);
    const double norm = 1.0 / (static_cast<double>(ws.P) * ws.P);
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
