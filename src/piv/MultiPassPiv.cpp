/*---------------------------------------------------------------------------*\
Description
    gf::MultiPassPiv (see MultiPassPiv.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/MultiPassPiv.hpp"

#include "caseDict/Error.hpp"
#include "piv/CorrelationPeak.hpp"
#include "piv/DisplacementPredictor.hpp"
#include "piv/FftCorrelator.hpp"
#include "piv/GlobalStdFilter.hpp"
#include "piv/ImageDeformer.hpp"
#include "piv/NormalisedMedianTest.hpp"
#include "piv/OutlierReplacement.hpp"
#include "piv/PeakRatioFilter.hpp"
#include "piv/SubPixelFit.hpp"
#include "piv/WindowExtractor.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace gf
{

namespace
{

//- Cells around zero suppressed by disableAutocorrelation: the correlation peak
//  of 3 px particles is still at 20 % of its height 2 cells out
constexpr int autocorrelationRadius = 2;

//- Texture-free: no fluctuation above float round-off of the mean
bool flat(int W, double mean, double energy)
{
    const double scale = std::max(1e-30, mean * mean);
    return !(energy > 1e-10 * scale * W * W);
}

//- What does not move correlates at zero displacement in pass 1 and, once the images
//  are deformed by the predictor d, at -d: the cells around it set to the plane's lowest
void suppressAutocorrelation(float* plane, int P, double pu, double pv)
{
    float lowest = plane[0];
    for (int c = 0; c < P * P; ++c) lowest = std::min(lowest, plane[c]);
    const int r = autocorrelationRadius;
    const int cx = P / 2 - static_cast<int>(std::lround(pu));
    const int cy = P / 2 - static_cast<int>(std::lround(pv));
    for (int y = std::max(0, cy - r); y <= std::min(P - 1, cy + r); ++y)
        for (int x = std::max(0, cx - r); x <= std::min(P - 1, cx + r); ++x)
            plane[y * P + x] = lowest;
}

//- One correlation pass over a window grid: what every window needs, and the steps
//  from a pair of windows to their vectors
struct Pass
{
    const PivImage& a;
    const PivImage& b;
    const PivMask& mask;
    const DisplacementPredictor& predictor;
    const PivSettings& settings;
    const WindowGrid& grid;
    VectorField& field;
    const FftCorrelator& correlator;
    const SubPixelFit subPixel;
    const int W, P;

    //- A thread's buffers
    struct Scratch
    {
        std::vector<float> wa, wb;
        std::vector<float> planes[2];
    };
    //- Windows 2q and 2q + 1 (2q alone at the end of an odd grid)
    struct Windows
    {
        long ks[2];
        int count;
        double fraction[2] = {0.0, 0.0};
        int x0[2] = {0, 0}, y0[2] = {0, 0};   // window origins
    };

    Scratch scratch() const;
    Windows windows(long q) const;
    const float* origin(const PivImage& image, const Windows& w, int c) const
    {
        return image.row(w.y0[c]) + w.x0[c];
    }
    //- The unmasked windows together (one alone with itself: the same path for every
    //  unmasked window, no second way of transforming them); true for those done
    void correlateUnmasked(const Windows& w, Scratch& s, bool done[2]) const;
    //- A partly masked (or, without pairs, any) window alone
    void correlateOne(const Windows& w, int c, Scratch& s) const;
    //- The window of k from its correlation plane on: texture, peak, sub-pixel
    void finish(long k, float* plane, const FftCorrelator::Energies& e) const;
};


Pass::Scratch Pass::scratch() const
{
    Scratch s;
    s.wa.resize(static_cast<std::size_t>(W) * W);
    s.wb.resize(s.wa.size());
    for (auto& plane : s.planes) plane.resize(static_cast<std::size_t>(P) * P);
    return s;
}


Pass::Windows Pass::windows(long q) const
{
    const long n = static_cast<long>(grid.count());
    Windows w{{2 * q, std::min(2 * q + 1, n - 1)}, 1};
    w.count = w.ks[1] == w.ks[0] ? 1 : 2;
    for (int c = 0; c < w.count; ++c)
    {
        const long k = w.ks[c];
        const int i = static_cast<int>(k % grid.nx), j = static_cast<int>(k / grid.nx);
        w.x0[c] = grid.windowX(i);
        w.y0[c] = grid.windowY(j);
        double pu = 0.0, pv = 0.0;
        predictor.at(grid.centreX(i), grid.centreY(j), pu, pv);
        field.u[k] = pu;
        field.v[k] = pv;
        w.fraction[c] = mask.empty() ? 0.0 : maskedFraction(mask, a.width(), w.x0[c], w.y0[c], W);
    }
    return w;
}


void Pass::correlateUnmasked(const Windows& w, Scratch& s, bool done[2]) const
{
    int together[2], nTogether = 0;
    for (int c = 0; c < w.count && correlator.pairs(); ++c)
    {
        if (w.fraction[c] == 0.0) together[nTogether++] = c;
    }
    if (nTogether == 0)
    {
        return;
    }
    const int c0 = together[0], c1 = together[nTogether - 1];
    FftCorrelator::Energies e[2];
    correlator.correlateRawPair
    (
        origin(a, w, c0), origin(b, w, c0), origin(a, w, c1), origin(b, w, c1),
        a.width(), s.planes[0].data(), s.planes[1].data(), e[0], e[1]
    );
    for (int t = 0; t < nTogether; ++t)
    {
        finish(w.ks[together[t]], s.planes[t].data(), e[t]);
        done[together[t]] = true;
    }
}


void Pass::correlateOne(const Windows& w, int c, Scratch& s) const
{
    const long k = w.ks[c];
    if (w.fraction[c] > settings.maskedFractionLimit)
    {
        field.u[k] = field.v[k] = std::numeric_limits<double>::quiet_NaN();
        field.flag[k] = VectorFlag::masked;
        return;
    }
    FftCorrelator::Energies e;
    if (w.fraction[c] > 0.0)
    {
        // masked pixels must add nothing: explicit mean over the rest, zeros
        const WindowStats sa = extractWindow(a, w.x0[c], w.y0[c], W, mask, s.wa.data());
        const WindowStats sb = extractWindow(b, w.x0[c], w.y0[c], W, mask, s.wb.data());
        e.meanA = sa.mean;
        e.meanB = sb.mean;
        e.energyA = sa.sumSquares;
        e.energyB = sb.sumSquares;
        correlator.correlate(s.wa.data(), s.wb.data(), s.planes[c].data());
    }
    else
    {
        e = correlator.correlateRaw(origin(a, w, c), a.width(), origin(b, w, c), b.width(),
                                    s.planes[c].data());
    }
    finish(k, s.planes[c].data(), e);
}


void Pass::finish(long k, float* plane, const FftCorrelator::Energies& e) const
{
    if (flat(W, e.meanA, e.energyA) || flat(W, e.meanB, e.energyB))
    {
        field.flag[k] = VectorFlag::rejected;
        return;
    }
    const double pu = field.u[k], pv = field.v[k];
    if (settings.disableAutocorrelation)
    {
        suppressAutocorrelation(plane, P, pu, pv);
    }
    const CorrelationPeak peak = CorrelationPeak::find(plane, P);
    field.peakRatio[k] = peak.peakRatio();
    field.correlation[k] = peak.value / std::sqrt(e.energyA * e.energyB);
    if (peak.onBorder)
    {
        field.flag[k] = VectorFlag::rejected;
        return;
    }
    const SubPixelResult sp = subPixel.fit(plane, P, peak);
    const double u = pu + (peak.ix - P / 2) + sp.dx;
    const double v = pv + (peak.iy - P / 2) + sp.dy;
    if (!std::isfinite(u) || !std::isfinite(v))
    {
        field.flag[k] = VectorFlag::rejected;
        return;
    }
    field.u[k] = u;
    field.v[k] = v;
}

} // namespace

MultiPassPiv::MultiPassPiv(const PivSettings& settings)
:
    settings_(settings)
{
    settings_.check();
}

VectorField MultiPassPiv::correlatePass
(
    const PivImage& a, const PivImage& b, const PivMask& mask, int windowSize,
    const DisplacementPredictor& predictor
) const
{
    const WindowGrid grid = WindowGrid::make(a.width(), a.height(), windowSize, settings_.overlap);
    VectorField field(grid);
    const FftCorrelator correlator(windowSize, settings_.correlation);
    const Pass pass{a, b, mask, predictor, settings_, grid, field, correlator,
                    SubPixelFit(settings_.subPixel), windowSize, correlator.planeSize()};
    const long n = static_cast<long>(grid.count());

    #pragma omp parallel
    {
        Pass::Scratch scratch = pass.scratch();
        correlator.prepare();
        // Windows two at a time: unmasked windows are correlated together
        // (FftCorrelator::correlateRawPair), partly masked ones one by one
        #pragma omp for schedule(static)
        for (long q = 0; q < (n + 1) / 2; ++q)
        {
            const Pass::Windows w = pass.windows(q);
            bool done[2] = {false, false};
            pass.correlateUnmasked(w, scratch, done);
            for (int c = 0; c < w.count; ++c)
            {
                if (!done[c]) pass.correlateOne(w, c, scratch);
            }
        }
    }
    return field;
}

void MultiPassPiv::planTransforms() const
{
    for (int windowSize : settings_.windowSizes)
    {
        const FftCorrelator correlator(windowSize, settings_.correlation);
        #pragma omp parallel
        correlator.prepare();
    }
}

void MultiPassPiv::validate(VectorField& field) const
{
    if (settings_.medianTest)
    {
        NormalisedMedianTest
        (
            settings_.medianThreshold, settings_.medianEpsilon, settings_.medianNeighbourhood
        ).apply(field);
    }
    GlobalStdFilter(settings_.stdThreshold).apply(field);
    PeakRatioFilter(settings_.peakRatioThreshold).apply(field);
    OutlierReplacement().apply(field);
}

VectorField MultiPassPiv::process(const PivImage& a, const PivImage& b, const PivMask& mask)
{
    if (a.width() != b.width() || a.height() != b.height())
    {
        throw Error
        (
            "the images of a pair differ in size: " + std::to_string(a.width()) + "x"
          + std::to_string(a.height()) + " and " + std::to_string(b.width()) + "x"
          + std::to_string(b.height()) + " px"
        );
    }
    if (!mask.empty() && mask.size() != a.size())
    {
        throw Error("the mask does not have the size of the images");
    }
    settings_.check(a.width(), a.height());
    passFields_.clear();

    const ImageDeformer deformer(settings_.interpolation);
    const double fa = settings_.symmetricDeformation ? -0.5 : 0.0;
    const double fb = settings_.symmetricDeformation ? 0.5 : 1.0;
    // the interpolation's view of A and B (B-spline coefficients), made once per
    // pair; the deformed images are buffers kept from pair to pair
    PivImage preparedA, preparedB;
    DisplacementPredictor predictor;
    for (std::size_t p = 0; p < settings_.windowSizes.size(); ++p)
    {
        VectorField field;
        if (predictor.zero())
        {
            field = correlatePass(a, b, mask, settings_.windowSizes[p], predictor);
        }
        else
        {
            if (preparedB.empty()) preparedB = deformer.prepare(b);
            deformer.deformPrepared(preparedB, predictor, fb, deformedB_);
            if (fa != 0.0)
            {
                if (preparedA.empty()) preparedA = deformer.prepare(a);
                deformer.deformPrepared(preparedA, predictor, fa, deformedA_);
                field = correlatePass(deformedA_, deformedB_, mask, settings_.windowSizes[p], predictor);
            }
            else
            {
                field = correlatePass(a, deformedB_, mask, settings_.windowSizes[p], predictor);
            }
        }
        const bool last = p + 1 == settings_.windowSizes.size();
        if (!last || settings_.validateLastPass) validate(field);
        if (!last)
        {
            predictor = DisplacementPredictor(field);
        }
        passFields_.push_back(std::move(field));
    }
    return passFields_.back();
}

} // namespace gf
