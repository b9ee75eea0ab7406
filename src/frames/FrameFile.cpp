#include "frames/FrameFile.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/VtkWriter.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace gf
{

static_assert(sizeof(float) == 4 && sizeof(double) == 8, "frame format needs IEEE float32/64");

namespace
{

constexpr std::size_t nameBytes = 8;
const char* const fieldNames[] = {"id", "type", "d", "x", "y", "z", "vx", "vy", "vz"};
constexpr std::uint32_t fieldCount = 9;
constexpr std::size_t fixedHeaderBytes = 92;

bool littleEndianHost()
{
    const std::uint16_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 1;
}

template<class T>
void put(std::string& out, T value)
{
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

template<class T>
T get(const char* data)
{
    T value;
    std::memcpy(&value, data, sizeof(T));
    return value;
}

std::string readBytes(const std::filesystem::path& path, std::size_t maxBytes)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw Error("cannot open frame file").at(path.string());
    }
    std::string data;
    if (maxBytes == 0)
    {
        std::ostringstream buffer;
        buffer << in.rdbuf();
        data = buffer.str();
    }
    else
    {
        data.resize(maxBytes);
        in.read(data.data(), static_cast<std::streamsize>(maxBytes));
        data.resize(static_cast<std::size_t>(in.gcount()));
    }
    return data;
}

Frame parseHeader(const std::string& data, const std::filesystem::path& path, std::size_t* headerBytes)
{
    if (data.size() < fixedHeaderBytes || std::memcmp(data.data(), frameMagic, 8) != 0)
    {
        throw Error("not a granularFoam frame file (bad magic or truncated header)").at(path.string());
    }
    const auto version = get<std::uint32_t>(data.data() + 8);
    if (version != frameVersion)
    {
        throw Error("frame format version " + std::to_string(version)
                    + " is not supported (expected " + std::to_string(frameVersion) + ")")
            .at(path.string());
    }
    *headerBytes = get<std::uint32_t>(data.data() + 12);
    Frame frame;
    frame.index = get<std::uint64_t>(data.data() + 16);
    frame.time = get<double>(data.data() + 24);
    const auto count = get<std::uint64_t>(data.data() + 32);
    for (int i = 0; i < 6; ++i)
    {
        frame.box[i] = get<double>(data.data() + 40 + 8*i);
    }
    const auto fields = get<std::uint32_t>(data.data() + 88);
    if (fields != fieldCount || *headerBytes != fixedHeaderBytes + nameBytes*fields)
    {
        throw Error("unexpected field list in frame header").at(path.string());
    }
    // a damaged header must not size the arrays: the particles must fit in the file
    const std::uintmax_t bytes = std::filesystem::file_size(path);
    const std::uintmax_t room = bytes > *headerBytes ? (bytes - *headerBytes)/(4*fieldCount) : 0;
    if (count > room)
    {
        throw Error("frame header claims " + std::to_string(count) + " particles, the file ("
                    + std::to_string(bytes) + " bytes) holds at most " + std::to_string(room)
                    + ": a truncated or damaged frame file").at(path.string());
    }
    frame.id.resize(count);   // only the count; callers resize fully when reading columns
    return frame;
}

} // namespace


void Frame::resize(std::size_t n)
{
    for (auto& column : columns())
    {
        column.second->resize(n);
    }
}

std::vector<std::pair<const char*, std::vector<float>*>> Frame::columns()
{
    return {{"id", &id}, {"type", &type}, {"d", &d}, {"x", &x}, {"y", &y}, {"z", &z},
            {"vx", &vx}, {"vy", &vy}, {"vz", &vz}};
}

std::vector<std::pair<const char*, const std::vector<float>*>> Frame::columns() const
{
    return {{"id", &id}, {"type", &type}, {"d", &d}, {"x", &x}, {"y", &y}, {"z", &z},
            {"vx", &vx}, {"vy", &vy}, {"vz", &vz}};
}

std::string frameFileName(std::uint64_t index)
{
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06llu.gfr", static_cast<unsigned long long>(index));
    return name;
}

void writeFrame(const std::filesystem::path& path, const Frame& frame)
{
    if (!littleEndianHost())
    {
        throw Error("frame files are little-endian; this host is not").at(path.string());
    }
    const std::size_t n = frame.size();
    for (const auto& column : frame.columns())
    {
        if (column.second->size() != n)
        {
            throw Error(std::string("frame column '") + column.first + "' has "
                        + std::to_string(column.second->size()) + " values, expected "
                        + std::to_string(n)).at(path.string());
        }
    }
    std::string out;
    out.reserve(fixedHeaderBytes + nameBytes*fieldCount + 4*n*fieldCount);
    out.append(frameMagic, 8);
    put<std::uint32_t>(out, frameVersion);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(fixedHeaderBytes + nameBytes*fieldCount));
    put<std::uint64_t>(out, frame.index);
    put<double>(out, frame.time);
    put<std::uint64_t>(out, n);
    for (double b : frame.box)
    {
        put<double>(out, b);
    }
    put<std::uint32_t>(out, fieldCount);
    for (const char* name : fieldNames)
    {
        char padded[nameBytes] = {};
        std::memcpy(padded, name, std::strlen(name));   // names are shorter than 8
        out.append(padded, nameBytes);
    }
    for (const auto& column : frame.columns())
    {
        out.append(reinterpret_cast<const char*>(column.second->data()), 4*n);
    }
    atomicWriteBinary(path, out.data(), out.size());
}

Frame readFrameHeader(const std::filesystem::path& path)
{
    std::size_t headerBytes = 0;
    return parseHeader(readBytes(path, fixedHeaderBytes), path, &headerBytes);
}

Frame readFrame(const std::filesystem::path& path)
{
    const std::string data = readBytes(path, 0);
    std::size_t headerBytes = 0;
    Frame frame = parseHeader(data, path, &headerBytes);
    const std::size_t n = frame.id.size();
    const std::size_t expected = headerBytes + 4*n*fieldCount;
    if (data.size() != expected)
    {
        throw Error("frame file is truncated or has trailing data: " + std::to_string(data.size())
                    + " bytes, expected " + std::to_string(expected) + " for "
                    + std::to_string(n) + " particles").at(path.string());
    }
    frame.resize(n);
    std::size_t offset = headerBytes;
    for (auto& column : frame.columns())
    {
        std::memcpy(column.second->data(), data.data() + offset, 4*n);
        offset += 4*n;
    }
    return frame;
}

std::vector<std::filesystem::path> listFrames(const std::filesystem::path& dir)
{
    if (!std::filesystem::is_directory(dir))
    {
        throw Error("frames folder does not exist (run demChuteFoam first)").at(dir.string());
    }
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
    {
        // a leading '.' marks a frame still being written (caseTree temporaryPathFor)
        if (entry.is_regular_file() && entry.path().extension() == ".gfr"
         && entry.path().filename().string().front() != '.')
        {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

void writeFrameVtp(const std::filesystem::path& dir, const Frame& frame, long step,
                   std::vector<std::pair<double, std::string>>& series)
{
    VtpParticles p;
    p.setPoints(frame.x, frame.y, frame.z);
    p.addField("id", frame.id);
    p.addField("type", frame.type);
    p.addField("d", frame.d);
    p.addVectorField("v", frame.vx, frame.vy, frame.vz);
    std::ostringstream name;
    name << "particles_" << std::setw(7) << std::setfill('0') << step << ".vtp";
    p.write(dir / name.str());
    series.emplace_back(frame.time, name.str());
    writePvd(dir / "particles.pvd", series);
}

} // namespace gf
