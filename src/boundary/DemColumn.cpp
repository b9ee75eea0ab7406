/*---------------------------------------------------------------------------*\
Description
    Column profiles of DEM frames (DemColumn.hpp).
\*---------------------------------------------------------------------------*/
#include "boundary/DemColumn.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gf
{

DemColumn::DemColumn(double width, std::optional<double> centre, double binHeight)
:
    width_(width),
    centre_(centre),
    binHeight_(binHeight)
{
    if (!(width > 0.0)) throw Error("boundary: columnWidth must be > 0").forKeyword("columnWidth");
    if (!(binHeight > 0.0)) throw Error("boundary: binHeight must be > 0").forKeyword("binHeight");
}


DemColumn::Bins DemColumn::bin(const Frame& frame) const
{
    const double xLow = frame.box[0], xHigh = frame.box[1];
    std::ostringstream msg;
    if (width_ > (xHigh - xLow)*(1.0 + 1e-9))
    {
        msg << "boundary: columnWidth " << width_ << " m is wider than the DEM domain ("
            << xHigh - xLow << " m) of frame " << frame.index;
        throw Error(msg.str()).forKeyword("columnWidth");
    }
    const double xc = centre_ ? *centre_ : 0.5*(xLow + xHigh);
    if (xc - 0.5*width_ < xLow - 1e-12 || xc + 0.5*width_ > xHigh + 1e-12)
    {
        msg << "boundary: the column " << xc - 0.5*width_ << " .. " << xc + 0.5*width_
            << " m leaves the DEM domain (" << xLow << " .. " << xHigh << " m)";
        throw Error(msg.str()).forKeyword("columnCentre");
    }
    double zTop = 0.0;
    for (std::size_t i = 0; i < frame.size(); ++i) zTop = std::max(zTop, double(frame.z[i]));
    const std::size_t nBins = std::size_t(std::floor(zTop/binHeight_)) + 1;
    Bins b;
    b.volume.assign(nBins, 0.0); b.u = b.uu = b.w = b.ww = b.volume;
    b.count.assign(nBins, 0);
    constexpr double pi = 3.14159265358979323846;
    for (std::size_t i = 0; i < frame.size(); ++i)
    {
        if (std::abs(frame.x[i] - xc) > 0.5*width_ || frame.z[i] < 0.0f) continue;
        const std::size_t k = std::min(nBins - 1, std::size_t(frame.z[i]/binHeight_));
        const double d = frame.d[i], v = pi*d*d*d/6.0;
        b.volume[k] += v;
        b.u[k] += v*frame.vx[i]; b.uu[k] += v*frame.vx[i]*frame.vx[i];
        b.w[k] += v*frame.vz[i]; b.ww[k] += v*frame.vz[i]*frame.vz[i];
        b.count[k] += 1;
    }
    return b;
}


VelocityProfile DemColumn::sample(const Frame& frame) const
{
    const Bins b = bin(frame);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    VelocityProfile p;
    for (std::size_t k = 0; k < b.volume.size(); ++k)
    {
        p.z.push_back((k + 0.5)*binHeight_);
        if (b.count[k] == 0)
        {
            p.u.push_back(nan); p.sigma.push_back(nan); p.T.push_back(nan);
            continue;
        }
        const double mu = b.u[k]/b.volume[k], mw = b.w[k]/b.volume[k];
        const double varU = std::max(0.0, b.uu[k]/b.volume[k] - mu*mu);
        const double varW = std::max(0.0, b.ww[k]/b.volume[k] - mw*mw);
        p.u.push_back(mu);
        p.sigma.push_back(b.count[k] > 1 ? std::sqrt(varU/b.count[k]) : nan);
        p.T.push_back(0.5*(varU + varW));
    }
    return p;
}

} // namespace gf
