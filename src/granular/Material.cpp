#include "granular/Material.hpp"

#include "caseDict/Dictionary.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

void requireRange(const Dictionary& dict, const std::string& key, double v, double lo, double hi,
                  bool loOpen)
{
    if (!(loOpen ? v > lo : v >= lo) || !(v <= hi))
    {
        std::ostringstream msg;
        msg << "'" << key << "' = " << v << " is outside " << (loOpen ? "(" : "[") << lo << ", "
            << hi << "]";
        throw dict.error(msg.str(), key);
    }
}

} // namespace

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
    requireRange(dict, "density", m.density, 0, 1e5, true);
    m.contactModel = dict.lookupChoiceOrDefault("contactModel", {"hertz", "hooke"}, "hertz");
    if (m.contactModel == "hertz")
    {
        m.youngsModulus = dict.lookup<double>("youngsModulus", "Pa");
        requireRange(dict, "youngsModulus", m.youngsModulus, 0, 1e13, true);
    }
    else
    {
        m.normalStiffness = dict.lookup<double>("normalStiffness", "N/m");
        requireRange(dict, "normalStiffness", m.normalStiffness, 0, 1e12, true);
        m.youngsModulus = dict.lookupOrDefault<double>("youngsModulus", "Pa", m.youngsModulus);
    }
    m.poissonRatio = dict.lookupOrDefault<double>("poissonRatio", 0.3);
    requireRange(dict, "poissonRatio", m.poissonRatio, -1, 0.5, true);
    m.restitution = dict.lookup<double>("restitution");
    requireRange(dict, "restitution", m.restitution, 0, 1, true);
    m.friction = dict.lookup<double>("friction");
    requireRange(dict, "friction", m.friction, 0, 10, false);
    m.rollingFriction = dict.lookupOrDefault<double>("rollingFriction", 0.0);
    requireRange(dict, "rollingFriction", m.rollingFriction, 0, 10, false);
    m.rollingStiffness = dict.lookupOrDefault<double>("rollingStiffness", "N/m", 200.0);
    requireRange(dict, "rollingStiffness", m.rollingStiffness, 0, 1e12, true);
    m.rollingDamping = dict.lookupOrDefault<double>("rollingDamping", "kg/s", 1e-4);
    requireRange(dict, "rollingDamping", m.rollingDamping, 0, 1e6, false);
    if (dict.isDict("cohesion"))
    {
        const Dictionary& c = dict.subDict("cohesion");
        m.cohesionModel = c.lookupChoice("model", {"dmt", "jkr", "none"});
        if (m.cohesionModel != "none")
        {
            m.surfaceEnergy = c.lookup<double>("surfaceEnergy", "J/m^2");
            requireRange(c, "surfaceEnergy", m.surfaceEnergy, 0, 1e6, false);
            if (m.contactModel != "hertz")
            {
                throw c.error("cohesion '" + m.cohesionModel
                              + "' needs contactModel hertz (a Hertz normal law)", "model");
            }
        }
    }
    m.wallFriction = dict.lookupOrDefault<double>("wallFriction", 0.0);
    requireRange(dict, "wallFriction", m.wallFriction, 0, 10, false);
    m.floorFriction = dict.lookupOrDefault<double>("floorFriction", m.friction);
    requireRange(dict, "floorFriction", m.floorFriction, 0, 10, false);
    return m;
}

double Material::rayleighTime(double d) const
{
    constexpr double pi = 3.14159265358979323846;
    const double shearModulus = youngsModulus/(2.0*(1.0 + poissonRatio));
    return pi*0.5*d*std::sqrt(density/shearModulus)/(0.1631*poissonRatio + 0.8766);
}

} // namespace gf
