/*---------------------------------------------------------------------------*\
Description
    gf::MuIChuteSolver (see the header).
\*---------------------------------------------------------------------------*/
#include "continuum/MuIChuteSolver.hpp"

#include "continuum/MuIRheology.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

constexpr double pi = 3.14159265358979323846;

//- Value of the grid profile f at height zq (linear interpolation, f(h) above h)
double interpolate(const std::vector<double>& z, const std::vector<double>& f, double zq)
{
    if (zq <= z.front()) return f.front();
    if (zq >= z.back()) return f.back();
    const double dz = z[1] - z[0];
    const std::size_t i = std::min<std::size_t>(std::size_t(zq/dz), z.size() - 2);
    const double w = (zq - z[i])/dz;
    return (1.0 - w)*f[i] + w*f[i + 1];
}

//- Mean of f over [a, b] by Simpson-like dense sampling of the interpolant
double binMean(const std::vector<double>& z, const std::vector<double>& f, double a, double b)
{
    constexpr int samples = 32;
    double sum = 0.0;
    for (int k = 0; k < samples; ++k)
    {
        sum += interpolate(z, f, a + (k + 0.5)*(b - a)/samples);
    }
    return sum/samples;
}

//- The fixed point of packing and flow height: φ(I) and h (from the holdup) until φ changes by
//  less than the tolerance; fills s.z, s.pressure, s.inertialNumber and phi; returns h
double packing(const MuIProperties& p, const MuIRheology& law, const MuINumerics& numerics,
               MuIChuteSolution& s, std::vector<double>& phi)
{
    const double muR = p.rollingResistance;
    const double tanTheta = std::tan(p.slope);
    const int n = numerics.gridPoints;
    const double phiRest = p.solidFraction - p.rollingDilation*muR;
    const double holdup = p.solidFraction*p.flowHeight;
    const double rhoG = p.density*p.gravity;
    const double wallCoefficient = p.wallFriction > 0.0 ? 2.0*p.wallFriction/p.channelWidth : 0.0;

    phi.assign(n + 1, phiRest);
    std::vector<double> column(n + 1), wallLoad(n + 1), muEff(n + 1);
    s.z.assign(n + 1, 0.0);
    s.inertialNumber.assign(n + 1, 0.0);
    s.pressure.assign(n + 1, 0.0);

    double h = 0.0;
    bool converged = false;
    for (int iter = 1; iter <= numerics.maxIterations; ++iter)
    {
        // holdup fixes h: ∫_0^1 φ dζ h = holdup
        double meanPhi = 0.0;
        for (int i = 0; i < n; ++i) meanPhi += 0.5*(phi[i] + phi[i + 1]);
        meanPhi /= n;
        h = holdup/meanPhi;
        const double dz = h/n;

        column[n] = 0.0;
        wallLoad[n] = 0.0;
        for (int i = n; i >= 0; --i)
        {
            s.z[i] = i*dz;
            if (i < n)
            {
                column[i] = column[i + 1] + 0.5*dz*(phi[i] + phi[i + 1]);
            }
            s.pressure[i] = rhoG*std::cos(p.slope)*column[i];
            if (i < n)
            {
                wallLoad[i] = wallLoad[i + 1] + 0.5*dz*(s.pressure[i] + s.pressure[i + 1]);
            }
        }

        double change = 0.0;
        for (int i = 0; i <= n; ++i)
        {
            // at the surface P -> 0 and τ/P -> tan θ
            muEff[i] = i == n ? tanTheta
                     : (rhoG*std::sin(p.slope)*column[i] - wallCoefficient*wallLoad[i])/s.pressure[i];
            s.inertialNumber[i] = law.inertialNumber(muEff[i]);
            const double phiNew = std::max(phiRest - p.dilatancy*s.inertialNumber[i], 0.05);
            change = std::max(change, std::abs(phiNew - phi[i]));
            phi[i] = phiNew;
        }
        s.iterations = iter;
        if (change <= numerics.tolerance)
        {
            converged = true;
            break;
        }
    }
    if (!converged)
    {
        throw Error("muIChuteSolver: packing and flow height did not converge in "
                    + std::to_string(numerics.maxIterations) + " iterations");
    }

    return h;
}

//- Shear rate, velocity (no slip at z = 0) and temperature on the grid of n + 1 points
void velocityAndTemperature(const MuIProperties& p, double h, int n, MuIChuteSolution& s)
{
    // shear rate, velocity (no slip at z = 0) and temperature
    const double dz = h/n;
    const double temperatureScale =
        p.temperatureCoefficient/(1.0 - p.restitution*p.restitution)*(1.0 - p.pivTemperatureLoss);
    std::vector<double> shearRate(n + 1);
    s.u.assign(n + 1, 0.0);
    s.T.assign(n + 1, 0.0);
    for (int i = 0; i <= n; ++i)
    {
        shearRate[i] = s.inertialNumber[i]*std::sqrt(s.pressure[i]/p.density)/p.particleDiameter;
        const double gd = shearRate[i]*p.particleDiameter;
        // PIV's random displacement error adds its variance to every bin alike
        s.T[i] = temperatureScale*gd*gd + p.pivNoiseFloor*p.gravity*p.particleDiameter;
        if (i > 0)
        {
            s.u[i] = s.u[i - 1] + 0.5*dz*(shearRate[i - 1] + shearRate[i]);
        }
    }

}

//- Bin means of u, T and φ over bins of `bin` from the base to h
void binProfiles(double bin, double h, MuIChuteSolution& s)
{
    const int bins = int(std::ceil(h/bin - 1e-9));
    for (int k = 0; k < bins; ++k)
    {
        const double lo = k*bin;
        const double hi = std::min((k + 1)*bin, h);
        s.binZ.push_back((k + 0.5)*bin);
        s.binU.push_back(binMean(s.z, s.u, lo, hi));
        s.binT.push_back(binMean(s.z, s.T, lo, hi));
        s.binPhi.push_back(binMean(s.z, s.solidFraction, lo, hi));
    }
}

} // namespace


MuIChuteSolver::MuIChuteSolver(MuINumerics numerics)
:
    numerics_(numerics)
{}


MuIChuteSolution MuIChuteSolver::solve(const MuIProperties& p) const
{
    p.check();
    const double muR = p.rollingResistance;
    const MuIRheology law(p.muS + muR, p.mu2 + muR, p.I0);
    const double tanTheta = std::tan(p.slope);
    if (tanTheta >= law.mu2())
    {
        std::ostringstream msg;
        msg << "slope " << p.slope*180.0/pi << " deg: tan(slope) = " << tanTheta
            << " is at or above mu2 + rollingResistance = " << law.mu2()
            << ": no steady mu(I) flow";
        throw Error(msg.str());
    }

    MuIChuteSolution s;
    s.particleDiameter = p.particleDiameter;
    std::vector<double> phi;
    const double h = packing(p, law, numerics_, s, phi);
    velocityAndTemperature(p, h, numerics_.gridPoints, s);
    s.solidFraction = phi;
    s.flowHeight = h;
    s.surfaceVelocity = s.u[numerics_.gridPoints];
    for (std::size_t i = 1; i < s.z.size(); ++i)
    {
        s.holdup += 0.5*(s.solidFraction[i] + s.solidFraction[i - 1])*(s.z[i] - s.z[i - 1]);
    }
    binProfiles(numerics_.binHeight > 0.0 ? numerics_.binHeight : p.particleDiameter, h, s);
    return s;
}

} // namespace gf
