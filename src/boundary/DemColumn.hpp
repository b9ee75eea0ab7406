/*---------------------------------------------------------------------------*\
Description
    The DEM-truth velocity profile of a vertical column of one frame
    (dem/frames/frame_NNNNNN.gfr): particles whose centre x lies in the column (all y,
    flowing and frozen alike) are binned by centre height from the flume base
    z = 0 in bins of `binHeight`; each bin gives the volume-weighted mean
    downslope velocity vx, its standard error, and the volume-weighted
    T_2D = (var vx + var vz)/2 (paper eq 2 evaluated in space, one frame).
    Empty bins are NaN. The column is centred in the frame's box in x, or on
    `centre`; a column wider than the box is an error.

Usage
    gf::DemColumn column(23*d43, std::nullopt, 0.5*d43);
    gf::VelocityProfile p = column.sample(gf::readFrame(path));
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/VelocityProfile.hpp"
#include "frames/FrameFile.hpp"

#include <optional>

namespace gf
{

class DemColumn
{
public:
    DemColumn(double width, std::optional<double> centre, double binHeight);

    VelocityProfile sample(const Frame& frame) const;

private:
    struct Bins
    {
        std::vector<double> volume, u, uu, w, ww;
        std::vector<int> count;
    };
    Bins bin(const Frame& frame) const;

    double width_;
    std::optional<double> centre_;
    double binHeight_;
};

} // namespace gf
