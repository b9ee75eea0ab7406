/*---------------------------------------------------------------------------*\
Description
    Erosion law `fagentsBaloga2006`: Fagents & Baloga 2006 as written in the
    paper (§4.4, eqs 10-12):

        dh/dt = eps B + (1 - eps) D - d(h v_f)/dx                      (10)
        B     = lambda v_f h (rho_max - rho)/(rho_max - rho_0)         (11)
        D     = -v_s (rho - rho_air)/(rho_s - rho_air)                 (12)

    The exchange with the bed is eps B + (1 - eps) D, which is what this law
    returns as the erosion rate; the advective term d(h v_f)/dx moves material
    within the flow, not between flow and bed, and a single column cannot
    evaluate it. The Fermi function eps(x) is the constant `fermi` (0.5 on the
    paper's uniform slope). No flow (v_f <= 0 or h <= 0): rate 0.

    Units: the paper labels lambda "m s^-1", but with v_f in m/s and h in m,
    B is a rate in m/s only when lambda is in m^-1; the paper's numbers
    (1.8 and 0.95) are used with that reading.

    Property  | Description                               | Default (paper)   | Units
    lambda    | entrainment parameter (calibrated)        | 1.8               | m^-1
    vs        | settling velocity                         | 0.004             | m/s
    fermi     | Fermi function eps, constant              | 0.5               |
    rho       | bulk density of the granular material     | 1475.49           | kg/m^3
    rhoS      | solid density of the sand                 | 2500              | kg/m^3
    rhoMax    | maximum flow density                      | 1600.43           | kg/m^3
    rho0      | flow density at source                    | 1500.48           | kg/m^3
    rhoAir    | density of air (pore space)               | 1.23              | kg/m^3
    The densities may sit in a sub-dictionary `densities { }`.

Usage
    bulking { models (fagentsBaloga2006); fagentsBaloga2006Coeffs { lambda 1.8 [m^-1]; vs 0.004 [m/s]; } }
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/ErosionLaw.hpp"

namespace gf
{

// Paper §4.4 (analog experiments, 31.5 deg, 60 mm gate)
constexpr double paperBulkDensity = 1475.49;      // kg/m^3, rho
constexpr double paperSolidDensity = 2500.00;     // kg/m^3, rho_s
constexpr double paperMaxFlowDensity = 1600.43;   // kg/m^3, rho_max
constexpr double paperSourceDensity = 1500.48;    // kg/m^3, rho_0
constexpr double airDensity = 1.23;               // kg/m^3, rho_air
constexpr double paperLambda = 1.8;               // m^-1, 60 mm gate (Fig 10a)
constexpr double paperSettlingVelocity = 0.004;   // m/s, 60 mm gate (Fig 10a)
constexpr double uniformSlopeFermi = 0.5;         // eps(x) on a slope without a break

class FagentsBaloga2006 : public ErosionLaw
{
public:
    FagentsBaloga2006(const Dictionary& coeffs, double d43);

    std::string type() const override { return "fagentsBaloga2006"; }
    double erosionRate(const FlowState& flow) const override;

    //- Bulking B (eq 11) and debulking D (eq 12) terms [m/s]
    double bulking(const FlowState& flow) const;
    double debulking() const;

    std::vector<std::string> parameterNames() const override { return {"lambda", "vs"}; }
    double parameter(const std::string& name) const override;
    void setParameter(const std::string& name, double value) override;
    std::pair<double, double> parameterRange(const std::string& name) const override;
    std::string parameterUnits(const std::string& name) const override;

private:
    double lambda_, settlingVelocity_, fermi_;
    double rho_, rhoS_, rhoMax_, rho0_, rhoAir_;
};

} // namespace gf
