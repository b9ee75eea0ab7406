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
//  mirror boundaries), so that the spline interpolates the pixels exactly
PivImage splineCoefficients(const PivImage& in)
{
    PivImage c = in;
    const double z = std::sqrt(3.0) - 2.0;
    auto filterLine = [z](float* line, int n, int stride)
    {
        if (n < 2) return;
        const double lambda = (1.0 - z) * (1.0 - 1.0 / z);
        std::vector<double> s(n);
        for (int k = 0; k < n; ++k) s[k] = line[k * stride] * lambda;
        // causal initialisation, truncated sum (|z|^k below float precision)
        const int horizon = std::min(n, 30);
        double sum = s[0], zk = z;
        for (int k = 1; k < horizon; ++k) { sum += zk * s[k]; zk *= z; }
        s[0] = sum;
        for (int k = 1; k < n; ++k) s[k] += z * s[k - 1];
        s[n - 1] = (z / (z * z - 1.0)) * (s[n - 1] + z * s[n - 2]);
        for (int k = n - 2; k >= 0; --k) s[k] = z * (s[k + 1] - s[k]);
        for (int k = 0; k < n; ++k) line[k * stride] = static_cast<float>(s[k]);
    };
    const int w = c.width(), h = c.height();
    #pragma omp parallel for schedule(static)
    for (int y = 0; y < h; ++y) filterLine(c.row(y), w, 1);
    #pragma omp parallel for schedule(static)
    for (int x = 0; x < w; ++x) filterLine(c.data() + x, h, w);
    return c;
}

inline void splineWeights(float t, float w[4])
{
    const float t2 = t * t, t3 = t2 * t, u = 1.0f - t;
    w[0] = u * u * u / 6.0f;
    w[1] = (3.0f * t3 - 6.0f * t2 + 4.0f) / 6.0f;
    w[2] = (-3.0f * t3 + 3.0f * t2 + 3.0f * t + 1.0f) / 6.0f;
    w[3] = t3 / 6.0f;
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

PivImage ImageDeformer::deform
(
    const PivImage& in, const PivImage& du, const PivImage& dv, double fraction
) const
{
    const int w = in.width(), h = in.height();
    PivImage out(w, h);
    const float f = static_cast<float>(fraction);
    const bool cubic = method_ == Interpolation::bicubic;
    const bool useSpline = method_ == Interpolation::spline;
    const PivImage coefficients = useSpline ? splineCoefficients(in) : PivImage();
    #pragma omp parallel for schedule(static)
    for (int y = 0; y < h; ++y)
    {
        const float* ru = du.row(y);
        const float* rv = dv.row(y);
        float* ro = out.row(y);
        for (int x = 0; x < w; ++x)
        {
            const float sx = x + f * ru[x], sy = y + f * rv[x];
            ro[x] = useSpline ? spline(coefficients, sx, sy)
                  : cubic ? bicubic(in, sx, sy) : bilinear(in, sx, sy);
        }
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
