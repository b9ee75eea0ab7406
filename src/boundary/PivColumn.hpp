/*---------------------------------------------------------------------------*\
Description
    The velocity profile of a vertical column of one PIV field
    (piv/<view>/NNNNNN.vti, docs/formats.md): for each row of vectors j (z from
    the image origin upward), the mean downslope velocity u of the valid
    vectors (flag 0 only, as granularProfiles: flag 1 = replaced by
    interpolation, flag 2 = no data) whose x lies in the column, its
    standard error, and the instantaneous granular temperature of the row
    T = (var u + var w)/2 over the column (paper eq 3 evaluated in space, as
    §2.5 does for transient flows). Velocities are converted from px/frame to
    m/s with `velocityScale` = pixelSize * frameRate.

    The column is `width` wide, centred in the field or on `centre` (x, m).
    A column wider than the field, or one that leaves it, is an error.

Usage
    gf::PivColumn column(23*d43, std::nullopt, pixelSize*frameRate);
    gf::VelocityProfile p = column.sample(tree.piv("SV1") / "000010.vti");
\*---------------------------------------------------------------------------*/
#pragma once

#include "boundary/VelocityProfile.hpp"

#include <filesystem>
#include <optional>

namespace gf
{

class PivColumn
{
public:
    PivColumn(double width, std::optional<double> centre, double velocityScale);

    VelocityProfile sample(const std::filesystem::path& vti) const;

private:
    double width_;
    std::optional<double> centre_;
    double velocityScale_;
};

} // namespace gf
