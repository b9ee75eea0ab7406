/*---------------------------------------------------------------------------*\
Description
    The finite chute with an erodible bed (ErodibleChute.hpp).
\*---------------------------------------------------------------------------*/
#include "dem/ErodibleChute.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/Format.hpp"
#include "frames/FrameFile.hpp"
#include "dem/LammpsInput.hpp"
#include "dem/LammpsSession.hpp"
#include "granular/Material.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace gf
{

namespace
{

constexpr double gateThicknessD43 = 1.0;      // plate thickness of the gate [d43]
constexpr double lipThicknessD43 = 2.0;       // thickness of the lip block [d43]
constexpr double defaultOutletD43 = 10.0;     // chute beyond the lip [d43]
constexpr double bedCellD43 = 1.5;            // cells of the bed-top measurement [d43]

double positiveLength(const Dictionary& d, const std::string& key)
{
    const double v = d.lookup<double>(key, "m");
    if (!(v > 0) || !std::isfinite(v))
    {
        throw d.error("'" + key + "' must be > 0 (" + formatNumber(v) + " m given)", key);
    }
    return v;
}

// Shift every grain of `p` by (dx, 0, dz)
void shift(ChutePacking& p, double dx, double dz)
{
    for (auto& q : p.particles)
    {
        q.x += dx;
        q.z += dz;
    }
}

} // namespace


std::vector<std::string> ErodibleChute::keywords()
{
    std::vector<std::string> k{"slope", "size", "sizes/*/length", "sizes/*/width", "sizes/*/depth",
                               "packingFraction", "periodic"};
    for (const char* s : {"type", "depth", "gateOpening", "lipHeight", "releaseLength",
                          "releaseHeight", "outletLength", "psd"})
    {
        k.push_back(std::string("substrate/") + s);
    }
    return k;
}


ErodibleChute ErodibleChute::fromDict(Dictionary& dict, const Material& material)
{
    const double d43 = material.psd.d43();
    ErodibleChute e;
    e.d43 = d43;
    ChuteGeometry& g = e.chute;
    const Dictionary& s = ChuteGeometry::readShared(dict, g, d43, material.psd.maxDiameter(),
        false, "an erodible bed needs a finite chute: set 'periodic no' (the bed is held by a "
               "lip and fed from a release box)");
    e.chuteLength = positiveLength(s, "length");
    const Dictionary& sub = dict.subDict("substrate");
    e.depth = positiveLength(sub, "depth");
    e.gateOpening = positiveLength(sub, "gateOpening");
    e.lipHeight = positiveLength(sub, "lipHeight");
    e.releaseLength = positiveLength(sub, "releaseLength");
    e.releaseHeight = positiveLength(sub, "releaseHeight");
    e.outletLength = sub.found("outletLength") ? positiveLength(sub, "outletLength")
                                               : defaultOutletD43*d43;
    // the LAMMPS box runs to the end of the outlet: 1e4 d43 (~9 m) is far beyond any flow
    if (sub.found("outletLength")) sub.requireRange("outletLength", e.outletLength, 0, 1e4*d43, false, "m");
    e.gateThickness = gateThicknessD43*d43;
    e.lipThickness = lipThicknessD43*d43;
    e.largest = std::max(material.psd.maxDiameter(), g.basePsd.maxDiameter());

    const double dMax = material.psd.maxDiameter();
    if (!(g.basePsd.maxDiameter() < g.width))
    {
        throw sub.subDict("psd").error("the base size distribution reaches "
            + formatNumber(g.basePsd.maxDiameter()) + " m, wider than the chute ("
            + formatNumber(g.width) + " m)", "d43");
    }
    ChuteGeometry::checkGrainCount(sub, "depth", (e.chuteLength*e.depth + e.releaseLength*e.releaseHeight)*g.width,
                                   g.packingFraction, d43);
    for (const char* key : {"depth", "releaseHeight", "releaseLength"})
    {
        ChuteGeometry::atLeastTwoGrains(sub, key, dMax);
    }
    if (e.gateOpening > e.releaseHeight)
    {
        throw sub.error("gateOpening " + formatNumber(e.gateOpening) + " m is larger than the "
                        "release box (releaseHeight " + formatNumber(e.releaseHeight) + " m)",
                        "gateOpening");
    }
    const double domainHeight = e.depth + e.releaseHeight;
    if (e.lipHeight > domainHeight)
    {
        throw sub.error("lipHeight " + formatNumber(e.lipHeight) + " m is higher than the domain "
                        "(bed depth + releaseHeight = " + formatNumber(domainHeight)
                        + " m, the top of the material at rest)", "lipHeight");
    }
    const double bedLength = e.chuteLength - e.releaseLength - e.gateThickness;
    if (!(bedLength >= 4*dMax))
    {
        throw s.error("length " + formatNumber(e.chuteLength) + " m leaves no bed downstream of "
                      "the release box (releaseLength " + formatNumber(e.releaseLength)
                      + " m + the gate)", "length");
    }
    g.length = e.xLength();
    g.depth = e.depth;
    return e;
}


ChutePacking ErodibleChute::pack
(
    const Material& material, double fillFraction, std::uint64_t seed,
    std::size_t* releaseGrains
) const
{
    // Bed (and the base under it) from the upstream wall to the lip, kept half a largest
    // grain away from both; ChutePacking wraps x, which only forbids overlaps across the
    // ends (harmless here)
    ChuteGeometry bedGeometry = chute;
    bedGeometry.length = chuteLength - largest;
    bedGeometry.depth = depth;
    ChutePacking bed = ChutePacking::generate(bedGeometry, material, fillFraction, seed);
    shift(bed, 0.5*largest, 0.0);

    // Release material above the inserted bed, inside the box
    ChuteGeometry boxGeometry = chute;
    boxGeometry.length = releaseLength - largest;
    boxGeometry.depth = releaseHeight;
    ChutePacking box = ChutePacking::generate(boxGeometry, material, fillFraction, seed + 1);
    double lowest = box.fillTop;
    for (const auto& q : box.particles)
    {
        if (q.type == 1) lowest = std::min(lowest, q.z - 0.5*q.d);
    }
    const double dz = bed.fillTop + 0.05*d43 - lowest;
    shift(box, 0.5*largest, dz);

    ChutePacking p;
    p.length = xLength();
    p.width = chute.width;
    p.density = material.density;
    p.baseTop = bed.baseTop;
    p.fillTop = box.fillTop + dz;
    p.particles = bed.particles;
    for (const auto& q : box.particles)
    {
        if (q.type == 1) p.particles.push_back(q);
    }
    if (releaseGrains) *releaseGrains = box.count(1);
    return p;
}


std::vector<std::string> ErodibleChute::regionCommands(double base) const
{
    const double g0 = gateX(), g1 = gateX() + gateThickness;
    const double closedBottom = base + std::max(0.5*depth, depth - d43);
    return
    {
        // the closed gate: a plate from one d43 below the nominal bed top upward
        "region gateClosed block " + formatNumber(g0) + ' ' + formatNumber(g1) + " INF INF " + formatNumber(closedBottom)
            + " INF side out units box",
        // grains inserted where the closed plate stands (removed before the first run)
        "region gateSlab block " + formatNumber(g0 - 0.5*largest) + ' ' + formatNumber(g1 + 0.5*largest)
            + " INF INF " + formatNumber(closedBottom - 0.5*largest) + " INF units box",
        "region lip block " + formatNumber(lipX()) + ' ' + formatNumber(lipX() + lipThickness) + " INF INF INF "
            + formatNumber(base + lipHeight) + " side out units box",
        "region outlet block " + formatNumber(outletStart()) + " INF INF INF INF INF units box"
    };
}


std::vector<std::string> ErodibleChute::clearGateCommands() const
{
    return {"delete_atoms region gateSlab compress no"};
}


std::vector<std::string> ErodibleChute::fixCommands
(
    const LammpsInput& input, const Material& m, bool gateOpen, long everySteps,
    std::uint64_t seed
) const
{
    std::vector<std::string> c;
    if (gateOpen)
    {
        c.push_back("region gateOpen block " + formatNumber(gateX()) + ' ' + formatNumber(gateX() + gateThickness)
                    + " INF INF " + formatNumber(bedTop + gateOpening) + " INF side out units box");
    }
    const auto walls = wallCommands(input, m, gateOpen);
    const std::size_t shared = input.wallCommands().size();   // floor, side walls: in modelCommands
    c.insert(c.end(), walls.begin() + static_cast<long>(shared), walls.end());
    if (gateOpen)
    {
        const auto outlet = outletCommands(everySteps, seed);
        c.insert(c.end(), outlet.begin(), outlet.end());
    }
    return c;
}


std::vector<std::string> ErodibleChute::wallCommands
(
    const LammpsInput& input, const Material& m, bool gateOpen
) const
{
    const std::string wall = input.contactArguments(m.wallFriction, m.wallFriction > 0);
    std::vector<std::string> c = input.wallCommands();   // floor, side walls
    c.push_back("fix upstreamWall flow wall/gran granular " + wall + " xplane 0 NULL");
    c.push_back("fix lip flow wall/gran/region granular " + wall + " region lip");
    c.push_back("fix gate flow wall/gran/region granular " + wall + " region "
                + (gateOpen ? "gateOpen" : "gateClosed"));
    return c;
}


std::vector<std::string> ErodibleChute::outletCommands(long everySteps, std::uint64_t seed) const
{
    // fix evaporate schedules its next deletion when it is defined: define it after
    // reset_timestep 0, or it stays idle until the old step count comes round again
    return {"fix outlet flow evaporate " + std::to_string(everySteps) + " 1000000 outlet "
            + std::to_string(seed % 900000000 + 1)};
}


std::vector<std::string> ErodibleChute::openGateCommands
(
    const LammpsInput& input, const Material& m
) const
{
    const std::string wall = input.contactArguments(m.wallFriction, m.wallFriction > 0);
    return
    {
        "unfix gate",
        "region gateOpen block " + formatNumber(gateX()) + ' ' + formatNumber(gateX() + gateThickness) + " INF INF "
            + formatNumber(bedTop + gateOpening) + " INF side out units box",
        "fix gate flow wall/gran/region granular " + wall + " region gateOpen"
    };
}


double ErodibleChute::measureBedTop(const ParticleArrays& a) const
{
    const double bedStart = gateX() + gateThickness, bedEnd = lipX();
    const double x0 = bedStart + 0.25*(bedEnd - bedStart), x1 = bedEnd - 0.25*(bedEnd - bedStart);
    const double cell = bedCellD43*d43;
    std::map<std::pair<long, long>, double> highest;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const double x = a.x[3*i];
        if (a.type[i] != 1 || x < x0 || x > x1) continue;
        const std::pair<long, long> key(std::lround(std::floor((x - x0)/cell)),
                                        std::lround(std::floor(a.x[3*i + 1]/cell)));
        const double top = a.x[3*i + 2] + a.radius[i];
        auto it = highest.find(key);
        if (it == highest.end()) highest[key] = top;
        else it->second = std::max(it->second, top);
    }
    if (highest.empty())
    {
        throw Error("erodible bed: no grain in the middle of the bed (x " + formatNumber(x0)
                    + " .. " + formatNumber(x1) + " m) after settling");
    }
    double sum = 0;
    for (const auto& h : highest) sum += h.second;
    return sum/highest.size();
}


std::string ErodibleChute::dictionaryText
(
    double base, double bed, double flowD43, double flowD32, double density
) const
{
    std::ostringstream os;
    os << chute.dictionaryText(base, flowD43, flowD32, density) << std::setprecision(9)
       << "\n// erodible bed (substrate erodible): heights from the floor z = 0, x from the"
          " upstream wall\n"
       << "substrate erodible;\n"
       << "bedTop " << bed << " [m];          // measured top of the settled bed (erosion datum)\n"
       << "bedDepth " << bed - base << " [m];\n"
       << "gateX " << gateX() << " [m];\n"
       << "gateOpening " << gateOpening << " [m];\n"
       << "gateBottom " << bed + gateOpening << " [m];\n"
       << "lipX " << lipX() << " [m];\n"
       << "lipTop " << base + lipHeight << " [m];\n"
       << "outletX " << outletStart() << " [m];\n"
       << "bedStart " << gateX() + gateThickness << " [m];\n"
       << "bedEnd " << lipX() << " [m];\n"
       << "windowCentre " << windowCentre() << " [m];   // middle of the bed: camera window\n";
    return os.str();
}

} // namespace gf
