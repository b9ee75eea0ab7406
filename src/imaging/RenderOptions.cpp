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


namespace
{

// Intensities are fractions of full scale; the per-grain albedo is clamped to 0.2-1.8, so a
// relative spread above 1 changes nothing more; a shutter open for a second, a texture feature
// of a metre or a light direction component beyond 1e6 is no camera's
constexpr double longestExposure = 1.0;      // s
constexpr double largestFeature = 1.0;       // m
constexpr double largestComponent = 1e6;
constexpr double largestSeed = 9.2e18;       // below 2^63

} // namespace


RenderOptions RenderOptions::read(const Dictionary& render, double d43)
{
    // each entry within its documented range at its line (docs/dictionaries.md, render)
    RenderOptions o;
    o.shading = render.lookupChoiceOrDefault("shading", {"flat", "lambert"}, "lambert") == "flat"
              ? Shading::flat : Shading::lambert;
    o.ambient = render.requireRange("ambient", render.lookupOrDefault<double>("ambient", o.ambient), 0, 1, true);
    o.diffuse = render.requireRange("diffuse", render.lookupOrDefault<double>("diffuse", o.diffuse), 0, 1, true);
    o.background = render.requireRange("background",
        render.lookupOrDefault<double>("background", o.background), 0, 1, true);
    o.supersampling = render.lookupOrDefault<int>("supersampling", o.supersampling);
    render.requireRange("supersampling", o.supersampling, 1, 16, true);
    if (render.found("lightDirection"))
    {
        const auto l = render.lookup<std::vector<double>>("lightDirection");
        for (double component : l)
        {
            render.requireRange("lightDirection", component, -largestComponent, largestComponent, true);
        }
        const double norm = l.size() == 3 ? std::sqrt(l[0]*l[0] + l[1]*l[1] + l[2]*l[2]) : 0.0;
        if (norm <= 0.0)
        {
            throw render.error("lightDirection must be a non-zero 3-vector (right up out)",
                               "lightDirection");
        }
        o.lightDirection = {{l[0]/norm, l[1]/norm, l[2]/norm}};
    }
    o.albedoSpread = render.requireRange("albedoSpread",
        render.lookupOrDefault<double>("albedoSpread", 0.0), 0, 1, true);
    o.seed = static_cast<std::uint64_t>(render.requireRange("seed",
        render.lookupOrDefault<long>("seed", 1), 0, largestSeed, true));

    const Dictionary texture = render.subOrEmptyDict("texture");
    o.textureAmplitude = texture.requireRange("amplitude",
        texture.lookupOrDefault<double>("amplitude", 0.0), 0, 1, true);
    o.textureSize = texture.lookupOrDefault<double>("size", "m", 0.15*d43);
    if (texture.found("size") || o.textureAmplitude > 0.0)
    {
        texture.requireRange("size", o.textureSize, 0, largestFeature, false, "m");
    }
    o.textureOctaves = texture.lookupOrDefault<int>("octaves", 2);
    texture.requireRange("octaves", o.textureOctaves, 1, 6, true);

    const Dictionary noise = render.subOrEmptyDict("noise");
    o.noiseSigma = noise.requireRange("sigma", noise.lookupOrDefault<double>("sigma", 0.0), 0, 1, true);
    o.noiseSeed = static_cast<std::uint64_t>(noise.requireRange("seed",
        noise.lookupOrDefault<long>("seed", 1), 0, largestSeed, true));

    const Dictionary exposure = render.subOrEmptyDict("exposure");
    o.exposureTime = exposure.requireRange("time",
        exposure.lookupOrDefault<double>("time", "s", 0.0), 0, longestExposure, true, "s");
    o.exposureSamples = exposure.lookupOrDefault<int>("samples", 5);
    exposure.requireRange("samples", o.exposureSamples, 1, 64, true);
    return o;
}

} // namespace gf
