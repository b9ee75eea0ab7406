/*---------------------------------------------------------------------------*\
Description
    Fagents & Baloga 2006 erosion law (FagentsBaloga2006.hpp).
\*---------------------------------------------------------------------------*/
#include "bulking/FagentsBaloga2006.hpp"

#include <sstream>

namespace gf
{

FagentsBaloga2006::FagentsBaloga2006(const Dictionary& coeffs, double)
{
    lambda_ = coeffs.lookupOrDefault<double>("lambda", "m^-1", paperLambda);
    settlingVelocity_ = coeffs.lookupOrDefault<double>("vs", "m/s", paperSettlingVelocity);
    fermi_ = coeffs.lookupOrDefault<double>("fermi", uniformSlopeFermi);
    const Dictionary densities = coeffs.isDict("densities") ? coeffs.subDict("densities") : coeffs;
    rho_ = densities.lookupOrDefault<double>("rho", "kg/m^3", paperBulkDensity);
    rhoS_ = densities.lookupOrDefault<double>("rhoS", "kg/m^3", paperSolidDensity);
    rhoMax_ = densities.lookupOrDefault<double>("rhoMax", "kg/m^3", paperMaxFlowDensity);
    rho0_ = densities.lookupOrDefault<double>("rho0", "kg/m^3", paperSourceDensity);
    rhoAir_ = densities.lookupOrDefault<double>("rhoAir", "kg/m^3", airDensity);

    if (!(fermi_ >= 0.0 && fermi_ <= 1.0))
    {
        throw coeffs.error("bulking: fagentsBaloga2006 fermi " + std::to_string(fermi_)
                           + " must be in [0, 1]", "fermi");
    }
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
