/*---------------------------------------------------------------------------*\
Description
    gf::MuIProperties: the parameters of the steady 1-D μ(I) inclined-plane
    model (constant/muIProperties of a muIChuteFoam case) and its numerics
    (system/controlDict). SI inside; units at the dictionary boundary.

    constant/muIProperties
    Property               | Description                                   | Required | Default | Units
    slope                  | inclination θ of the plane                     | yes |      | deg/rad
    particleDiameter       | grain size d (the d43 of the flow)             | yes |      | m
    density                | solid density ρ_s                              | no  | 2650 | kg/m^3
    gravity                | g                                              | no  | 9.81 | m/s^2
    solidFraction          | packing fraction φ at I = 0                    | no  | 0.6  |
    dilatancy              | a in φ = solidFraction - a I                   | no  | 0    |
    flowHeight             | height at φ = solidFraction (fixes the holdup) | yes |      | m or d43
    muS, mu2, I0           | μ(I) law                                       | yes |      |
    rollingResistance      | μ_r: proxy for rolling resistance              | no  | 0    |
    rollingDilation        | κ: dφ = -κ μ_r                                 | no  | 1    |
    wallFriction           | μ_w of the side walls (Jop et al. 2005)        | no  | 0    |
    channelWidth           | W, distance between the side walls             | if wallFriction > 0 | | m or d43
    temperatureCoefficient | k_T in T = k_T (γ̇ d)^2/(1 - e^2)              | no  | 0.1  |
    restitution            | e                                              | no  | 0.6  |
    pivTemperatureLoss     | s: reported T = (1 - s) T (PIV averaging)      | no  | 0    |
    pivNoiseFloor          | f: reported T += f g d (PIV random error)      | no  | 0    |

    system/controlDict
    binHeight      | height of the output bins      | no | 1 [d43] | m or d43
    gridPoints     | points across the flow depth   | no | 800     |
    tolerance      | convergence of φ(z) iterations | no | 1e-12   |
    maxIterations  | limit of those iterations      | no | 200     |

Usage
    gf::MuIProperties p = gf::MuIProperties::read(tree.readDict("constant/muIProperties"));
    p.set("wallFriction", 0.1);              // by keyword, SI
    double muS = p.get("muS");
    std::vector<std::string> keys = gf::MuIProperties::keywords();
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"

#include <string>
#include <vector>

namespace gf
{

struct MuINumerics
{
    double binHeight = 0.0;      //!< m; 0 means one particleDiameter
    int gridPoints = 800;
    double tolerance = 1e-12;
    int maxIterations = 200;

    static MuINumerics read(const Dictionary& controlDict, double particleDiameter);
};

class MuIProperties
{
public:
    double slope = 0.0;                  //!< rad
    double particleDiameter = 0.0;       //!< m
    double density = 2650.0;             //!< kg/m^3
    double gravity = 9.81;               //!< m/s^2
    double solidFraction = 0.6;
    double dilatancy = 0.0;
    double flowHeight = 0.0;             //!< m, at φ = solidFraction
    double muS = 0.38;                   // glass beads, Jop, Forterre & Pouliquen 2006
    double mu2 = 0.64;
    double I0 = 0.279;
    double rollingResistance = 0.0;
    double rollingDilation = 1.0;
    double wallFriction = 0.0;
    double channelWidth = 0.0;           //!< m
    double temperatureCoefficient = 0.1;
    double restitution = 0.6;
    double pivTemperatureLoss = 0.0;
    double pivNoiseFloor = 0.0;          //!< in units of g d

    //- Read constant/muIProperties; unknown keywords are returned in `warnings`
    //- An unknown keyword or a value out of range is an error at its line
    static MuIProperties read(const Dictionary& dict);

    //- The scalar keywords that get/set accept, sorted
    static std::vector<std::string> keywords();
    //- Value by keyword in SI (slope in rad); an unknown keyword lists the valid ones
    double get(const std::string& key) const;
    void set(const std::string& key, double value);

    //- Throws gf::Error for values outside their physical range
    void check() const;
    //- The values out of range: (keyword, message) each, in the order check() lists them
    std::vector<std::pair<std::string, std::string>> problems() const;
};

} // namespace gf
