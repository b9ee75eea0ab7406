/*---------------------------------------------------------------------------*\
Description
    gf::Effect: one entry of the effect catalogue of findMissingEffect: a
    parameterised physical (or measurement) term, absent at size zero, that a
    model may lack. An effect knows its size range and probe step, and, per
    model kind, the dictionary entry that switches it on ("" when that model
    cannot express it: naming then skips it). A size s means "entry =
    baseline value + s".

    New effects are classes derived from Effect, registered by name in
    gf::EffectRegistry; the workflow does not change.

Usage
    std::unique_ptr<gf::Effect> e = gf::EffectRegistry::instance().create("sidewallFriction");
    std::string key = e->key("muIChuteFoam");   // "constant/muIProperties/wallFriction"
\*---------------------------------------------------------------------------*/
#pragma once

#include <string>

namespace gf
{

class Effect
{
public:
    virtual ~Effect() = default;

    const std::string& name() const { return name_; }
    const std::string& description() const { return description_; }
    double minimumSize() const { return minimumSize_; }
    double maximumSize() const { return maximumSize_; }
    //- Size of the probe run that measures the effect's signature (may be negative)
    double probeStep() const { return probeStep_; }
    const std::string& units() const { return units_; }
    //- How to tell the effect from a look-alike (an observable or a condition to vary)
    const std::string& separationHint() const { return separationHint_; }
    //- Sizes must be positive (the effect cannot be negative)
    bool oneSided() const { return minimumSize_ >= 0.0; }
    //- Checked against a named set as a look-alike, never a candidate itself (why: the
    //  reason, "" for an effect that may be a candidate)
    bool lookAlikeOnly() const { return !lookAlikeOnlyReason_.empty(); }
    const std::string& lookAlikeOnlyReason() const { return lookAlikeOnlyReason_; }

    //- Case-relative dictionary path of the entry that carries the effect in a
    //  model of this kind ("constant/muIProperties/wallFriction"), "" when the
    //  model cannot express it
    virtual std::string key(const std::string& modelKind) const = 0;
    bool expressibleBy(const std::string& modelKind) const { return !key(modelKind).empty(); }
    //- The one compared observable the effect changes in a model of this kind ("": it
    //  changes several); a name on that observable alone says "it scaled", not "why"
    virtual std::string changesAlone(const std::string& /*modelKind*/) const { return ""; }

protected:
    std::string name_, description_, units_, separationHint_, lookAlikeOnlyReason_;
    double minimumSize_ = 0.0, maximumSize_ = 1.0, probeStep_ = 0.1;
};

} // namespace gf
