/*---------------------------------------------------------------------------*\
Description
    gf::FftCorrelator (see FftCorrelator.hpp). One workspace (buffers and
    plans) per plane size per thread, held in a thread_local cache.
\*---------------------------------------------------------------------------*/
#include "piv/FftCorrelator.hpp"

#include "caseDict/Error.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>

namespace gf
{

namespace
{

std::mutex& plannerMutex()
{
    static std::mutex m;
    return m;
}

struct Workspace
{
    int P = 0;
    int nc = 0;                      // complex columns: P/2 + 1
    float* real = nullptr;
    fftwf_complex* specA = nullptr;
    fftwf_complex* specB = nullptr;
    fftwf_plan forward = nullptr;    // real -> specA
    fftwf_plan inverse = nullptr;    // specA -> real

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
        forward = fftwf_plan_dft_r2c_2d(P, P, real, specA, FFTW_MEASURE);
        inverse = fftwf_plan_dft_c2r_2d(P, P, specA, real, FFTW_MEASURE);
        if (!forward || !inverse)
        {
            throw Error("FFTW could not plan a " + std::to_string(P) + "^2 transform");
        }
    }

    ~Workspace()
    {
        std::lock_guard<std::mutex> lock(plannerMutex());
        fftwf_destroy_plan(forward);
        fftwf_destroy_plan(inverse);
        fftwf_free(real);
        fftwf_free(specA);
        fftwf_free(specB);
    }

    Workspace(const Workspace&) = delete;
    Workspace& operator=(const Workspace&) = delete;
};

Workspace& workspaceFor(int planeSize)
{
    thread_local std::map<int, std::unique_ptr<Workspace>> cache;
    auto it = cache.find(planeSize);
    if (it == cache.end())
    {
        it = cache.emplace(planeSize, std::make_unique<Workspace>(planeSize)).first;
    }
    return *it->second;
}

//- Copy a window (rows `stride` apart) into the transform input, zero-padded
//  to P; with `subtract` the window mean is removed first (linear mode)
void loadWindow(Workspace& ws, const float* window, int W, int stride, bool subtract = false)
{
    const int P = ws.P;
    if (P != W) std::fill(ws.real, ws.real + static_cast<std::size_t>(P) * P, 0.0f);
    // a plain loop: for 8-32 floats a memcpy call per row costs more than the copy
    for (int y = 0; y < W; ++y)
    {
        const float* src = window + static_cast<std::size_t>(y) * stride;
        float* dst = ws.real + static_cast<std::size_t>(y) * P;
        for (int x = 0; x < W; ++x) dst[x] = src[x];
    }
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

//- Sum of |F|^2 over a half spectrum (columns 0 and P/2 once, others twice)
double spectrumEnergy(const fftwf_complex* spec, int P, int nc)
{
    double total = 0.0;
    for (int y = 0; y < P; ++y)
    {
        const fftwf_complex* row = spec + static_cast<std::size_t>(y) * nc;
        double inner = 0.0;
        for (int x = 1; x < nc - 1; ++x) inner += row[x][0] * row[x][0] + row[x][1] * row[x][1];
        const double edge = row[0][0] * row[0][0] + row[0][1] * row[0][1]
                          + row[nc - 1][0] * row[nc - 1][0] + row[nc - 1][1] * row[nc - 1][1];
        total += 2.0 * inner + edge;
    }
    return total;
}

//- conj(A) B into A, inverse transform, fftshift into the plane
void crossCorrelate(Workspace& ws, float* plane)
{
    const int P = ws.P;
    const std::size_t nSpec = static_cast<std::size_t>(P) * ws.nc;
    for (std::size_t k = 0; k < nSpec; ++k)
    {
        const float ar = ws.specA[k][0], ai = ws.specA[k][1];
        const float br = ws.specB[k][0], bi = ws.specB[k][1];
        ws.specA[k][0] = ar * br + ai * bi;
        ws.specA[k][1] = ar * bi - ai * br;
    }
    fftwf_execute_dft_c2r(ws.inverse, ws.specA, ws.real);

    // fftshift, undoing FFTW's factor P^2
    const float scale = 1.0f / (static_cast<float>(P) * P);
    const int h = P / 2;
    for (int y = 0; y < P; ++y)
    {
        const int sy = (y + h) % P;
        const float* src = ws.real + static_cast<std::size_t>(y) * P;
        float* dst = plane + static_cast<std::size_t>(sy) * P;
        for (int x = 0; x < h; ++x) dst[x + h] = src[x] * scale;
        for (int x = h; x < P; ++x) dst[x - h] = src[x] * scale;
    }
}

} // namespace

FftCorrelator::FftCorrelator(int windowSize, Mode mode)
:
    windowSize_(windowSize),
    planeSize_(mode == Mode::linear ? 2 * windowSize : windowSize),
    mode_(mode)
{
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
    workspaceFor(planeSize_);
}

void FftCorrelator::correlate(const float* a, const float* b, float* plane) const
{
    Workspace& ws = workspaceFor(planeSize_);
    loadWindow(ws, a, windowSize_, windowSize_);
    fftwf_execute_dft_r2c(ws.forward, ws.real, ws.specA);
    loadWindow(ws, b, windowSize_, windowSize_);
    fftwf_execute_dft_r2c(ws.forward, ws.real, ws.specB);
    crossCorrelate(ws, plane);
}

FftCorrelator::Energies FftCorrelator::correlateRaw
(
    const float* a, int strideA, const float* b, int strideB, float* plane
) const
{
    Workspace& ws = workspaceFor(planeSize_);
    const int W = windowSize_;
    const int P = ws.P;
    const double n = static_cast<double>(W) * W;
    const double norm = 1.0 / (static_cast<double>(P) * P);
    const bool linear = mode_ == Mode::linear;
    Energies e;

    auto transform = [&](const float* w, int stride, fftwf_complex* spec, double& mean, double& energy)
    {
        loadWindow(ws, w, W, stride, linear);
        fftwf_execute_dft_r2c(ws.forward, ws.real, spec);
        if (!linear)
        {
            mean = spec[0][0] / n;
            spec[0][0] = 0.0f;
            spec[0][1] = 0.0f;
        }
        energy = spectrumEnergy(spec, P, ws.nc) * norm;
    };
    transform(a, strideA, ws.specA, e.meanA, e.energyA);
    transform(b, strideB, ws.specB, e.meanB, e.energyB);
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
    crossCorrelate(ws, plane);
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
