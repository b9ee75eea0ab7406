#include "imaging/RenderOptions.hpp"

#include "caseDict/Dictionary.hpp"

#include <cmath>

namespace gf
{

std::vector<std::string> RenderOptions::keywords()
{
    return {"albedoSpread", "ambient", "background", "diffuse", "exposure", "lightDirection",
            "noise", "seed", "shading", "supersampling", "texture"};
}


RenderOptions RenderOptions::read(const Dictionary& render, double d43)
{
    RenderOptions o;
    o.shading = render.lookupChoiceOrDefault("shading", {"flat", "lambert"}, "lambert") == "flat"
              ? Shading::flat : Shading::lambert;
    o.ambient = render.lookupOrDefault<double>("ambient", o.ambient);
    o.diffuse = render.lookupOrDefault<double>("diffuse", o.diffuse);
    o.background = render.lookupOrDefault<double>("background", o.background);
    o.supersampling = render.lookupOrDefault<int>("supersampling", o.supersampling);
    if (o.supersampling < 1 || o.supersampling > 16)
    {
        throw render.error("supersampling must be between 1 and 16", "supersampling");
    }
    if (render.found("lightDirection"))
    {
        const auto l = render.lookup<std::vector<double>>("lightDirection");
        const double norm = l.size() == 3 ? std::sqrt(l[0]*l[0] + l[1]*l[1] + l[2]*l[2]) : 0.0;
        if (norm <= 0.0)
        {
            throw render.error("lightDirection must be a non-zero 3-vector (right up out)",
                               "lightDirection");
        }
        o.lightDirection = {{l[0]/norm, l[1]/norm, l[2]/norm}};
    }
    o.albedoSpread = render.lookupOrDefault<double>("albedoSpread", 0.0);
    if (o.albedoSpread < 0.0)
    {
        throw render.error("albedoSpread must be >= 0", "albedoSpread");
    }
    o.seed = static_cast<std::uint64_t>(render.lookupOrDefault<long>("seed", 1));

    const Dictionary texture = render.subOrEmptyDict("texture");
    o.textureAmplitude = texture.lookupOrDefault<double>("amplitude", 0.0);
    o.textureSize = texture.lookupOrDefault<double>("size", "m", 0.15*d43);
    o.textureOctaves = texture.lookupOrDefault<int>("octaves", 2);
    if (o.textureAmplitude < 0.0 || o.textureAmplitude > 1.0)
    {
        throw texture.error("amplitude must be between 0 and 1", "amplitude");
    }
    if (o.textureAmplitude > 0.0 && !(o.textureSize > 0.0))
    {
        throw texture.error("size must be > 0", "size");
    }
    if (o.textureOctaves < 1 || o.textureOctaves > 6)
    {
        throw texture.error("octaves must be between 1 and 6", "octaves");
    }

    const Dictionary noise = render.subOrEmptyDict("noise");
    o.noiseSigma = noise.lookupOrDefault<double>("sigma", 0.0);
    o.noiseSeed = static_cast<std::uint64_t>(noise.lookupOrDefault<long>("seed", 1));
    if (o.noiseSigma < 0.0)
    {
        throw noise.error("sigma must be >= 0", "sigma");
    }

    const Dictionary exposure = render.subOrEmptyDict("exposure");
    o.exposureTime = exposure.lookupOrDefault<double>("time", "s", 0.0);
    o.exposureSamples = exposure.lookupOrDefault<int>("samples", 5);
    if (o.exposureTime < 0.0)
    {
        throw exposure.error("time must be >= 0", "time");
    }
    if (o.exposureSamples < 1 || o.exposureSamples > 64)
    {
        throw exposure.error("samples must be between 1 and 64", "samples");
    }
    return o;
}

} // namespace gf
