#include "footage/PngCheck.hpp"

#include "caseDict/Error.hpp"

#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <iterator>

namespace gf
{

std::vector<unsigned char> readFileBytes(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open the file").at(path.string());
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}


std::string pngDamage(const std::vector<unsigned char>& bytes)
{
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 8 || !std::equal(signature, signature + 8, bytes.begin()))
    {
        return "not a PNG file (no PNG signature)";
    }
    auto be32 = [&bytes](std::size_t at)
    {
        return (std::uint32_t(bytes[at]) << 24) | (std::uint32_t(bytes[at + 1]) << 16)
             | (std::uint32_t(bytes[at + 2]) << 8) | std::uint32_t(bytes[at + 3]);
    };
    std::size_t at = 8;
    while (true)
    {
        if (at + 12 > bytes.size())
        {
            return "truncated PNG: " + std::to_string(bytes.size()) + " bytes, no IEND chunk";
        }
        const std::uint32_t length = be32(at);
        const std::string type(bytes.begin() + long(at) + 4, bytes.begin() + long(at) + 8);
        if (length > bytes.size() || at + 12 + length > bytes.size())
        {
            return "truncated PNG: chunk " + type + " at byte " + std::to_string(at) + " needs "
                 + std::to_string(length) + " bytes, the file ends at " + std::to_string(bytes.size());
        }
        const uLong crc = crc32(crc32(0L, Z_NULL, 0), bytes.data() + at + 4, uInt(length + 4));
        if (crc != be32(at + 8 + length))
        {
            return "corrupt PNG: the CRC of chunk " + type + " at byte " + std::to_string(at)
                 + " does not match its data";
        }
        if (type == "IEND") return "";
        at += 12 + length;
    }
}

} // namespace gf
