/*---------------------------------------------------------------------------*\
Description
    compareFrames: are the DEM frames of two runs of one case the same? Pairs
    the frames of two dem/frames folders by file name, and the particles of a
    pair by id, and reports per pair the largest difference of d, x, y, z, vx,
    vy, vz (and of the frame time). Passes when both folders hold the same
    frames and every pair is identical (bit for bit, in any particle order);
    with -tolerance X, when no position differs by more than X metres.

Usage
    compareFrames DIR_A DIR_B [-tolerance X]
\*---------------------------------------------------------------------------*/
#include "dem/FrameFile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

struct Difference
{
    double position = 0, velocity = 0, diameter = 0;
    bool sameParticles = true;
};

Difference compare(const gf::Frame& a, const gf::Frame& b)
{
    Difference r;
    if (a.size() != b.size())
    {
        r.sameParticles = false;
        return r;
    }
    std::map<float, std::size_t> byId;
    for (std::size_t i = 0; i < b.size(); ++i) byId[b.id[i]] = i;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        const auto it = byId.find(a.id[i]);
        if (it == byId.end() || b.type[it->second] != a.type[i])
        {
            r.sameParticles = false;
            return r;
        }
        const std::size_t j = it->second;
        r.diameter = std::max(r.diameter, double(std::abs(a.d[i] - b.d[j])));
        r.position = std::max({r.position, double(std::abs(a.x[i] - b.x[j])),
                               double(std::abs(a.y[i] - b.y[j])), double(std::abs(a.z[i] - b.z[j]))});
        r.velocity = std::max({r.velocity, double(std::abs(a.vx[i] - b.vx[j])),
                               double(std::abs(a.vy[i] - b.vy[j])), double(std::abs(a.vz[i] - b.vz[j]))});
    }
    return r;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "-tolerance"))
    {
        std::cerr << "Usage: compareFrames DIR_A DIR_B [-tolerance X]\n";
        return 2;
    }
    const double tolerance = argc == 5 ? std::atof(argv[4]) : 0.0;
    try
    {
        const auto filesA = gf::listFrames(argv[1]);
        const auto filesB = gf::listFrames(argv[2]);
        std::vector<std::string> namesA, namesB;
        for (const auto& f : filesA) namesA.push_back(f.filename().string());
        for (const auto& f : filesB) namesB.push_back(f.filename().string());
        std::cout << filesA.size() << " frames in " << argv[1] << ", " << filesB.size()
                  << " in " << argv[2] << '\n';
        if (filesA.empty() || namesA != namesB)
        {
            std::cout << "FAIL: the two folders do not hold the same frames" << std::endl;
            return 1;
        }
        bool ok = true;
        long identical = 0;
        double worstPosition = 0, worstVelocity = 0;
        for (std::size_t k = 0; k < filesA.size(); ++k)
        {
            const gf::Frame a = gf::readFrame(filesA[k]);
            const gf::Frame b = gf::readFrame(filesB[k]);
            const Difference d = compare(a, b);
            const bool same = d.sameParticles && a.index == b.index && a.time == b.time
                           && d.position == 0 && d.velocity == 0 && d.diameter == 0;
            if (same) ++identical;
            worstPosition = std::max(worstPosition, d.position);
            worstVelocity = std::max(worstVelocity, d.velocity);
            if (!same)
            {
                std::cout << namesA[k] << ": " << (d.sameParticles ? "" : "different particles, ")
                          << "time " << a.time << " / " << b.time << ", max |dx| " << d.position
                          << " m, max |dv| " << d.velocity << " m/s, max |dd| " << d.diameter
                          << " m\n";
            }
            if (!d.sameParticles || a.index != b.index || d.diameter != 0 || d.position > tolerance
                || (tolerance == 0 && !same))
            {
                ok = false;
            }
        }
        std::cout << identical << " of " << filesA.size() << " frames identical; largest "
                  << "difference " << worstPosition << " m in position, " << worstVelocity
                  << " m/s in velocity (tolerance " << tolerance << " m)\n"
                  << (ok ? "PASS" : "FAIL") << std::endl;
        return ok ? 0 : 1;
    }
    catch (const std::exception& e)
    {
        std::cerr << "compareFrames: " << e.what() << std::endl;
        return 1;
    }
}
