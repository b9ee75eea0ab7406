/*---------------------------------------------------------------------------*\
Description
    gf::EffectRegistry: run-time selection of gf::Effect classes by name.
    The built-in catalogue (basalRoughness, cohesion, debulking, dilatancy,
    pivSpatialAveraging, restitution, rollingResistance, sidewallFriction) is
    registered on first use; other code adds effects with add(). An unknown
    name is an error that lists the valid names, sorted.

Usage
    auto effect = gf::EffectRegistry::instance().create("rollingResistance");
    gf::EffectRegistry::instance().add("myEffect", [] { return std::make_unique<MyEffect>(); });
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/Effect.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gf
{

class EffectRegistry
{
public:
    using Factory = std::function<std::unique_ptr<Effect>()>;

    static EffectRegistry& instance();

    //- Throws gf::Error when the name is taken
    void add(const std::string& name, Factory factory);
    bool found(const std::string& name) const { return factories_.count(name) > 0; }
    std::unique_ptr<Effect> create(const std::string& name) const;
    std::vector<std::string> names() const;

private:
    EffectRegistry();
    std::map<std::string, Factory> factories_;
};

} // namespace gf
