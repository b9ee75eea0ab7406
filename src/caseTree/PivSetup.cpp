/*---------------------------------------------------------------------------*\
Description
    gf::PivSetup (see the header).
\*---------------------------------------------------------------------------*/
#include "caseTree/PivSetup.hpp"

#include "caseTree/Application.hpp"
#include "caseTree/Format.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

std::string PivSetup::entriesText(int indent) const
{
    const std::string pad(std::size_t(std::max(0, indent)), ' ');
    std::ostringstream s;
    s << pad << "pixelSize       " << formatNumber(pixelSize) << " [m];\n"
      << pad << "d43             " << formatNumber(d43) << " [m];       // 0: unknown\n"
      << pad << "pairInterval    " << formatNumber(pairInterval) << " [s];   // between the frames of a pair\n"
      << pad << "windowSizes     (";
    for (std::size_t i = 0; i < windowSizes.size(); ++i) s << (i ? " " : "") << windowSizes[i];
    s << ");   // px, as used\n";
    if (pixelsPerD43() > 0.0)
    {
        s << pad << "// " << formatNumber(pixelsPerD43(), 4) << " px per d43\n";
    }
    return s.str();
}


std::string PivSetup::dictionaryText() const
{
    return "/*--------------------------------*- C++ -*----------------------------------*\\\n"
           "  " + versionString() + "\n"
           "\\*---------------------------------------------------------------------------*/\n"
           "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n"
           "    object      pivSetup;\n}\n"
           "// Written by pivFoam: the camera and PIV settings of the fields in this folder\n"
           "// (calibratePIV carries them into constant/pivCalibration; granularProfiles\n"
           "// compares them before it applies k)\n\n" + entriesText();
}


PivSetup PivSetup::fromDict(const Dictionary& dict)
{
    PivSetup s;
    s.pixelSize = dict.lookup<double>("pixelSize", "m");
    s.d43 = dict.lookupOrDefault<double>("d43", "m", 0.0);
    s.pairInterval = dict.lookup<double>("pairInterval", "s");
    s.windowSizes = dict.lookup<std::vector<int>>("windowSizes");
    if (!(s.pixelSize > 0.0) || !(s.pairInterval > 0.0) || !(s.d43 >= 0.0) || s.windowSizes.empty())
    {
        throw dict.error("a PIV setup needs pixelSize > 0, pairInterval > 0, d43 >= 0 and windowSizes");
    }
    return s;
}


PivSetup PivSetup::read(const std::string& path)
{
    return fromDict(Dictionary::read(path));
}


std::vector<std::string> PivSetup::mismatches
(
    const PivSetup& other, const std::string& thisName, const std::string& otherName
) const
{
    std::vector<std::string> out;
    const auto differs = [](double a, double b)
    {
        return a > 0.0 && b > 0.0 && std::abs(a - b) > tolerance*std::max(a, b);
    };
    if (differs(pixelsPerD43(), other.pixelsPerD43()))
    {
        out.push_back(formatNumber(pixelsPerD43(), 4) + " px per d43 in " + thisName + ", "
                      + formatNumber(other.pixelsPerD43(), 4) + " in " + otherName);
    }
    if (differs(pairInterval, other.pairInterval))
    {
        out.push_back("a pair interval of " + formatNumber(pairInterval, 4) + " s in " + thisName + ", "
                      + formatNumber(other.pairInterval, 4) + " s in " + otherName);
    }
    if (!windowSizes.empty() && !other.windowSizes.empty() && windowSizes != other.windowSizes)
    {
        const auto list = [](const std::vector<int>& w)
        {
            std::string s = "(";
            for (std::size_t i = 0; i < w.size(); ++i) s += (i ? " " : "") + std::to_string(w[i]);
            return s + ") px";
        };
        out.push_back("windows " + list(windowSizes) + " in " + thisName + ", " + list(other.windowSizes)
                      + " in " + otherName);
    }
    return out;
}

} // namespace gf
