#include "imaging/GrainTexture.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

GrainTexture::GrainTexture(const RenderOptions& options)
:
    albedoSpread_(options.albedoSpread),
    textureSize_(options.textureSize),
    octaves_(options.textureOctaves),
    seed_(options.seed),
    cache_(std::make_shared<Cache>())
{}


float PatternMap::sample(double right, double up) const
{
    const double scale = 0.5*(size - 1);
    const double u = std::clamp((right + 1.0)*scale, 0.0, size - 1.0);
    const double v = std::clamp((up + 1.0)*scale, 0.0, size - 1.0);
    const int i = std::min(static_cast<int>(u), size - 2);
    const int j = std::min(static_cast<int>(v), size - 2);
    const float fu = static_cast<float>(u - i), fv = static_cast<float>(v - j);
    const float* row0 = values.data() + static_cast<std::size_t>(j)*size + i;
    const float* row1 = row0 + size;
    return (row0[0]*(1.0f - fu) + row0[1]*fu)*(1.0f - fv) + (row1[0]*(1.0f - fu) + row1[1]*fu)*fv;
}


std::shared_ptr<const PatternMap> GrainTexture::patternMap(std::uint64_t id, double radius) const
{
    {
        std::lock_guard<std::mutex> lock(cache_->mutex);
        auto it = cache_->maps.find(id);
        if (it != cache_->maps.end() && it->second.first == radius)
        {
            return it->second.second;
        }
    }
    auto map = std::make_shared<PatternMap>();
    const int n = PatternMap::size;
    map->values.resize(static_cast<std::size_t>(n)*n);
    for (int j = 0; j < n; ++j)
    {
        const double up = -1.0 + 2.0*j/(n - 1);
        for (int i = 0; i < n; ++i)
        {
            const double right = -1.0 + 2.0*i/(n - 1);
            const double out = std::sqrt(std::max(0.0, 1.0 - right*right - up*up));
            map->values[static_cast<std::size_t>(j)*n + i]
                = static_cast<float>(pattern(id, {right, up, out}, radius));
        }
    }
    std::lock_guard<std::mutex> lock(cache_->mutex);
    cache_->maps[id] = {radius, map};
    return map;
}


std::uint64_t GrainTexture::hash(std::uint64_t key)
{
    // splitmix64 finaliser: cheap, and every input bit reaches every output bit
    key += 0x9e3779b97f4a7c15ULL;
    key = (key ^ (key >> 30))*0xbf58476d1ce4e5b9ULL;
    key = (key ^ (key >> 27))*0x94d049bb133111ebULL;
    return key ^ (key >> 31);
}


double GrainTexture::normalFromKey(std::uint64_t key)
{
    const std::uint64_t a = hash(key);
    const std::uint64_t b = hash(a ^ 0x632be59bd9b4e019ULL);
    const double u1 = (static_cast<double>(a >> 11) + 0.5)*0x1.0p-53;
    const double u2 = static_cast<double>(b >> 11)*0x1.0p-53;
    return std::sqrt(-2.0*std::log(u1))*std::cos(2.0*M_PI*u2);
}


double GrainTexture::albedo(std::uint64_t id) const
{
    if (albedoSpread_ <= 0.0)
    {
        return 1.0;
    }
    const double g = normalFromKey(hash(seed_) ^ (id*0xd6e8feb86659fd93ULL));
    return std::clamp(1.0 + albedoSpread_*g, 0.2, 1.8);
}


double GrainTexture::valueNoise(std::uint64_t grainKey, double x, double y, double z) const
{
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const auto ix = static_cast<std::int64_t>(fx);
    const auto iy = static_cast<std::int64_t>(fy);
    const auto iz = static_cast<std::int64_t>(fz);
    auto smooth = [](double t) { return t*t*(3.0 - 2.0*t); };
    const double tx = smooth(x - fx), ty = smooth(y - fy), tz = smooth(z - fz);

    auto lattice = [grainKey](std::int64_t i, std::int64_t j, std::int64_t k)
    {
        // one mix of the grain key and the lattice point (large odd multipliers keep
        // neighbouring points apart before splitmix scrambles them)
        const std::uint64_t h = hash(grainKey ^ (static_cast<std::uint64_t>(i)*0x9e3779b97f4a7c15ULL)
                                     ^ (static_cast<std::uint64_t>(j)*0xc2b2ae3d27d4eb4fULL)
                                     ^ (static_cast<std::uint64_t>(k)*0x165667b19e3779f9ULL));
        return static_cast<double>(h >> 11)*0x1.0p-52 - 1.0;   // in [-1, 1)
    };
    double corner[2][2][2];
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            for (int c = 0; c < 2; ++c)
                corner[a][b][c] = lattice(ix + a, iy + b, iz + c);

    auto lerp = [](double p, double q, double t) { return p + (q - p)*t; };
    const double x00 = lerp(corner[0][0][0], corner[1][0][0], tx);
    const double x10 = lerp(corner[0][1][0], corner[1][1][0], tx);
    const double x01 = lerp(corner[0][0][1], corner[1][0][1], tx);
    const double x11 = lerp(corner[0][1][1], corner[1][1][1], tx);
    return lerp(lerp(x00, x10, ty), lerp(x01, x11, ty), tz);
}


double GrainTexture::pattern
(
    std::uint64_t id, const std::array<double, 3>& normal, double radius
) const
{
    if (!(textureSize_ > 0.0))
    {
        return 0.0;
    }
    const std::uint64_t grainKey = hash(hash(seed_ + 0x51ed2701ULL) ^ id);
    double scale = radius/textureSize_;
    double amplitude = 1.0, sum = 0.0, norm = 0.0;
    for (int octave = 0; octave < octaves_; ++octave)
    {
        sum += amplitude*valueNoise(grainKey + static_cast<std::uint64_t>(octave),
                                    normal[0]*scale, normal[1]*scale, normal[2]*scale);
        norm += amplitude;
        amplitude *= 0.5;
        scale *= 2.0;
    }
    return std::clamp(sum/norm, -1.0, 1.0);
}

} // namespace gf
