/*---------------------------------------------------------------------------*\
Description
    Units written in brackets after a value: `0.04 [mm]`, `38 [deg]`,
    `1800 [Hz]`, `2500 [kg/m^3]`, `0.025 [px/frame]`, `2 [d43]`.

    A unit is a scale to SI and a dimension over the base quantities
    kg, m, s, rad, px, frame. `d43` is a length whose size (the flow's d43)
    is known only once the material is read; Unit::d43Power says how many
    powers of d43 the scale still needs.

Usage
    Unit u = Unit::parse("kg/m^3");   // throws gf::Error on an unknown unit
    double si = 2.5 * u.toSI;         // 2.5 kg/m^3 in SI
    if (u.dimension == Unit::parse("m").dimension) ...

    Known units: m cm mm um µm km  s ms us min h  Hz kHz  kg g  N Pa kPa MPa GPa
    J W  deg rad  px frame  d43  (and products, quotients, integer powers: m/s^2).
\*---------------------------------------------------------------------------*/
#pragma once

#include <array>
#include <string>

namespace gf
{

struct Dimension
{
    //- Exponents of kg, m, s, rad, px, frame
    std::array<int, 6> exponents{{0, 0, 0, 0, 0, 0}};

    bool operator==(const Dimension& other) const { return exponents == other.exponents; }
    bool operator!=(const Dimension& other) const { return !(*this == other); }
    bool dimensionless() const { return *this == Dimension(); }

    //- Readable form such as "kg m^-3"
    std::string str() const;
};

struct Unit
{
    double toSI = 1.0;
    Dimension dimension;
    int d43Power = 0;        //!< powers of d43 still to multiply by
    std::string text;        //!< as written

    //- Parse a unit expression; throws gf::Error naming the bad part
    static Unit parse(const std::string& text);

    //- Factor from this unit to `target`, given d43 in metres (ignored if unused).
    //  Throws gf::Error when the dimensions differ or d43 is needed but d43 <= 0.
    double factorTo(const Unit& target, double d43 = 0.0) const;
};

} // namespace gf
