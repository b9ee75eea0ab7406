/*---------------------------------------------------------------------------*\
Description
    One PIV vector field of a side view (piv/<view>/NNNNNN.vti): a regular
    grid in the x-z plane of the chute (metres; index j = 0 is the lowest z,
    x fastest), u and w in px/frame (w positive up), and the flag of each
    vector (0 valid, 1 replaced by interpolation, 2 masked / no data).

    Only valid vectors (flag 0, finite u and w) become samples: interpolated
    and masked vectors are not measurements. read() refuses a field with a
    vector flagged valid whose u or w is not finite (pivFoam never writes
    one), naming the file, so that no profile is rebuilt from it.

Usage
    gf::PivField f = gf::PivField::read(path);       // u, w, flag, origin, spacing
    f.time = times.at(index);
    std::vector<gf::VelocitySample> s = f.validSamples();   // vx = u, vz = w, weight 1
\*---------------------------------------------------------------------------*/
#pragma once

#include "profiles/ProfileAccumulator.hpp"

#include <filesystem>
#include <vector>

namespace gf
{

class PivField
{
public:
    static constexpr int validFlag = 0;

    int nx = 0, nz = 0;
    double x0 = 0, z0 = 0;      //!< centre of the first window [m]
    double dx = 1, dz = 1;      //!< vector spacing [m]
    double time = 0;            //!< [s]
    std::vector<float> u, w;    //!< [px/frame]
    std::vector<float> flag;

    double x(int i) const { return x0 + i*dx; }
    double z(int j) const { return z0 + j*dz; }
    bool valid(std::size_t k) const;

    //- Valid vectors as samples (vx = u, vy = 0, vz = w, weight 1), optionally
    //  only those with xMin <= x <= xMax
    std::vector<VelocitySample> validSamples() const;
    std::vector<VelocitySample> validSamples(double xMin, double xMax) const;

    //- Read u, w, flag and the grid of a pivFoam .vti; gf::Error naming the file
    static PivField read(const std::filesystem::path& path);
};

} // namespace gf
