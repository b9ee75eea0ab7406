/*---------------------------------------------------------------------------*\
Description
    VTK XML output through the VTK library (no ParaView needed), all atomic:
    .vti image data (binary, zlib-compressed), .vtp particles, and .pvd time
    collections for ParaView.

Usage
    gf::VtiImage img(nx, nz, {x0, z0}, {dx, dz});
    img.addField("u", uValues);                 // nx*nz values, x fastest
    img.addVectorField("U", ux, uz);            // stored as 3-vectors (x, 0, z)
    img.write(path);
    gf::VtpParticles p; p.setPoints(x, y, z); p.addField("d", d); p.write(path);
    gf::writePvd(dir / "piv.pvd", {{t0, "000001.vti"}, ...});
    for (const auto& [time, file] : gf::readPvd(dir / "piv.pvd")) ...
    std::vector<float> u = gf::readVtiField(path, "u", &nx, &nz);  // one array
    gf::VtiData d = gf::readVti(path);           // geometry and every array, one read
    d.field("u"); d.origin[0]; d.spacing[1];
\*---------------------------------------------------------------------------*/
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

class VtiImage
{
public:
    VtiImage(int nx, int nz, std::array<double, 2> origin, std::array<double, 2> spacing);

    void addField(const std::string& name, const std::vector<float>& values);
    void addVectorField(const std::string& name, const std::vector<float>& x,
                        const std::vector<float>& z);
    void write(const std::filesystem::path& path) const;

    int nx() const { return nx_; }
    int nz() const { return nz_; }

private:
    int nx_, nz_;
    std::array<double, 2> origin_, spacing_;
    std::vector<std::pair<std::string, std::vector<float>>> scalars_;
    std::vector<std::pair<std::string, std::vector<float>>> vectors_;  // interleaved xyz
};

class VtpParticles
{
public:
    void setPoints(const std::vector<float>& x, const std::vector<float>& y,
                   const std::vector<float>& z);
    void addField(const std::string& name, const std::vector<float>& values);
    void addVectorField(const std::string& name, const std::vector<float>& x,
                        const std::vector<float>& y, const std::vector<float>& z);
    void write(const std::filesystem::path& path) const;

private:
    std::vector<float> points_;  // interleaved xyz
    std::vector<std::pair<std::string, std::vector<float>>> scalars_;
    std::vector<std::pair<std::string, std::vector<float>>> vectors_;
};

//- A ParaView time collection; file names are written relative to the .pvd
void writePvd(const std::filesystem::path& path,
              const std::vector<std::pair<double, std::string>>& timesAndFiles);
//- The (time, file) entries of a .pvd as writePvd writes them, in file order
std::vector<std::pair<double, std::string>> readPvd(const std::filesystem::path& path);

//- A .vti read back: the image in the x-z plane (as VtiImage writes it) and its point arrays
struct VtiData
{
    int nx = 0, nz = 0;
    std::array<double, 2> origin{{0, 0}};    //!< x and z of the first point [m]
    std::array<double, 2> spacing{{0, 0}};   //!< point spacing in x and z [m]
    //- Scalar arrays, and each vector array's components as "<name>_0", "<name>_1", "<name>_2"
    std::map<std::string, std::vector<float>> arrays;
    std::string file;

    bool has(const std::string& name) const { return arrays.count(name) > 0; }
    //- The array; gf::Error naming the file when it is missing
    const std::vector<float>& field(const std::string& name) const;
};

//- Read a .vti once: geometry and every point array. A grid written nx x 1 x nz (z on the
//  third axis) is read the same way as nx x nz x 1.
VtiData readVti(const std::filesystem::path& path);

//- Read one point-data array of a .vti (scalar, or component `component` of a vector)
std::vector<float> readVtiField(const std::filesystem::path& path, const std::string& name,
                                int* nx = nullptr, int* nz = nullptr, int component = -1);

} // namespace gf
