/*---------------------------------------------------------------------------*\
Description
    gf::MuIProperties (see the header).
\*---------------------------------------------------------------------------*/
#include "continuum/MuIProperties.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace gf
{

namespace
{

// deeper than any chute flow the model is for; 1e308 d43 gave NaN heights and an empty table
constexpr double maxFlowHeight = 10000.0;
constexpr double largestGrain = 1.0;             // m, as granularProperties' d43
constexpr int mostGridPoints = 10000000;
constexpr int mostIterations = 1000000;
constexpr double degreesPerRadian = 57.29577951308232;


using Member = double MuIProperties::*;

const std::map<std::string, Member>& memberTable()
{
    static const std::map<std::string, Member> table =
    {
        {"slope", &MuIProperties::slope},
        {"particleDiameter", &MuIProperties::particleDiameter},
        {"density", &MuIProperties::density},
        {"gravity", &MuIProperties::gravity},
        {"solidFraction", &MuIProperties::solidFraction},
        {"dilatancy", &MuIProperties::dilatancy},
        {"flowHeight", &MuIProperties::flowHeight},
        {"muS", &MuIProperties::muS},
        {"mu2", &MuIProperties::mu2},
        {"I0", &MuIProperties::I0},
        {"rollingResistance", &MuIProperties::rollingResistance},
        {"rollingDilation", &MuIProperties::rollingDilation},
        {"wallFriction", &MuIProperties::wallFriction},
        {"channelWidth", &MuIProperties::channelWidth},
        {"temperatureCoefficient", &MuIProperties::temperatureCoefficient},
        {"restitution", &MuIProperties::restitution},
        {"pivTemperatureLoss", &MuIProperties::pivTemperatureLoss},
        {"pivNoiseFloor", &MuIProperties::pivNoiseFloor},
    };
    return table;
}

Member member(const std::string& key)
{
    const auto& table = memberTable();
    const auto it = table.find(key);
    if (it == table.end())
    {
        std::string valid;
        for (const std::string& k : MuIProperties::keywords())
        {
            valid += (valid.empty() ? "" : " ") + k;
        }
        throw Error("unknown muIProperties keyword '" + key + "'; valid keywords: " + valid);
    }
    return it->second;
}

} // namespace


MuINumerics MuINumerics::read(const Dictionary& controlDict, double particleDiameter)
{
    Dictionary dict = controlDict;
    dict.setD43(particleDiameter);
    MuINumerics n;
    n.binHeight = dict.lookupOrDefault<double>("binHeight", "m", particleDiameter);
    n.gridPoints = dict.lookupOrDefault<int>("gridPoints", 800);
    n.tolerance = dict.lookupOrDefault<double>("tolerance", 1e-12);
    n.maxIterations = dict.lookupOrDefault<int>("maxIterations", 200);
    dict.checkKeywords({"application", "binHeight", "gridPoints", "tolerance", "maxIterations"});
    // the documented ranges (docs/dictionaries.md), each at its keyword's line: a bin of a
    // hundredth of a grain holds no grain
    dict.requireRange("binHeight", n.binHeight, 0.01*particleDiameter, maxFlowHeight*particleDiameter, true, "m");
    dict.requireRange("gridPoints", n.gridPoints, 20, mostGridPoints, true);
    dict.requireRange("tolerance", n.tolerance, 0, 1, false, "", true);   // the relative change that ends it
    dict.requireRange("maxIterations", n.maxIterations, 1, mostIterations, true);
    return n;
}


MuIProperties MuIProperties::read(const Dictionary& source)
{
    Dictionary dict = source;
    dict.checkKeywords(keywords());
    MuIProperties p;
    // before any [d43] value is converted with it
    p.particleDiameter = dict.requireRange("particleDiameter", dict.lookup<double>("particleDiameter", "m"),
                                           0, largestGrain, false, "m");
    dict.setD43(p.particleDiameter);
    p.slope = dict.lookup<double>("slope", "rad");
    dict.requireRange("slope", p.slope*degreesPerRadian, 0, 90, false, "deg", true);
    p.density = dict.lookupOrDefault<double>("density", "kg/m^3", p.density);
    p.gravity = dict.lookupOrDefault<double>("gravity", "m/s^2", p.gravity);
    p.solidFraction = dict.lookupOrDefault<double>("solidFraction", p.solidFraction);
    p.dilatancy = dict.lookupOrDefault<double>("dilatancy", p.dilatancy);
    p.flowHeight = dict.lookup<double>("flowHeight", "m");
    p.muS = dict.lookup<double>("muS");
    p.mu2 = dict.lookup<double>("mu2");
    p.I0 = dict.lookup<double>("I0");
    p.rollingResistance = dict.lookupOrDefault<double>("rollingResistance", p.rollingResistance);
    p.rollingDilation = dict.lookupOrDefault<double>("rollingDilation", p.rollingDilation);
    p.wallFriction = dict.lookupOrDefault<double>("wallFriction", p.wallFriction);
    p.channelWidth = dict.lookupOrDefault<double>("channelWidth", "m", p.channelWidth);
    p.temperatureCoefficient =
        dict.lookupOrDefault<double>("temperatureCoefficient", p.temperatureCoefficient);
    p.restitution = dict.lookupOrDefault<double>("restitution", p.restitution);
    p.pivTemperatureLoss = dict.lookupOrDefault<double>("pivTemperatureLoss", p.pivTemperatureLoss);
    p.pivNoiseFloor = dict.lookupOrDefault<double>("pivNoiseFloor", p.pivNoiseFloor);

    // the documented ranges (docs/dictionaries.md), each at its keyword's line; the lower
    // bounds are those of problems(), which checks the values set in memory too
    const double deepest = maxFlowHeight*p.particleDiameter;
    struct Range { const char* key; double lo, hi; bool closedLow, openHigh; const char* unit; };
    const Range ranges[] =
    {
        {"density", 0, 1e5, false, false, "kg/m^3"},
        {"gravity", 0, 1000, false, false, "m/s^2"},
        {"solidFraction", 0, 1, false, true, ""},
        {"dilatancy", 0, 10, true, false, ""},
        {"flowHeight", 0, deepest, false, false, "m"},
        {"muS", 0, 10, true, false, ""},
        {"mu2", 0, 10, true, false, ""},
        {"I0", 0, 100, false, false, ""},
        {"rollingResistance", 0, 10, true, false, ""},
        {"rollingDilation", 0, 100, true, false, ""},
        {"wallFriction", 0, 10, true, false, ""},
        {"channelWidth", 0, deepest, true, false, "m"},
        {"temperatureCoefficient", 0, 100, true, false, ""},
        {"restitution", 0, 1, true, true, ""},
        {"pivTemperatureLoss", 0, 1, true, true, ""},
        {"pivNoiseFloor", 0, 10, true, false, ""},
    };
    for (const Range& r : ranges)
    {
        dict.requireRange(r.key, p.get(r.key), r.lo, r.hi, r.closedLow, r.unit, r.openHigh);
    }

    if (p.wallFriction > 0.0 && p.channelWidth <= 0.0)
    {
        throw dict.error("wallFriction > 0 needs a positive channelWidth", "channelWidth");
    }
    // out-of-range values: at the line of the first (all of them listed)
    const auto problems = p.problems();
    if (!problems.empty())
    {
        std::string text;
        for (const auto& [key, message] : problems) text += (text.empty() ? "" : "; ") + message;
        const std::string& key = problems.front().first;
        throw dict.error(text, dict.found(key) ? key : "");
    }
    return p;
}


std::vector<std::string> MuIProperties::keywords()
{
    std::vector<std::string> keys;
    for (const auto& [key, m] : memberTable())
    {
        keys.push_back(key);
    }
    std::sort(keys.begin(), keys.end());
    return keys;
}


double MuIProperties::get(const std::string& key) const
{
    return this->*member(key);
}


void MuIProperties::set(const std::string& key, double value)
{
    this->*member(key) = value;
}


std::vector<std::pair<std::string, std::string>> MuIProperties::problems() const
{
    std::vector<std::pair<std::string, std::string>> found;
    if (!(particleDiameter > 0.0)) found.push_back({"particleDiameter", "particleDiameter must be positive"});
    if (!(density > 0.0)) found.push_back({"density", "density must be positive"});
    if (!(gravity > 0.0)) found.push_back({"gravity", "gravity must be positive"});
    if (!(slope > 0.0 && slope < 1.5707963267948966)) found.push_back({"slope", "slope must be in (0, 90) deg"});
    if (!(solidFraction > 0.0 && solidFraction < 1.0)) found.push_back({"solidFraction", "solidFraction must be in (0, 1)"});
    if (!(dilatancy >= 0.0)) found.push_back({"dilatancy", "dilatancy must not be negative"});
    if (!(flowHeight > 0.0 && flowHeight <= maxFlowHeight*particleDiameter))
    {
        found.push_back({"flowHeight", "flowHeight must be positive and at most "
                                       + std::to_string(int(maxFlowHeight)) + " d43"});
    }
    if (!(rollingResistance >= 0.0)) found.push_back({"rollingResistance", "rollingResistance must not be negative"});
    if (!(rollingDilation >= 0.0)) found.push_back({"rollingDilation", "rollingDilation must not be negative"});
    if (!(solidFraction - rollingDilation*rollingResistance > 0.05))
        found.push_back({"rollingDilation", "rollingDilation*rollingResistance leaves no solid fraction"});
    if (!(wallFriction >= 0.0)) found.push_back({"wallFriction", "wallFriction must not be negative"});
    if (wallFriction > 0.0 && !(channelWidth > 0.0)) found.push_back({"wallFriction", "wallFriction needs channelWidth"});
    if (!(temperatureCoefficient >= 0.0)) found.push_back({"temperatureCoefficient", "temperatureCoefficient must not be negative"});
    if (!(restitution >= 0.0 && restitution < 1.0)) found.push_back({"restitution", "restitution must be in [0, 1)"});
    if (!(pivTemperatureLoss >= 0.0 && pivTemperatureLoss < 1.0))
        found.push_back({"pivTemperatureLoss", "pivTemperatureLoss must be in [0, 1)"});
    if (!(pivNoiseFloor >= 0.0)) found.push_back({"pivNoiseFloor", "pivNoiseFloor must not be negative"});
    if (!(muS >= 0.0 && mu2 > muS && I0 > 0.0)) found.push_back({"muS", "need 0 <= muS < mu2 and I0 > 0"});
    return found;
}


void MuIProperties::check() const
{
    std::string text;
    for (const auto& [key, message] : problems()) text += (text.empty() ? "" : "; ") + message;
    if (!text.empty())
    {
        throw Error("muIProperties: " + text);
    }
}

} // namespace gf
