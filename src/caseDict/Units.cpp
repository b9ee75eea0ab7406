#include "caseDict/Units.hpp"

#include "caseDict/Error.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace gf
{

namespace
{

struct UnitDef
{
    double toSI;
    std::array<int, 6> exponents;   // kg m s rad px frame
    int d43Power;
};

const std::map<std::string, UnitDef>& unitTable()
{
    constexpr double pi = 3.14159265358979323846;
    static const std::map<std::string, UnitDef> table =
    {
        {"1",     {1.0,    {{0, 0, 0, 0, 0, 0}}, 0}},
        {"m",     {1.0,    {{0, 1, 0, 0, 0, 0}}, 0}},
        {"cm",    {1e-2,   {{0, 1, 0, 0, 0, 0}}, 0}},
        {"mm",    {1e-3,   {{0, 1, 0, 0, 0, 0}}, 0}},
        {"um",    {1e-6,   {{0, 1, 0, 0, 0, 0}}, 0}},
        {"\xC2\xB5m", {1e-6, {{0, 1, 0, 0, 0, 0}}, 0}},
        {"km",    {1e3,    {{0, 1, 0, 0, 0, 0}}, 0}},
        {"s",     {1.0,    {{0, 0, 1, 0, 0, 0}}, 0}},
        {"ms",    {1e-3,   {{0, 0, 1, 0, 0, 0}}, 0}},
        {"us",    {1e-6,   {{0, 0, 1, 0, 0, 0}}, 0}},
        {"min",   {60.0,   {{0, 0, 1, 0, 0, 0}}, 0}},
        {"h",     {3600.0, {{0, 0, 1, 0, 0, 0}}, 0}},
        {"Hz",    {1.0,    {{0, 0, -1, 0, 0, 0}}, 0}},
        {"kHz",   {1e3,    {{0, 0, -1, 0, 0, 0}}, 0}},
        {"kg",    {1.0,    {{1, 0, 0, 0, 0, 0}}, 0}},
        {"g",     {1e-3,   {{1, 0, 0, 0, 0, 0}}, 0}},
        {"N",     {1.0,    {{1, 1, -2, 0, 0, 0}}, 0}},
        {"Pa",    {1.0,    {{1, -1, -2, 0, 0, 0}}, 0}},
        {"kPa",   {1e3,    {{1, -1, -2, 0, 0, 0}}, 0}},
        {"MPa",   {1e6,    {{1, -1, -2, 0, 0, 0}}, 0}},
        {"GPa",   {1e9,    {{1, -1, -2, 0, 0, 0}}, 0}},
        {"J",     {1.0,    {{1, 2, -2, 0, 0, 0}}, 0}},
        {"W",     {1.0,    {{1, 2, -3, 0, 0, 0}}, 0}},
        {"rad",   {1.0,    {{0, 0, 0, 1, 0, 0}}, 0}},
        {"deg",   {pi/180.0, {{0, 0, 0, 1, 0, 0}}, 0}},
        {"px",    {1.0,    {{0, 0, 0, 0, 1, 0}}, 0}},
        {"frame", {1.0,    {{0, 0, 0, 0, 0, 1}}, 0}},
        {"d43",   {1.0,    {{0, 1, 0, 0, 0, 0}}, 1}},
    };
    return table;
}

std::string knownUnits()
{
    std::string names;
    for (const auto& [name, def] : unitTable())
    {
        if (name != "1")
        {
            names += (names.empty() ? "" : " ") + name;
        }
    }
    return names;
}

} // namespace


std::string Dimension::str() const
{
    static const char* names[] = {"kg", "m", "s", "rad", "px", "frame"};
    std::ostringstream out;
    bool first = true;
    for (int i = 0; i < 6; ++i)
    {
        if (exponents[i] == 0) continue;
        if (!first) out << ' ';
        out << names[i];
        if (exponents[i] != 1) out << '^' << exponents[i];
        first = false;
    }
    return first ? std::string("dimensionless") : out.str();
}


Unit Unit::parse(const std::string& text)
{
    Unit unit;
    unit.text = text;
    std::size_t i = 0;
    int sign = +1;            // +1 after '*' or ' ', -1 after '/'
    bool expectFactor = true;
    const auto fail = [&](const std::string& why)
    {
        return Error("unit [" + text + "]: " + why + " (known units: " + knownUnits() + ")");
    };

    while (i < text.size())
    {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c)) || c == '*')
        {
            ++i;
            continue;
        }
        if (c == '/')
        {
            if (expectFactor && i != 0 && sign == -1) throw fail("two '/' in a row");
            sign = -1;
            expectFactor = true;
            ++i;
            continue;
        }
        std::size_t j = i;
        while
        (
            j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))
         && text[j] != '*' && text[j] != '/' && text[j] != '^'
        )
        {
            ++j;
        }
        const std::string name = text.substr(i, j - i);
        int power = 1;
        if (j < text.size() && text[j] == '^')
        {
            std::size_t k = j + 1;
            std::size_t used = 0;
            try
            {
                power = std::stoi(text.substr(k), &used);
            }
            catch (const std::exception&)
            {
                throw fail("'^' must be followed by an integer power");
            }
            j = k + used;
        }
        const auto found = unitTable().find(name);
        if (found == unitTable().end())
        {
            throw fail("unknown unit '" + name + "'");
        }
        const int p = sign*power;
        unit.toSI *= std::pow(found->second.toSI, p);
        for (int d = 0; d < 6; ++d)
        {
            unit.dimension.exponents[d] += p*found->second.exponents[d];
        }
        unit.d43Power += p*found->second.d43Power;
        sign = +1;
        expectFactor = false;
        i = j;
    }
    if (expectFactor && !text.empty() && text.find_first_not_of(" ") != std::string::npos)
    {
        throw fail("ends with '/'");
    }
    return unit;
}


double Unit::factorTo(const Unit& target, double d43) const
{
    if (dimension != target.dimension)
    {
        throw Error("[" + text + "] (" + dimension.str() + ") cannot be converted to ["
                    + target.text + "] (" + target.dimension.str() + ")");
    }
    double factor = toSI/target.toSI;
    const int d43Net = d43Power - target.d43Power;
    if (d43Net != 0)
    {
        if (!(d43 > 0))
        {
            throw Error("a value in [" + text + "] needs the particle size d43, which is not"
                        " known here (give the value in [m] or [mm] instead)");
        }
        factor *= std::pow(d43, d43Net);
    }
    return factor;
}

} // namespace gf
