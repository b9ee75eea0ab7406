/*---------------------------------------------------------------------------*\
Description
    Column profiles of PIV fields (read with gf::PivField::read, the one
    reader of pivFoam's fields, as granularProfiles).
\*---------------------------------------------------------------------------*/
#include "boundary/PivColumn.hpp"

#include "caseDict/Error.hpp"
#include "profiles/PivField.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace gf
{



PivColumn::PivColumn(double width, std::optional<double> centre, double velocityScale)
:
    width_(width),
    centre_(centre),
    velocityScale_(velocityScale)
{
    if (!(width > 0.0))
    {
        throw Error("boundary: columnWidth must be > 0").forKeyword("columnWidth");
    }
    if (!(velocityScale > 0.0))
    {
        throw Error("boundary: the velocity scale pixelSize*frameRate must be > 0");
    }
}


namespace
{

// Indices i of the columns of vectors inside the sampled column
std::vector<int> columnIndices(const PivField& f, double width, const std::optional<double>& centre,
                               const std::filesystem::path& file)
{
    const double xLow = f.x0 - 0.5*f.dx, xHigh = f.x0 + (f.nx - 0.5)*f.dx;
    const double imageWidth = xHigh - xLow;
    std::ostringstream msg;
    if (width > imageWidth*(1.0 + 1e-9))
    {
        msg << "boundary: columnWidth " << width << " m is wider than the PIV field ("
            << imageWidth << " m, " << f.nx << " vectors of " << f.dx << " m)";
        throw Error(msg.str()).at(file.string()).forKeyword("columnWidth");
    }
    const double xc = centre ? *centre : 0.5*(xLow + xHigh);
    if (xc - 0.5*width < xLow - 1e-9*imageWidth || xc + 0.5*width > xHigh + 1e-9*imageWidth)
    {
        msg << "boundary: the column " << xc - 0.5*width << " .. " << xc + 0.5*width
            << " m leaves the PIV field (" << xLow << " .. " << xHigh << " m)";
        throw Error(msg.str()).at(file.string()).forKeyword("columnCentre");
    }
    std::vector<int> indices;
    for (int i = 0; i < f.nx; ++i)
    {
        if (std::abs(f.x0 + i*f.dx - xc) <= 0.5*width + 1e-9*f.dx) indices.push_back(i);
    }
    if (indices.empty())
    {
        msg << "boundary: the column of width " << width << " m at x = " << xc
            << " m holds no vector (spacing " << f.dx << " m)";
        throw Error(msg.str()).at(file.string()).forKeyword("columnWidth");
    }
    return indices;
}


} // namespace


VelocityProfile PivColumn::sample(const std::filesystem::path& vti) const
{
    const PivField f = PivField::read(vti);
    const std::vector<int> columns = columnIndices(f, width_, centre_, vti);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double s = velocityScale_;
    VelocityProfile p;
    for (int j = 0; j < f.nz; ++j)
    {
        double n = 0, su = 0, suu = 0, sw = 0, sww = 0;
        for (int i : columns)
        {
            const std::size_t k = std::size_t(j)*f.nx + i;
            // only measured vectors (flag 0, finite), as granularProfiles: a replaced
            // vector (flag 1) is an interpolation of its neighbours, not data
            if (!f.valid(k)) continue;
            const double w = f.w[k];
            n += 1; su += f.u[k]; suu += f.u[k]*f.u[k]; sw += w; sww += w*w;
        }
        p.z.push_back(f.z0 + j*f.dz);
        if (n == 0)
        {
            p.u.push_back(nan); p.sigma.push_back(nan); p.T.push_back(nan);
            continue;
        }
        const double mu = su/n, mw = sw/n;
        const double varU = n > 1 ? std::max(0.0, (suu - n*mu*mu)/(n - 1)) : nan;
        const double varW = n > 1 ? std::max(0.0, (sww - n*mw*mw)/(n - 1)) : nan;
        p.u.push_back(mu*s);
        p.sigma.push_back(n > 1 ? std::sqrt(varU/n)*s : nan);
        p.T.push_back(0.5*(varU + varW)*s*s);
    }
    return p;
}

} // namespace gf
