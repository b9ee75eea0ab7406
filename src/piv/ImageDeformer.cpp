/*---------------------------------------------------------------------------*\
Description
    gf::ImageDeformer (see ImageDeformer.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/ImageDeformer.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gf
{

namespace
{

inline float bilinear(const PivImage& in, float x, float y)
{
    const int w = in.width(), h = in.height();
    x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
    int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    x0 = std::min(x0, w - 2 < 0 ? 0 : w - 2);
    y0 = std::min(y0, h - 2 < 0 ? 0 : h - 2);
    const float fx = x - x0, fy = y - y0;
    const float* r0 = in.row(y0) + x0;
    const float* r1 = in.row(std::min(y0 + 1, h - 1)) + x0;
    const int dx = (w > 1) ? 1 : 0;
    const float top = r0[0] + fx * (r0[dx] - r0[0]);
    const float bottom = r1[0] + fx * (r1[dx] - r1[0]);
    return top + fy * (bottom - top);
}

inline void cubicWeights(float t, float w[4])
{
    constexpr float a = -0.5f;   // Keys 1981
    const float t2 = t * t, t3 = t2 * t;
    w[0] = a * (t3 - 2 * t2 + t);
    w[1] = (a + 2) * t3 - (a + 3) * t2 + 1;
    w[2] = -(a + 2) * t3 + (2 * a + 3) * t2 - a * t;
    w[3] = -a * (t3 - t2);
}

//- Cubic B-spline coefficients of an image (Unser 1999: pole sqrt(3) - 2,
//  mirror boundaries), so that the spline interpolates the pixels exactly.
//  Rows are filtered one by one; columns all at once, row after row, so
//  that memory is read in order.
PivImage splineCoefficients(const PivImage& in)
{
    const double z = std::sqrt(3.0) - 2.0;
    const double lambda = (1.0 - z) * (1.0 - 1.0 / z);
    const int w = in.width(), h = in.height();
    PivImage c(w, h);
    // rows
    #pragma omp parallel
    {
        std::vector<double> s(w);
        #pragma omp for schedule(static)
        for (int y = 0; y < h; ++y)
        {
            const float* src = in.row(y);
            for (int k = 0; k < w; ++k) s[k] = src[k] * lambda;
            if (w > 1)
            {
                const int horizon = std::min(w, 30);
                double sum = s[0], zk = z;
                for (int k = 1; k < horizon; ++k) { sum += zk * s[k]; zk *= z; }
                s[0] = sum;
                for (int k = 1; k < w; ++k) s[k] += z * s[k - 1];
                s[w - 1] = (z / (z * z - 1.0)) * (s[w - 1] + z * s[w - 2]);
                for (int k = w - 2; k >= 0; --k) s[k] = z * (s[k + 1] - s[k]);
            }
            float* dst = c.row(y);
            for (int k = 0; k < w; ++k) dst[k] = static_cast<float>(s[k]);
        }
    }
    if (h < 2) return c;
    // columns: the same recursions with whole rows as the running state, in
    // column strips so that each thread owns its columns
    #pragma omp parallel
    {
        std::vector<double> buffer(static_cast<std::size_t>(h) * 64);
        #pragma omp for schedule(static)
        for (int x0 = 0; x0 < w; x0 += 64)
        {
            const int nx = std::min(64, w - x0);
            auto at = [&](int y, int i) -> double& { return buffer[static_cast<std::size_t>(y) * 64 + i]; };
            for (int y = 0; y < h; ++y)
            {
                const float* r = c.row(y) + x0;
                for (int i = 0; i < nx; ++i) at(y, i) = r[i] * lambda;
            }
            const int horizon = std::min(h, 30);
            double zk = z;
            for (int k = 1; k < horizon; ++k)
            {
                for (int i = 0; i < nx; ++i) at(0, i) += zk * at(k, i);
                zk *= z;
            }
            for (int y = 1; y < h; ++y)
                for (int i = 0; i < nx; ++i) at(y, i) += z * at(y - 1, i);
            for (int i = 0; i < nx; ++i)
                at(h - 1, i) = (z / (z * z - 1.0)) * (at(h - 1, i) + z * at(h - 2, i));
            for (int y = h - 2; y >= 0; --y)
                for (int i = 0; i < nx; ++i) at(y, i) = z * (at(y + 1, i) - at(y, i));
            for (int y = 0; y < h; ++y)
            {
                float* r = c.row(y) + x0;
                for (int i = 0; i < nx; ++i) r[i] = static_cast<float>(at(y, i));
            }
        }
    }
    return c;
}

inline void splineWeights(float t, float w[4])
{
    constexpr float sixth = 1.0f / 6.0f;
    const float t2 = t * t, t3 = t2 * t, u = 1.0f - t;
    w[0] = u * u * u * sixth;
    w[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) * sixth;
    w[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) * sixth;
    w[3] = t3 * sixth;
}

inline int mirror(int k, int n)
{
    if (n == 1) return 0;
    while (k < 0 || k >= n)
    {
        if (k < 0) k = -k;
        if (k >= n) k = 2 * n - 2 - k;
    }
    return k;
}

//- Evaluate the spline of coefficients `c` at (x, y)
inline float spline(const PivImage& c, float x, float y)
{
    const int w = c.width(), h = c.height();
    x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
    const int x0 = std::min(static_cast<int>(x), w - 1);
    const int y0 = std::min(static_cast<int>(y), h - 1);
    float wx[4], wy[4];
    splineWeights(x - x0, wx);
    splineWeights(y - y0, wy);
    if (x0 >= 1 && y0 >= 1 && x0 + 2 < w && y0 + 2 < h)
    {
        const float* r = c.row(y0 - 1) + (x0 - 1);
        float sum = 0.0f;
        for (int m = 0; m < 4; ++m, r += w)
        {
            sum += wy[m] * (wx[0] * r[0] + wx[1] * r[1] + wx[2] * r[2] + wx[3] * r[3]);
        }
        return sum;
    }
    int xs[4];
    for (int k = 0; k < 4; ++k) xs[k] = mirror(x0 - 1 + k, w);
    float sum = 0.0f;
    for (int m = 0; m < 4; ++m)
    {
        const float* r = c.row(mirror(y0 - 1 + m, h));
        sum += wy[m] * (wx[0] * r[xs[0]] + wx[1] * r[xs[1]] + wx[2] * r[xs[2]] + wx[3] * r[xs[3]]);
    }
    return sum;
}

inline float bicubic(const PivImage& in, float x, float y)
{
    const int w = in.width(), h = in.height();
    x = std::clamp(x, 0.0f, static_cast<float>(w - 1));
    y = std::clamp(y, 0.0f, static_cast<float>(h - 1));
    const int x0 = std::min(static_cast<int>(x), w - 1);
    const int y0 = std::min(static_cast<int>(y), h - 1);
    float wx[4], wy[4];
    cubicWeights(x - x0, wx);
    cubicWeights(y - y0, wy);
    int xs[4];
    for (int k = 0; k < 4; ++k) xs[k] = std::clamp(x0 - 1 + k, 0, w - 1);
    float sum = 0.0f;
    for (int m = 0; m < 4; ++m)
    {
        const float* r = in.row(std::clamp(y0 - 1 + m, 0, h - 1));
        sum += wy[m] * (wx[0] * r[xs[0]] + wx[1] * r[xs[1]] + wx[2] * r[xs[2]] + wx[3] * r[xs[3]]);
    }
    return sum;
}

} // namespace

float ImageDeformer::sample(const PivImage& in, double x, double y) const
{
    const float fx = static_cast<float>(x), fy = static_cast<float>(y);
    switch (method_)
    {
        case Interpolation::bicubic: return bicubic(in, fx, fy);
        case Interpolation::spline: return spline(splineCoefficients(in), fx, fy);
        default: return bilinear(in, fx, fy);
    }
}

PivImage ImageDeformer::prepare(const PivImage& in) const
{
    return method_ == Interpolation::spline ? splineCoefficients(in) : in;
}

PivImage ImageDeformer::deform
(
    const PivImage& in, const PivImage& du, const PivImage& dv, double fraction
) const
{
    return deformPrepared(prepare(in), du, dv, fraction);
}

PivImage ImageDeformer::deformPrepared
(
    const PivImage& source, const PivImage& du, const PivImage& dv, double fraction
) const
{
    const int w = source.width(), h = source.height();
    PivImage out(w, h);
    const float f = static_cast<float>(fraction);
    auto resample = [&](auto kernel)
    {
        #pragma omp parallel for schedule(static)
        for (int y = 0; y < h; ++y)
        {
            const float* ru = du.row(y);
            const float* rv = dv.row(y);
            float* ro = out.row(y);
            for (int x = 0; x < w; ++x)
            {
                ro[x] = kernel(source, x + f * ru[x], y + f * rv[x]);
            }
        }
    };
    switch (method_)
    {
        case Interpolation::spline:
            resample([](const PivImage& c, float x, float y) { return spline(c, x, y); });
            break;
        case Interpolation::bicubic:
            resample([](const PivImage& c, float x, float y) { return bicubic(c, x, y); });
            break;
        case Interpolation::bilinear:
            resample([](const PivImage& c, float x, float y) { return bilinear(c, x, y); });
            break;
    }
    return out;
}

ImageDeformer::Interpolation ImageDeformer::interpolationFromName(const std::string& name)
{
    if (name == "bilinear") return Interpolation::bilinear;
    if (name == "bicubic") return Interpolation::bicubic;
    if (name == "spline") return Interpolation::spline;
    throw Error
    (
        "unknown deformation interpolation '" + name + "'; valid: bicubic bilinear spline"
    );
}

std::vector<std::string> ImageDeformer::interpolationNames()
{
    return {"bicubic", "bilinear", "spline"};
}

} // namespace gf
