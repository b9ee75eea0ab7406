/*---------------------------------------------------------------------------*\
Description
    gf::SyntheticImages (see SyntheticImages.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/SyntheticImages.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace gf
{

namespace
{

struct Particle { double x, y, scale; };

void renderGaussian(PivImage& img, const Particle& p, double diameter, double peak)
{
    // I(r) = peak exp(-8 r^2 / d^2), integrated over each pixel
    const double s = std::sqrt(8.0) / diameter;
    const double norm = std::sqrt(M_PI) / (2.0 * s);
    const int reach = static_cast<int>(std::ceil(diameter)) + 1;
    const int x0 = std::max(0, static_cast<int>(std::floor(p.x)) - reach);
    const int x1 = std::min(img.width() - 1, static_cast<int>(std::floor(p.x)) + reach);
    const int y0 = std::max(0, static_cast<int>(std::floor(p.y)) - reach);
    const int y1 = std::min(img.height() - 1, static_cast<int>(std::floor(p.y)) + reach);
    if (x0 > x1 || y0 > y1) return;
    double wx[64], wy[64];
    for (int x = x0; x <= x1; ++x)
        wx[x - x0] = norm * (std::erf(s * (x + 0.5 - p.x)) - std::erf(s * (x - 0.5 - p.x)));
    for (int y = y0; y <= y1; ++y)
        wy[y - y0] = norm * (std::erf(s * (y + 0.5 - p.y)) - std::erf(s * (y - 0.5 - p.y)));
    const double amplitude = peak * p.scale;
    for (int y = y0; y <= y1; ++y)
    {
        float* row = img.row(y);
        for (int x = x0; x <= x1; ++x)
            row[x] += static_cast<float>(amplitude * wx[x - x0] * wy[y - y0]);
    }
}

void renderDisc(PivImage& img, const Particle& p, double diameter, double peak)
{
    const double R = 0.5 * diameter * (0.8 + 0.4 * std::fmod(p.scale * 7.31, 1.0));
    const int x0 = std::max(0, static_cast<int>(std::floor(p.x - R - 1)));
    const int x1 = std::min(img.width() - 1, static_cast<int>(std::ceil(p.x + R + 1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(p.y - R - 1)));
    const int y1 = std::min(img.height() - 1, static_cast<int>(std::ceil(p.y + R + 1)));
    const double albedo = peak * (0.35 + 0.65 * p.scale);
    // 4x4 supersampling of the edge and a spherical shading
    for (int y = y0; y <= y1; ++y)
    {
        float* row = img.row(y);
        for (int x = x0; x <= x1; ++x)
        {
            double cover = 0.0, shade = 0.0;
            for (int sy = 0; sy < 4; ++sy)
                for (int sx = 0; sx < 4; ++sx)
                {
                    const double dx = x - 0.375 + 0.25 * sx - p.x;
                    const double dy = y - 0.375 + 0.25 * sy - p.y;
                    const double r2 = (dx * dx + dy * dy) / (R * R);
                    if (r2 < 1.0)
                    {
                        cover += 1.0 / 16;
                        shade += (0.3 + 0.7 * std::sqrt(1.0 - r2) - 0.15 * (dx + dy) / R) / 16;
                    }
                }
            if (cover > 0.0)
            {
                row[x] = static_cast<float>((1.0 - cover) * row[x] + albedo * shade);
            }
        }
    }
}

} // namespace

std::pair<PivImage, PivImage> SyntheticImages::pair
(
    int width, int height, const Displacement& displacement
) const
{
    std::mt19937_64 rng(options_.seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const bool discs = options_.kind == Kind::discs;
    const double margin = 24.0 + 2.0 * options_.diameter;
    const double areaW = width + 2 * margin, areaH = height + 2 * margin;
    const double count = discs
        ? options_.density * areaW * areaH / (M_PI * 0.25 * options_.diameter * options_.diameter)
        : options_.density * areaW * areaH;
    const long n = std::lround(count);

    std::vector<Particle> pa(n), pb(n);
    for (long k = 0; k < n; ++k)
    {
        pa[k].x = -margin + uniform(rng) * areaW;
        pa[k].y = -margin + uniform(rng) * areaH;
        pa[k].scale = discs ? uniform(rng) : 0.5 + 0.5 * uniform(rng);
        const auto [dx, dy] = displacement(pa[k].x, pa[k].y);
        pb[k] = {pa[k].x + dx, pa[k].y + dy, pa[k].scale};
    }

    PivImage a(width, height), b(width, height);
    for (long k = 0; k < n; ++k)
    {
        if (discs)
        {
            renderDisc(a, pa[k], options_.diameter, options_.intensity);
            renderDisc(b, pb[k], options_.diameter, options_.intensity);
        }
        else
        {
            renderGaussian(a, pa[k], options_.diameter, options_.intensity);
            renderGaussian(b, pb[k], options_.diameter, options_.intensity);
        }
    }
    if (options_.noise > 0.0)
    {
        std::normal_distribution<float> gauss(0.0f, static_cast<float>(options_.noise));
        for (std::size_t k = 0; k < a.size(); ++k) a.data()[k] += gauss(rng);
        for (std::size_t k = 0; k < b.size(); ++k) b.data()[k] += gauss(rng);
    }
    return {std::move(a), std::move(b)};
}

} // namespace gf
