/*---------------------------------------------------------------------------*\
Description
    gf::pivBaseTop (see the header).
\*---------------------------------------------------------------------------*/
#include "profiles/PivBaseTop.hpp"

#include "caseDict/Error.hpp"
#include "profiles/PivField.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

PivBaseTop pivBaseTop
(
    const std::vector<std::filesystem::path>& fields, double threshold, double windowHalf,
    int persistence, std::size_t maxFields
)
{
    if (fields.empty()) throw Error("no PIV fields to find the base in");
    PivBaseTop base;
    base.threshold = threshold;
    const PivField first = PivField::read(fields.front());
    std::vector<double> sum(std::size_t(first.nz), 0.0);
    std::vector<long> count(std::size_t(first.nz), 0);
    const std::size_t n = std::min(maxFields, fields.size());
    for (std::size_t k = 0; k < n; ++k)
    {
        // evenly over the series, first and last included
        const std::size_t i = n > 1 ? k*(fields.size() - 1)/(n - 1) : 0;
        const PivField f = i == 0 ? first : PivField::read(fields[i]);
        if (f.nz != first.nz || f.nx != first.nx)
        {
            throw Error("a PIV field of another grid than the first").at(fields[i].string());
        }
        for (int j = 0; j < f.nz; ++j)
        {
            for (int c = 0; c < f.nx; ++c)
            {
                const std::size_t v = std::size_t(j)*std::size_t(f.nx) + std::size_t(c);
                if (!f.valid(v)) continue;
                sum[std::size_t(j)] += f.u[v];
                ++count[std::size_t(j)];
            }
        }
        ++base.fields;
    }
    for (int j = 0; j < first.nz; ++j)
    {
        if (count[std::size_t(j)] == 0) continue;      // a row without valid vectors: skipped
        base.rowZ.push_back(first.z(j));
        base.rowDisplacement.push_back(sum[std::size_t(j)]/double(count[std::size_t(j)]));
    }
    const std::vector<double>& u = base.rowDisplacement;
    auto moving = [&](std::size_t j) { return std::abs(u[j]) > threshold; };
    std::ostringstream where;
    where << " (mean downslope displacement per row of vectors, " << base.fields << " fields, threshold "
          << threshold << " px/frame)";
    if (u.empty()) throw Error("no valid PIV vectors to find the base in").at(fields.front().string());
    // the band starts at the lowest static row; the row at the image's edge (its windows touch
    // the border, where an undistorted frame repeats its last pixels) may read above the floor
    const std::size_t bottom = !moving(0) ? 0 : u.size() > 1 && !moving(1) ? 1 : u.size();
    if (bottom == u.size())
    {
        throw Error("no static band at the bottom of the view: the lowest rows of vectors already move at "
                    + std::to_string(u[0]) + (u.size() > 1 ? " and " + std::to_string(u[1]) : std::string())
                    + " px/frame" + where.str() + "; give baseTop in metres")
            .at(fields.front().string());
    }
    for (std::size_t j = bottom + 1; j + std::size_t(persistence) <= u.size(); ++j)
    {
        bool starts = true;
        for (int p = 0; p < persistence; ++p) starts = starts && moving(j + std::size_t(p));
        if (!starts) continue;
        // where |u| crosses the threshold between row j-1 (static) and row j
        const double a = std::abs(u[j - 1]), b = std::abs(u[j]);
        const double s = b > a ? std::clamp((threshold - a)/(b - a), 0.0, 1.0) : 0.0;
        base.crossing = base.rowZ[j - 1] + s*(base.rowZ[j] - base.rowZ[j - 1]);
        base.z = base.crossing + windowHalf;
        return base;
    }
    throw Error("nothing flows in the view: no row of vectors moves faster than the threshold" + where.str()
                + "; give baseTop in metres").at(fields.front().string());
}

} // namespace gf
