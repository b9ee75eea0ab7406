/*---------------------------------------------------------------------------*\
Description
    gf::EffectRegistry (see the header). The built-in effects are registered
    here explicitly: self-registering static objects would be dropped by the
    linker from a static library.
\*---------------------------------------------------------------------------*/
#include "discrepancy/EffectRegistry.hpp"

#include "caseDict/Error.hpp"
#include "discrepancy/BasalRoughnessEffect.hpp"
#include "discrepancy/CohesionEffect.hpp"
#include "discrepancy/DebulkingEffect.hpp"
#include "discrepancy/DilatancyEffect.hpp"
#include "discrepancy/PivNoiseFloorEffect.hpp"
#include "discrepancy/PivSpatialAveragingEffect.hpp"
#include "discrepancy/RestitutionEffect.hpp"
#include "discrepancy/RollingResistanceEffect.hpp"
#include "discrepancy/SidewallFrictionEffect.hpp"

namespace gf
{

namespace
{
template<class T> EffectRegistry::Factory factory()
{
    return [] { return std::unique_ptr<Effect>(new T()); };
}
} // namespace


EffectRegistry::EffectRegistry()
{
    add("basalRoughness", factory<BasalRoughnessEffect>());
    add("cohesion", factory<CohesionEffect>());
    add("debulking", factory<DebulkingEffect>());
    add("dilatancy", factory<DilatancyEffect>());
    add("pivNoiseFloor", factory<PivNoiseFloorEffect>());
    add("pivSpatialAveraging", factory<PivSpatialAveragingEffect>());
    add("restitution", factory<RestitutionEffect>());
    add("rollingResistance", factory<RollingResistanceEffect>());
    add("sidewallFriction", factory<SidewallFrictionEffect>());
}


EffectRegistry& EffectRegistry::instance()
{
    static EffectRegistry registry;
    return registry;
}


void EffectRegistry::add(const std::string& name, Factory factory)
{
    if (factories_.count(name))
    {
        throw Error("effect '" + name + "' is registered already");
    }
    factories_[name] = std::move(factory);
}


std::unique_ptr<Effect> EffectRegistry::create(const std::string& name) const
{
    const auto it = factories_.find(name);
    if (it == factories_.end())
    {
        std::string valid;
        for (const std::string& n : names()) valid += (valid.empty() ? "" : " ") + n;
        throw Error("unknown effect '" + name + "'; valid effects: " + valid);
    }
    return it->second();
}


std::vector<std::string> EffectRegistry::names() const
{
    std::vector<std::string> list;
    for (const auto& [name, f] : factories_) list.push_back(name);
    return list;   // std::map keeps them sorted
}

} // namespace gf
