#include "profiles/PivField.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/VtkWriter.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace gf
{

namespace
{

std::vector<double> attributeValues(const std::string& element, const std::string& name,
                                    const std::filesystem::path& path)
{
    const std::string key = " " + name + "=\"";
    const auto begin = element.find(key);
    if (begin == std::string::npos)
    {
        throw Error("no " + name + " in the ImageData element").at(path.string());
    }
    const auto start = begin + key.size();
    const auto end = element.find('"', start);
    std::istringstream in(element.substr(start, end - start));
    std::vector<double> values;
    double v;
    while (in >> v)
    {
        values.push_back(v);
    }
    return values;
}

} // namespace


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


void PivField::readGrid(const std::filesystem::path& path, PivField& field)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw Error("cannot open PIV field").at(path.string());
    }
    std::string head(8192, '\0');
    in.read(&head[0], head.size());
    head.resize(static_cast<std::size_t>(in.gcount()));
    const auto begin = head.find("<ImageData");
    const auto end = head.find('>', begin);
    if (begin == std::string::npos || end == std::string::npos)
    {
        throw Error("not a VTK ImageData file").at(path.string());
    }
    const std::string element = head.substr(begin, end - begin);
    const auto extent = attributeValues(element, "WholeExtent", path);
    const auto origin = attributeValues(element, "Origin", path);
    const auto spacing = attributeValues(element, "Spacing", path);
    if (extent.size() != 6 || origin.size() != 3 || spacing.size() != 3)
    {
        throw Error("malformed ImageData element").at(path.string());
    }
    // x is axis 0; z is the next axis with more than one point (axis 1 when the
    // grid is written as nx x nz x 1, axis 2 when as nx x 1 x nz)
    int zAxis = 1;
    if (extent[3] - extent[2] < 0.5 && extent[5] - extent[4] > 0.5)
    {
        zAxis = 2;
    }
    field.x0 = origin[0] + extent[0]*spacing[0];
    field.dx = spacing[0];
    field.z0 = origin[zAxis] + extent[2*zAxis]*spacing[zAxis];
    field.dz = spacing[zAxis];
}


PivField PivField::read(const std::filesystem::path& path)
{
    PivField f;
    f.u = readVtiField(path, "u", &f.nx, &f.nz);
    f.w = readVtiField(path, "w");
    f.flag = readVtiField(path, "flag");
    const std::size_t n = std::size_t(f.nx)*f.nz;
    if (f.u.size() != n || f.w.size() != n || f.flag.size() != n)
    {
        throw Error("arrays u, w, flag differ in size").at(path.string());
    }
    readGrid(path, f);
    return f;
}

} // namespace gf
