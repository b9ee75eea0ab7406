/*---------------------------------------------------------------------------*\
Description
    One instantaneous velocity profile of a column of the flow: heights z from
    the flume base upward, downslope velocity u, and optionally the standard
    error sigma of each point (used as fit weights 1/sigma^2). A NaN velocity
    marks a height without data (masked, empty bin); it is skipped.
    Optionally the granular temperature T of each height (for the maps).

Usage
    gf::VelocityProfile p;
    p.z = {...};  p.u = {...};          // same length
    p.sigma = {...};                    // empty, or same length
\*---------------------------------------------------------------------------*/
#pragma once

#include <vector>

namespace gf
{

struct VelocityProfile
{
    std::vector<double> z;       //!< [m] above the flume base
    std::vector<double> u;       //!< [m/s] (or any one velocity unit with the threshold)
    std::vector<double> sigma;   //!< standard error of u, optional
    std::vector<double> T;       //!< granular temperature [m^2/s^2], optional

    std::size_t size() const { return z.size(); }
};

} // namespace gf
