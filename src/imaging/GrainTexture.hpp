/*---------------------------------------------------------------------------*\
Description
    gf::GrainTexture: the fixed random look of each grain, a pure function of
    its id and a seed, so that a grain looks the same in every frame and view
    and a rerun gives identical images.

    - albedo(id): 1 + albedoSpread * g, g a standard normal from the id,
      clamped to [0.2, 1.8].
    - pattern(id, n): a value-noise pattern in [-1, 1] on the grain's surface,
      evaluated at the unit normal n (camera frame) scaled by
      radius/textureSize, summed over octaves. The pattern is attached to the
      grain: it translates with the grain's centre. Frame files carry no
      orientation, so the pattern does NOT rotate with the grain; a grain's
      spin is therefore invisible to PIV (as it would be for a featureless
      sphere), while its translation carries the texture exactly.

    Rendering samples the pattern through a per-grain map over the visible
    hemisphere (48 x 48 values on (n_right, n_up), bilinear), built once per
    grain id and cached for the run: evaluating the noise at every sub-sample
    would cost ~50 hashes per sample.

Usage
    gf::GrainTexture texture(options);
    double a = texture.albedo(id);
    double t = texture.pattern(id, {nx, ny, nz}, radius);  // in [-1, 1]
    auto map = texture.patternMap(id, radius);             // thread-safe, cached
    float t2 = map->sample(nx, ny);
\*---------------------------------------------------------------------------*/
#pragma once

#include "imaging/RenderOptions.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace gf
{

struct PatternMap
{
    static constexpr int size = 48;
    std::vector<float> values;   //!< size x size, over n_right (fastest) and n_up in [-1, 1]

    float sample(double right, double up) const;
};

class GrainTexture
{
public:
    explicit GrainTexture(const RenderOptions& options);

    double albedo(std::uint64_t id) const;
    double pattern(std::uint64_t id, const std::array<double, 3>& normal, double radius) const;

    //- The cached map of pattern() for this grain (built on first use)
    std::shared_ptr<const PatternMap> patternMap(std::uint64_t id, double radius) const;

    //- A standard normal deviate from a 64-bit key (Box-Muller on two hashes)
    static double normalFromKey(std::uint64_t key);
    static std::uint64_t hash(std::uint64_t key);

private:
    double valueNoise(std::uint64_t grainKey, double x, double y, double z) const;

    double albedoSpread_;
    double textureSize_;
    int octaves_;
    std::uint64_t seed_;

    struct Cache
    {
        std::mutex mutex;
        std::unordered_map<std::uint64_t, std::pair<double, std::shared_ptr<const PatternMap>>> maps;
    };
    std::shared_ptr<Cache> cache_;
};

} // namespace gf
