/*---------------------------------------------------------------------------*\
Description
    gf::MuIRheology: the μ(I) friction law of dense granular flow (GDR MiDi
    2004; Jop, Forterre & Pouliquen 2005, 2006),

        μ(I) = μ_s + (μ_2 - μ_s) / (I_0/I + 1),

    and its inverse I(μ) = I_0 (μ - μ_s)/(μ_2 - μ), which is zero at and
    below the yield friction μ_s (no flow) and has no value at or above μ_2
    (no steady flow: the law saturates).

Usage
    gf::MuIRheology law(0.38, 0.64, 0.279);      // glass beads, Jop et al. 2006
    double mu = law.friction(0.1);
    double I  = law.inertialNumber(std::tan(theta)); // throws when tan θ >= μ_2
\*---------------------------------------------------------------------------*/
#pragma once

namespace gf
{

class MuIRheology
{
public:
    //- Throws gf::Error unless 0 <= muS < mu2 and I0 > 0
    MuIRheology(double muS, double mu2, double I0);

    double muS() const { return muS_; }
    double mu2() const { return mu2_; }
    double I0() const { return I0_; }

    //- μ(I) for I >= 0
    double friction(double inertialNumber) const;

    //- I(μ): 0 for μ <= μ_s; throws gf::Error for μ >= μ_2
    double inertialNumber(double mu) const;

private:
    double muS_, mu2_, I0_;
};

} // namespace gf
