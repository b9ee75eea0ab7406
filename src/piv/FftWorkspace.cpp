/*---------------------------------------------------------------------------*\
Description
    gf::fftCorrelation::Workspace (see FftWorkspace.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/FftWorkspace.hpp"

#include "caseDict/Error.hpp"

#include <map>
#include <memory>
#include <string>

namespace gf
{
namespace fftCorrelation
{

namespace
{

//- "FFTW could not <verb> a P^2 <object>"
[[noreturn]] void fftwFailed(const std::string& verb, int P, const std::string& object)
{
    throw Error("FFTW could not " + verb + " a " + std::to_string(P) + "^2 " + object);
}

} // namespace


std::mutex& plannerMutex()
{
    static std::mutex m;
    return m;
}

Workspace::Workspace(int planeSize)
:
    P(planeSize), nc(planeSize / 2 + 1)
{
    std::lock_guard<std::mutex> lock(plannerMutex());
    real = fftwf_alloc_real(static_cast<std::size_t>(P) * P);
    specA = fftwf_alloc_complex(static_cast<std::size_t>(P) * nc);
    specB = fftwf_alloc_complex(static_cast<std::size_t>(P) * nc);
    if (!real || !specA || !specB) fftwFailed("allocate", P, "workspace");
    forward = fftwf_plan_dft_r2c_2d(P, P, real, specA, planFlags);
    inverse = fftwf_plan_dft_c2r_2d(P, P, specA, real, planFlags);
    if (!forward || !inverse) fftwFailed("plan", P, "transform");
}

fftwf_plan Workspace::inPlaceFor(int rowLength)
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

void Workspace::makeComplexPlans()
{
    if (complexForward) return;
    std::lock_guard<std::mutex> lock(plannerMutex());
    const std::size_t n = static_cast<std::size_t>(P) * P;
    for (fftwf_complex** b : {&packed, &spec0, &spec1, &product, &planes})
    {
        *b = fftwf_alloc_complex(n);
        if (!*b) fftwFailed("allocate", P, "workspace");
    }
    mirrored.assign(4 * static_cast<std::size_t>(P), 0.0f);
    complexForward = fftwf_plan_dft_2d(P, P, packed, spec0, FFTW_FORWARD, planFlags);
    complexInverse = fftwf_plan_dft_2d(P, P, product, planes, FFTW_BACKWARD, planFlags);
    if (!complexForward || !complexInverse) fftwFailed("plan", P, "complex transform");
}

Workspace::~Workspace()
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

} // namespace fftCorrelation
} // namespace gf
