/*---------------------------------------------------------------------------*\
Description
    gf::VectorField: the result of one PIV pass on a regular grid of window
    centres, in image coordinates (x to the right, y DOWN, pixels). Row-major,
    x fastest, row 0 at the top of the image. u, v in pixels per pair.

    Flags per vector (gf::VectorFlag): valid, replaced (rejected by validation
    and filled by interpolation), masked (no data: masked window, or a
    rejected vector with no valid neighbour to interpolate from), rejected
    (an intermediate state inside the chain; never in a finished field).

Usage
    gf::VectorField f(grid);
    f.u[f.index(i, j)] = 1.0;  if (f.flag[k] == gf::VectorFlag::valid) ...
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/WindowGrid.hpp"

#include <cstdint>
#include <vector>

namespace gf
{

enum class VectorFlag : std::uint8_t
{
    valid = 0,
    replaced = 1,
    masked = 2,
    rejected = 3
};

class VectorField
{
public:
    VectorField() = default;
    explicit VectorField(const WindowGrid& grid)
    :
        grid(grid),
        u(grid.count(), 0.0), v(grid.count(), 0.0),
        peakRatio(grid.count(), 0.0), correlation(grid.count(), 0.0),
        flag(grid.count(), VectorFlag::valid)
    {}

    WindowGrid grid;
    std::vector<double> u, v;
    std::vector<double> peakRatio;
    std::vector<double> correlation;
    std::vector<VectorFlag> flag;

    int nx() const { return grid.nx; }
    int ny() const { return grid.ny; }
    std::size_t size() const { return u.size(); }
    std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * grid.nx + i; }
    std::size_t count(VectorFlag f) const
    {
        std::size_t n = 0;
        for (VectorFlag g : flag) n += (g == f);
        return n;
    }
};

} // namespace gf
