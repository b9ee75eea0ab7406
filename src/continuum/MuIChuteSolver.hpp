/*---------------------------------------------------------------------------*\
Description
    gf::MuIChuteSolver: steady, fully developed flow of a granular layer down
    a rough inclined plane with the μ(I) rheology (GDR MiDi 2004; Jop,
    Forterre & Pouliquen 2005, 2006).

    Momentum balance of the layer above height z (z base-normal, 0 at the
    rough base, h at the free surface), with two side walls a distance W
    apart, each with Coulomb friction μ_w against the pressure P:

        P(z)  = ρ_s g cos θ ∫_z^h φ dz'
        τ(z)  = ρ_s g sin θ ∫_z^h φ dz' - (2 μ_w / W) ∫_z^h P dz'
        μ(I(z)) = τ/P           (= tan θ - μ_w (h - z)/W for constant φ,
                                 Jop et al. 2005 eq. 3)

    I = γ̇ d / sqrt(P/ρ_s) gives γ̇(z); u(0) = 0 (no slip on the rough base),
    u(z) = ∫_0^z γ̇. Where μ_eff <= μ_s the layer does not shear.

    Packing: φ(z) = solidFraction - rollingDilation·μ_r - dilatancy·I(z); the
    holdup ∫_0^h φ dz = solidFraction·flowHeight is fixed, so h is found by
    fixed-point iteration together with φ(z).

    Rolling-resistance proxy (μ_r): shifts the whole friction law,
    μ_s → μ_s + μ_r and μ_2 → μ_2 + μ_r, and loosens the packing by
    κ μ_r (rollingDilation κ). Rolling resistance raises the macroscopic
    friction and lowers the solid fraction of sheared assemblies (Estrada,
    Azéma, Radjai & Taboada 2011, Phys. Rev. E 84, 011306); κ is a model
    choice (default 1), not a measured constant.

    Granular-temperature proxy: the local production–dissipation balance of
    dense kinetic theory (σγ̇ ∝ ρ d √T γ̇ against (1 - e²) ρ T^{3/2}/d,
    Haff 1983; Jenkins & Savage 1983) gives
        T = k_T (γ̇ d)^2 / (1 - e^2),
    with k_T = temperatureCoefficient. The reported T is multiplied by
    (1 - pivTemperatureLoss), the share of T that PIV's spatial averaging
    hides (the paper's T_DEM2D = 1.344 T_PIV is a loss of 0.256).

    Output: point profiles on the grid and bin averages over bins of
    binHeight from z = 0 (bin centre (k + 1/2) binHeight; the top bin is
    averaged over its part below h), flow height h and surface velocity u(h).

Usage
    gf::MuIChuteSolution s = gf::MuIChuteSolver(numerics).solve(properties);
    double us = s.surfaceVelocity;
    for (std::size_t k = 0; k < s.binZ.size(); ++k) ... s.binU[k], s.binT[k]
\*---------------------------------------------------------------------------*/
#pragma once

#include "continuum/MuIProperties.hpp"

#include <vector>

namespace gf
{

struct MuIChuteSolution
{
    // Grid profiles, z from 0 to flowHeight
    std::vector<double> z, u, T, inertialNumber, solidFraction, pressure;

    // Bin averages (binZ = bin centres [m])
    std::vector<double> binZ, binU, binT, binPhi;

    double holdup = 0.0;            //!< ∫_0^h φ dz [m] (trapezoid on the grid)

    double flowHeight = 0.0;        //!< m
    double surfaceVelocity = 0.0;   //!< m/s
    double particleDiameter = 0.0;  //!< m
    int iterations = 0;
};

class MuIChuteSolver
{
public:
    explicit MuIChuteSolver(MuINumerics numerics = MuINumerics());

    //- Throws gf::Error when tan θ reaches μ_2 + μ_r (no steady flow) or
    //  the iterations do not converge
    MuIChuteSolution solve(const MuIProperties& properties) const;

private:
    MuINumerics numerics_;
};

} // namespace gf
