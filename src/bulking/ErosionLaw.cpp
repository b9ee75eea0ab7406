/*---------------------------------------------------------------------------*\
Description
    The run-time selection table of erosion laws (ErosionLaw.hpp).
\*---------------------------------------------------------------------------*/
#include "bulking/ErosionLaw.hpp"

#include "bulking/Bernard2014.hpp"
#include "bulking/FagentsBaloga2006.hpp"

#include <map>

namespace gf
{

namespace
{

std::map<std::string, ErosionLaw::Factory>& table()
{
    static std::map<std::string, ErosionLaw::Factory> laws
    {
        {"bernard2014", [](const Dictionary& c, double d43)
            { return std::unique_ptr<ErosionLaw>(new Bernard2014(c, d43)); }},
        {"fagentsBaloga2006", [](const Dictionary& c, double d43)
            { return std::unique_ptr<ErosionLaw>(new FagentsBaloga2006(c, d43)); }},
    };
    return laws;
}

std::string joined(const std::vector<std::string>& words)
{
    std::string text;
    for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
    return text;
}

} // namespace


std::unique_ptr<ErosionLaw> ErosionLaw::New(const std::string& name, const Dictionary& coeffs, double d43)
{
    const auto found = table().find(name);
    if (found == table().end())
    {
        throw Error("bulking: unknown erosion law '" + name + "'; valid laws: " + joined(names()))
            .forKeyword("models");
    }
    return found->second(coeffs, d43);
}


std::vector<std::string> ErosionLaw::names()
{
    std::vector<std::string> list;
    for (const auto& entry : table()) list.push_back(entry.first);   // std::map: sorted
    return list;
}


void ErosionLaw::add(const std::string& name, Factory factory)
{
    table()[name] = std::move(factory);
}


Error ErosionLaw::unknownParameter(const std::string& name) const
{
    return Error("bulking: erosion law " + type() + " has no parameter '" + name
                 + "'; its parameters: " + joined(parameterNames()));
}

} // namespace gf
