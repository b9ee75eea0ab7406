#include "profiles/PivField.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/VtkWriter.hpp"

#include <cmath>

namespace gf
{



bool PivField::valid(std::size_t k) const
{
    return std::lround(flag[k]) == validFlag && std::isfinite(u[k]) && std::isfinite(w[k]);
}


std::vector<VelocitySample> PivField::validSamples() const
{
    return validSamples(-HUGE_VAL, HUGE_VAL);
}


std::vector<VelocitySample> PivField::validSamples(double xMin, double xMax) const
{
    std::vector<VelocitySample> out;
    out.reserve(u.size());
    for (int j = 0; j < nz; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            const std::size_t k = std::size_t(j)*nx + i;
            const double xi = x(i);
            if (valid(k) && xi >= xMin && xi <= xMax)
            {
                out.push_back({xi, 0.0, z(j), u[k], 0.0, w[k], 1.0});
            }
        }
    }
    return out;
}


PivField PivField::read(const std::filesystem::path& path)
{
    const VtiData data = readVti(path);
    PivField f;
    f.nx = data.nx;
    f.nz = data.nz;
    f.x0 = data.origin[0];
    f.z0 = data.origin[1];
    f.dx = data.spacing[0];
    f.dz = data.spacing[1];
    f.u = data.field("u");
    f.w = data.field("w");
    f.flag = data.field("flag");
    const std::size_t n = std::size_t(f.nx)*f.nz;
    if (f.u.size() != n || f.w.size() != n || f.flag.size() != n)
    {
        throw Error("arrays u, w, flag differ in size").at(path.string());
    }
    // pivFoam writes NaN only with flag 2: a vector flagged valid without a
    // finite velocity is a damaged field, not one to leave out quietly
    long damaged = 0;
    std::size_t first = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        if (std::lround(f.flag[k]) == validFlag && !(std::isfinite(f.u[k]) && std::isfinite(f.w[k])))
        {
            if (damaged++ == 0) first = k;
        }
    }
    if (damaged > 0)
    {
        throw Error
        (
            std::to_string(damaged) + " of " + std::to_string(n) + " vectors are flagged valid (0) "
            "but have a non-finite u or w, the first at i = " + std::to_string(first % f.nx) + ", j = "
          + std::to_string(first / f.nx) + ": a damaged field (rerun pivFoam -overwrite on its pair)"
        ).at(path.string());
    }
    return f;
}

} // namespace gf
