#include "granular/Material.hpp"

#include "caseDict/Dictionary.hpp"

#include <cmath>
#include <sstream>

namespace gf
{


const std::vector<std::string>& Material::keywords()
{
    static const std::vector<std::string> k{"psd", "density", "contactModel", "youngsModulus",
        "poissonRatio", "normalStiffness", "restitution", "friction", "rollingFriction",
        "rollingStiffness", "rollingDamping", "cohesion", "wallFriction", "floorFriction"};
    return k;
}

Material Material::fromDict(Dictionary& dict)
{
    Material m;
    if (!dict.isDict("psd"))
    {
        throw dict.error("sub-dictionary 'psd' (flow size distribution) is missing", "psd");
    }
    m.psd = ParticleSizeDistribution::fromDict(dict.subDict("psd"));
    dict.setD43(m.psd.d43());
    m.density = dict.lookup<double>("density", "kg/m^3");
    dict.requireRange("density", m.density, 0, 1e5, false, "kg/m^3");
    m.contactModel = dict.lookupChoiceOrDefault("contactModel", {"hertz", "hooke"}, "hertz");
    if (m.contactModel == "hertz")
    {
        m.youngsModulus = dict.lookup<double>("youngsModulus", "Pa");
        dict.requireRange("youngsModulus", m.youngsModulus, 0, 1e13, false, "Pa");
    }
    else
    {
        m.normalStiffness = dict.lookup<double>("normalStiffness", "N/m");
        dict.requireRange("normalStiffness", m.normalStiffness, 0, 1e12, false, "N/m");
        m.youngsModulus = dict.lookupOrDefault<double>("youngsModulus", "Pa", m.youngsModulus);
        dict.requireRange("youngsModulus", m.youngsModulus, 0, 1e13, false, "Pa");   // the time step
    }
    m.poissonRatio = dict.lookupOrDefault<double>("poissonRatio", 0.3);
    dict.requireRange("poissonRatio", m.poissonRatio, -1, 0.5, false);
    m.restitution = dict.lookup<double>("restitution");
    dict.requireRange("restitution", m.restitution, 0, 1, false);
    m.friction = dict.lookup<double>("friction");
    dict.requireRange("friction", m.friction, 0, 10, true);
    m.rollingFriction = dict.lookupOrDefault<double>("rollingFriction", 0.0);
    dict.requireRange("rollingFriction", m.rollingFriction, 0, 10, true);
    m.rollingStiffness = dict.lookupOrDefault<double>("rollingStiffness", "N/m", 200.0);
    dict.requireRange("rollingStiffness", m.rollingStiffness, 0, 1e12, false, "N/m");
    m.rollingDamping = dict.lookupOrDefault<double>("rollingDamping", "kg/s", 1e-4);
    dict.requireRange("rollingDamping", m.rollingDamping, 0, 1e6, true, "kg/s");
    if (dict.isDict("cohesion"))
    {
        const Dictionary& c = dict.subDict("cohesion");
        m.cohesionModel = c.lookupChoice("model", {"dmt", "jkr", "none"});
        if (m.cohesionModel != "none")
        {
            m.surfaceEnergy = c.lookup<double>("surfaceEnergy", "J/m^2");
            c.requireRange("surfaceEnergy", m.surfaceEnergy, 0, 1e6, true, "J/m^2");
            if (m.contactModel != "hertz")
            {
                throw c.error("cohesion '" + m.cohesionModel
                              + "' needs contactModel hertz (a Hertz normal law)", "model");
            }
        }
    }
    m.wallFriction = dict.lookupOrDefault<double>("wallFriction", 0.0);
    dict.requireRange("wallFriction", m.wallFriction, 0, 10, true);
    m.floorFriction = dict.lookupOrDefault<double>("floorFriction", m.friction);
    dict.requireRange("floorFriction", m.floorFriction, 0, 10, true);
    return m;
}

double Material::rayleighTime(double d) const
{
    constexpr double pi = 3.14159265358979323846;
    const double shearModulus = youngsModulus/(2.0*(1.0 + poissonRatio));
    return pi*0.5*d*std::sqrt(density/shearModulus)/(0.1631*poissonRatio + 0.8766);
}

} // namespace gf
