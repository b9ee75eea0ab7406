/*---------------------------------------------------------------------------*\
Description
    DEM frame files dem/frames/frame_NNNNNN.gfr (docs/formats.md): one sample of
    every particle at one time. Little-endian binary:

        offset  type        what
        0       char[8]     magic "GFFRAME1"
        8       uint32      version (1)
        12      uint32      header size in bytes (offset of the first column)
        16      uint64      frame index
        24      float64     time [s]
        32      uint64      particle count N
        40      float64[6]  box xlo xhi ylo yhi zlo zhi [m]
        88      uint32      field count F
        92      char[8]*F   field names, NUL-padded: id type d x y z vx vy vz
        ...     float32[N]  one column per field, in that order

    SI units throughout (m, m/s). This is the only reader and writer of the
    format; every stage goes through it.

Usage
    gf::Frame f; f.index = 12; f.time = 2.5; f.resize(n); f.x[i] = ...;
    gf::writeFrame(dir / gf::frameFileName(12), f);      // atomic
    gf::Frame g = gf::readFrame(path);                   // gf::Error on a bad file
    for (const auto& p : gf::listFrames(dir)) ...        // sorted by index
\*---------------------------------------------------------------------------*/
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

struct Frame
{
    std::uint64_t index = 0;
    double time = 0.0;
    std::array<double, 6> box{{0, 0, 0, 0, 0, 0}};
    std::vector<float> id, type, d, x, y, z, vx, vy, vz;

    std::size_t size() const { return id.size(); }
    void resize(std::size_t n);
    //- The columns in file order, with their names
    std::vector<std::pair<const char*, std::vector<float>*>> columns();
    std::vector<std::pair<const char*, const std::vector<float>*>> columns() const;
};

constexpr const char* frameMagic = "GFFRAME1";
constexpr std::uint32_t frameVersion = 1;

std::string frameFileName(std::uint64_t index);   //!< "frame_000012.gfr"
void writeFrame(const std::filesystem::path& path, const Frame& frame);
Frame readFrame(const std::filesystem::path& path);
//- Only the header (index, time, box, count); cheap
Frame readFrameHeader(const std::filesystem::path& path);
//- *.gfr files of a folder sorted by name; gf::Error when the folder is missing
std::vector<std::filesystem::path> listFrames(const std::filesystem::path& dir);

//- The frame as dir/particles_<step>.vtp (points; id, type, d, v) for ParaView, appended
//  to `series` (time, file name) and dir/particles.pvd rewritten with the whole series
void writeFrameVtp(const std::filesystem::path& dir, const Frame& frame, long step,
                   std::vector<std::pair<double, std::string>>& series);

} // namespace gf
