/*---------------------------------------------------------------------------*\
Description
    gf::RenderOptions: how renderSideViews draws grains, read from the `render`
    sub-dictionary of constant/cameraProperties. Every realism option is off by
    default, so the default picture is the paper's: identical shaded spheres on
    a dark background.

    Property        | Description                                   | Required | Default  | Units
    shading         | lambert (ambient + Lambert) or flat discs     | no       | lambert  |
    ambient         | ambient intensity (fraction of full scale)    | no       | 0.15     |
    diffuse         | Lambert intensity at normal incidence         | no       | 0.8      |
    background      | intensity where no grain is seen              | no       | 0.03     |
    lightDirection  | towards the light, camera frame (right up out)| no       | (0 0 1)  |
    supersampling   | sub-samples per pixel side (anti-aliasing)    | no       | 4        |
    albedoSpread    | relative std dev of a per-grain albedo        | no       | 0 (off)  |
    texture         | {amplitude 0; size 0.15 [d43]; octaves 2;}    | no       | off      |
    noise           | {sigma 0; seed 1;} Gaussian sensor noise      | no       | off      |
    exposure        | {time 0 [s]; samples 5;} motion blur          | no       | off      |
    seed            | seed of albedo and texture (per grain id)     | no       | 1        |

Usage
    gf::RenderOptions options = gf::RenderOptions::read(cam.subOrEmptyDict("render"), d43);
\*---------------------------------------------------------------------------*/
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gf
{

class Dictionary;

struct RenderOptions
{
    enum class Shading { flat, lambert };

    Shading shading = Shading::lambert;
    double ambient = 0.15;
    double diffuse = 0.8;
    double background = 0.03;
    std::array<double, 3> lightDirection{{0.0, 0.0, 1.0}};   //!< normalised on read
    int supersampling = 4;

    double albedoSpread = 0.0;

    double textureAmplitude = 0.0;   //!< relative intensity modulation; 0 = off
    double textureSize = 0.0;        //!< feature size on the grain surface [m]
    int textureOctaves = 2;

    double noiseSigma = 0.0;         //!< std dev, fraction of full scale; 0 = off
    std::uint64_t noiseSeed = 1;

    double exposureTime = 0.0;       //!< open-shutter time [s]; 0 = off
    int exposureSamples = 5;

    std::uint64_t seed = 1;

    //- The keywords of `render` (for unknownKeywords)
    static std::vector<std::string> keywords();

    //- Read the `render` dictionary; d43 [m] gives the default texture size
    //  ([d43] values also need the dictionary's d43 set)
    static RenderOptions read(const Dictionary& render, double d43);
};

} // namespace gf
