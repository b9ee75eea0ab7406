/*---------------------------------------------------------------------------*\
Description
    A PNG file's structure checked before it is decoded: the signature, every
    chunk within the file with a matching CRC, and an IEND chunk. libpng
    prints its own line ("libpng error: Read Error") to stderr on a damaged
    file before OpenCV returns an empty image; with this check first, a
    truncated or corrupt PNG gives one message, naming the file and where it
    is damaged.

Usage
    const std::vector<unsigned char> bytes = gf::readFileBytes(path);
    if (const std::string why = gf::pngDamage(bytes); !why.empty()) throw Error(why).at(path);
    cv::Mat image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gf
{

//- The bytes of a file; gf::Error naming it when it cannot be read
std::vector<unsigned char> readFileBytes(const std::filesystem::path& path);

//- Empty when `bytes` is a structurally complete PNG, else what is wrong and where
std::string pngDamage(const std::vector<unsigned char>& bytes);

} // namespace gf
