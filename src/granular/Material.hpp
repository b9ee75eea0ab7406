/*---------------------------------------------------------------------------*\
Description
    gf::Material: the granular material of constant/granularProperties: flow
    size distribution, solid density and the contact law with its optional
    effects (rolling resistance, cohesion, side-wall friction), all SI.

    Property         | Description                                   | Required | Default | Units
    psd              | flow size distribution (ParticleSizeDistribution) | yes  |         |
    density          | solid density                                 | yes      |         | kg/m^3
    contactModel     | hertz (hertz/material) or hooke               | no       | hertz   |
    youngsModulus    | Young's modulus (hertz)                       | hertz    |         | Pa
    poissonRatio     | Poisson's ratio                               | no       | 0.3     |
    normalStiffness  | linear spring constant (hooke)                | hooke    |         | N/m
    restitution      | normal restitution asked of the damping model | yes      |         |
    friction         | particle-particle sliding friction μ          | yes      |         |
    rollingFriction  | rolling resistance μ_r (rolling sds), 0 = off | no       | 0       |
    rollingStiffness | rolling spring                                | no       | 200     | N/m
    rollingDamping   | rolling dashpot                               | no       | 1e-4    | kg/s
    cohesion         | {model none|jkr|dmt; surfaceEnergy [J/m^2]}   | no       | none    |
    wallFriction     | side-wall friction μ_w, 0 = frictionless      | no       | 0       |
    floorFriction    | friction of the flat floor under the base     | no       | friction|

Usage
    gf::Dictionary props = tree.readDict("constant/granularProperties");
    gf::Material m = gf::Material::fromDict(props);   // also calls props.setD43
\*---------------------------------------------------------------------------*/
#pragma once

#include "granular/ParticleSizeDistribution.hpp"

#include <string>
#include <vector>

namespace gf
{

class Dictionary;

class Material
{
public:
    static Material fromDict(Dictionary& dict);
    //- The keywords of constant/granularProperties that fromDict reads (for unknownKeywords)
    static const std::vector<std::string>& keywords();

    //- Rayleigh time [s] of a grain of diameter d: π R sqrt(ρ/G)/(0.1631ν + 0.8766)
    double rayleighTime(double d) const;

    ParticleSizeDistribution psd = ParticleSizeDistribution::paperFlowSand();
    double density = 2650.0;
    std::string contactModel = "hertz";
    double youngsModulus = 1.5e7;
    double poissonRatio = 0.3;
    double normalStiffness = 0.0;
    double restitution = 0.6;
    double friction = 0.5;
    double rollingFriction = 0.0;
    double rollingStiffness = 200.0;
    double rollingDamping = 1e-4;
    std::string cohesionModel = "none";
    double surfaceEnergy = 0.0;
    double wallFriction = 0.0;
    double floorFriction = 0.5;
};

} // namespace gf
