#include "granular/ChuteGeometry.hpp"

#include "caseDict/Dictionary.hpp"

#include <cmath>
#include <algorithm>
#include <iomanip>
#include <sstream>

namespace gf
{

const Dictionary& ChuteGeometry::sizeDict(const Dictionary& dict, std::string& size)
{
    size = dict.lookupChoiceOrDefault("size", {"paper", "small"}, "small");
    if (!dict.isDict("sizes"))
    {
        throw dict.error("sub-dictionary 'sizes' (small and paper domains) is missing", "sizes");
    }
    const Dictionary& sizes = dict.subDict("sizes");
    if (!sizes.isDict(size))
    {
        throw sizes.error("no sub-dictionary '" + size + "' for size " + size, size);
    }
    return sizes.subDict(size);
}

std::vector<std::string> ChuteGeometry::keywords()
{
    return {"slope", "size", "sizes/*/length", "sizes/*/width", "sizes/*/depth", "packingFraction",
            "periodic", "substrate/type", "substrate/psd"};
}


const Dictionary& ChuteGeometry::readShared
(
    Dictionary& dict, ChuteGeometry& g, double flowD43, double maxFlowDiameter, bool periodic,
    const std::string& whyNotPeriodic
)
{
    constexpr double pi = 3.14159265358979323846;
    dict.setD43(flowD43);
    g.slope = dict.lookup<double>("slope", "rad");
    if (!(g.slope > 0) || !(g.slope < 60.0*pi/180.0))
    {
        std::ostringstream msg;
        msg << "slope " << g.slope*180.0/pi << " deg is outside (0, 60) deg";
        throw dict.error(msg.str(), "slope");
    }
    const Dictionary& s = ChuteGeometry::sizeDict(dict, g.size);
    g.width = s.lookup<double>("width", "m");
    atLeastTwoGrains(s, "width", maxFlowDiameter);
    g.packingFraction = dict.requireRange("packingFraction",
        dict.lookupOrDefault<double>("packingFraction", 0.58), 0.1, 0.74, false, "", true);
    g.periodic = dict.lookupOrDefault<bool>("periodic", periodic);
    if (g.periodic != periodic)
    {
        throw dict.error(whyNotPeriodic, "periodic");
    }
    if (!dict.isDict("substrate"))
    {
        throw dict.error("sub-dictionary 'substrate' is missing", "substrate");
    }
    const Dictionary& sub = dict.subDict("substrate");
    g.substrateType = sub.lookup<std::string>("type");
    if (!sub.isDict("psd"))
    {
        throw sub.error("sub-dictionary 'psd' (base size distribution) is missing", "psd");
    }
    g.basePsd = ParticleSizeDistribution::fromDict(sub.subDict("psd"));
    return s;
}


void ChuteGeometry::atLeastTwoGrains(const Dictionary& d, const std::string& key,
                                     double maxFlowDiameter)
{
    const double v = d.lookup<double>(key, "m");
    if (!(v >= 2.0*maxFlowDiameter))
    {
        std::ostringstream msg;
        msg << "'" << key << "' = " << v << " m must be at least two of the largest flow grains ("
            << 2.0*maxFlowDiameter << " m)";
        throw d.error(msg.str(), key);
    }
}


ChuteGeometry ChuteGeometry::fromDict(Dictionary& dict, double flowD43, double maxFlowDiameter)
{
    ChuteGeometry g;
    const Dictionary& s = readShared(dict, g, flowD43, maxFlowDiameter, true,
                                     "only a periodic chute is implemented (periodic yes)");
    if (g.substrateType != "fixed")
    {
        throw dict.subDict("substrate").error("a fixed rough base is 'type fixed', not '"
                                              + g.substrateType + "'", "type");
    }
    g.length = s.lookup<double>("length", "m");
    g.depth = s.lookup<double>("depth", "m");
    for (const char* key : {"length", "depth"})
    {
        atLeastTwoGrains(s, key, maxFlowDiameter);
    }
    const char* largest = g.depth >= std::max(g.length, g.width) ? "depth" : g.width >= g.length ? "width" : "length";
    checkGrainCount(s, largest, g.length*g.width*g.depth, g.packingFraction, flowD43);
    const double smallest = std::min(g.length, g.width);
    if (!(g.basePsd.maxDiameter() < smallest))
    {
        std::ostringstream msg;
        msg << "substrate/psd: the base size distribution reaches " << g.basePsd.maxDiameter()
            << " m, larger than the domain (" << smallest << " m between walls or along x)";
        throw dict.subDict("substrate").subDict("psd").error(msg.str(), "d43");
    }
    return g;
}

void ChuteGeometry::checkGrainCount
(
    const Dictionary& sizes, const std::string& key, double volume, double packingFraction, double d43
)
{
    constexpr double pi = 3.14159265358979323846;
    const double grains = packingFraction*volume/(pi/6.0*d43*d43*d43);
    if (!(grains <= maxGrains))
    {
        std::ostringstream msg;
        msg << std::setprecision(3) << "the domain would hold about " << grains << " grains (" << key
            << " the largest size), more than " << maxGrains << " (the paper's domain holds ~1e4; a cluster"
            << " run of LAMMPS ~1e8):"
            << " is a size in [m] meant in [d43]?";
        throw sizes.error(msg.str(), key);
    }
}


std::string ChuteGeometry::dictionaryText
(
    double baseTop, double flowD43, double flowD32, double density
) const
{
    std::ostringstream os;
    os << std::setprecision(9);
    os << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
       << "    object chuteGeometry;\n}\n"
       << "// written by demChuteFoam: x downslope, y cross-slope, z base-normal, z = 0 floor\n\n"
       << "xLength " << length << " [m];\n"
       << "yLow 0 [m];\n"
       << "yHigh " << width << " [m];\n"
       << "baseTop " << baseTop << " [m];\n"
       << "periodic " << (periodic ? "yes" : "no") << ";\n"
       << "slope " << slope*180.0/3.14159265358979323846 << " [deg];\n"
       << "flowD43 " << flowD43 << " [m];\n"
       << "flowD32 " << flowD32 << " [m];\n"
       << "baseD43 " << basePsd.d43() << " [m];\n"
       << "density " << density << " [kg/m^3];\n";
    return os.str();
}

} // namespace gf
