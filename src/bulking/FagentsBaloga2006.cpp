/*---------------------------------------------------------------------------*\
Description
    Fagents & Baloga 2006 erosion law (FagentsBaloga2006.hpp).
\*---------------------------------------------------------------------------*/
#include "bulking/FagentsBaloga2006.hpp"

#include <sstream>

namespace gf
{

namespace
{

// beyond any granular flow: a grain settling at 100 m/s, a material or fluid denser than 1e5
// kg/m^3, an ambient fluid denser than 100 kg/m^3 (air is 1.23), λ above 1e6 m^-1
constexpr double largestLambda = 1e6;     // m^-1
constexpr double fastestSettling = 100.0; // m/s
constexpr double densest = 1e5;           // kg/m^3
constexpr double densestAmbient = 100.0;  // kg/m^3

} // namespace

FagentsBaloga2006::FagentsBaloga2006(const Dictionary& coeffs, double)
{
    // the documented ranges (docs/dictionaries.md, bulking), each at its keyword's line
    lambda_ = coeffs.requireRange("lambda", coeffs.lookupOrDefault<double>("lambda", "m^-1", paperLambda),
                                  0, largestLambda, true, "m^-1");
    settlingVelocity_ = coeffs.requireRange("vs",
        coeffs.lookupOrDefault<double>("vs", "m/s", paperSettlingVelocity), 0, fastestSettling, true, "m/s");
    fermi_ = coeffs.requireRange("fermi", coeffs.lookupOrDefault<double>("fermi", uniformSlopeFermi), 0, 1, true);
    const Dictionary densities = coeffs.isDict("densities") ? coeffs.subDict("densities") : coeffs;
    auto density = [&](const std::string& key, double deflt, double lo, double hi)
    {
        return densities.requireRange(key, densities.lookupOrDefault<double>(key, "kg/m^3", deflt), lo, hi,
                                      false, "kg/m^3");
    };
    rho_ = density("rho", paperBulkDensity, 0, densest);
    rhoS_ = density("rhoS", paperSolidDensity, 0, densest);
    rhoMax_ = density("rhoMax", paperMaxFlowDensity, 0, densest);
    rho0_ = density("rho0", paperSourceDensity, 0, densest);
    rhoAir_ = densities.requireRange("rhoAir", densities.lookupOrDefault<double>("rhoAir", "kg/m^3", airDensity),
                                     0, densestAmbient, true, "kg/m^3");

    if (!(rhoMax_ > rho0_))
    {
        throw densities.error("bulking: fagentsBaloga2006 needs rhoMax > rho0 (eq 11)", "rhoMax");
    }
    if (!(rhoS_ > rhoAir_))
    {
        throw densities.error("bulking: fagentsBaloga2006 needs rhoS > rhoAir (eq 12)", "rhoS");
    }
    setParameter("lambda", lambda_);
    setParameter("vs", settlingVelocity_);
}


double FagentsBaloga2006::bulking(const FlowState& flow) const
{
    return lambda_*flow.velocity*flow.thickness*(rhoMax_ - rho_)/(rhoMax_ - rho0_);
}


double FagentsBaloga2006::debulking() const
{
    return -settlingVelocity_*(rho_ - rhoAir_)/(rhoS_ - rhoAir_);
}


double FagentsBaloga2006::erosionRate(const FlowState& flow) const
{
    if (!(flow.velocity > 0.0) || !(flow.thickness > 0.0)) return 0.0;
    return fermi_*bulking(flow) + (1.0 - fermi_)*debulking();   // eq 10 without advection
}


double FagentsBaloga2006::parameter(const std::string& name) const
{
    if (name == "lambda") return lambda_;
    if (name == "vs") return settlingVelocity_;
    throw unknownParameter(name);
}


void FagentsBaloga2006::setParameter(const std::string& name, double value)
{
    if (!(value >= 0.0))
    {
        std::ostringstream msg;
        msg << "bulking: fagentsBaloga2006 " << name << " " << value << " must be >= 0";
        throw Error(msg.str()).forKeyword(name);
    }
    if (name == "lambda") lambda_ = value;
    else if (name == "vs") settlingVelocity_ = value;
    else throw unknownParameter(name);
}


std::pair<double, double> FagentsBaloga2006::parameterRange(const std::string& name) const
{
    if (name == "lambda") return {1e-4, 1e4};
    if (name == "vs") return {1e-7, 10.0};
    throw unknownParameter(name);
}


std::string FagentsBaloga2006::parameterUnits(const std::string& name) const
{
    if (name == "lambda") return "m^-1";
    if (name == "vs") return "m/s";
    throw unknownParameter(name);
}

} // namespace gf
