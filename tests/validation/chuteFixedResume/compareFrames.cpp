/*---------------------------------------------------------------------------*\
Description
    compareFrames: are the DEM frames of two runs of one case the same? Pairs
    the frames of two dem/frames folders by file name, and the particles of a
    pair by id, and reports per pair the largest difference of d, x, y, z, vx,
    vy, vz (and of the frame time). Passes when both folders hold the same
    frames and every pair is identical (bit for bit, in any particle order);
    with -tolerance X, when no position differs by more than X metres.

    With -statistics S (a serial and a parallel run, whose trajectories part
    once the ranks sum forces in another order): every frame must still hold
    the same particles (ids, types, diameters), and the sample means of the
    flowing grains' (type 1) mean vx, mean z, velocity variance <vx'^2> and
    kinetic energy per grain must agree within S standard errors of their
    difference. The standard error of each run's mean comes from the means
    of 8 consecutive blocks of frames (frames in a block are correlated).

Usage
    compareFrames DIR_A DIR_B [-tolerance X]
    compareFrames DIR_A DIR_B -statistics S
\*---------------------------------------------------------------------------*/
#include "frames/FrameFile.hpp"

#include <algorithm>
#include <array>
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

//- Per-frame statistics of the flowing grains
struct FrameStatistics
{
    static constexpr const char* names[4] = {"mean vx [m/s]", "mean z [m]", "<vx'^2> [m2/s2]",
                                             "kinetic energy per grain [m2/s2]"};
    std::array<double, 4> value{};
};

FrameStatistics statistics(const gf::Frame& f)
{
    double n = 0, vx = 0, z = 0, vx2 = 0, v2 = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (f.type[i] != 1) continue;
        n += 1;
        vx += f.vx[i];
        z += f.z[i];
        vx2 += double(f.vx[i]) * f.vx[i];
        v2 += double(f.vx[i]) * f.vx[i] + double(f.vy[i]) * f.vy[i] + double(f.vz[i]) * f.vz[i];
    }
    FrameStatistics s;
    if (n == 0) return s;
    s.value = {vx / n, z / n, vx2 / n - (vx / n) * (vx / n), 0.5 * v2 / n};
    return s;
}

//- Mean over frames and its standard error from 8 block means
std::pair<double, double> meanAndError(const std::vector<double>& series)
{
    constexpr std::size_t blocks = 8;
    const std::size_t length = series.size() / blocks;
    if (length == 0) return {NAN, NAN};
    std::vector<double> means(blocks, 0.0);
    for (std::size_t b = 0; b < blocks; ++b)
    {
        for (std::size_t k = 0; k < length; ++k) means[b] += series[b * length + k];
        means[b] /= double(length);
    }
    double mean = 0, var = 0;
    for (double m : means) mean += m / blocks;
    for (double m : means) var += (m - mean) * (m - mean) / (blocks - 1);
    return {mean, std::sqrt(var / blocks)};
}

//- -statistics: same particles in every frame, sample statistics within `sigmas`
int compareStatistics(const std::vector<fs::path>& filesA, const std::vector<fs::path>& filesB,
                      double sigmas)
{
    std::array<std::vector<double>, 4> seriesA, seriesB;
    long sameParticles = 0;
    double firstApart = -1;
    for (std::size_t k = 0; k < filesA.size(); ++k)
    {
        const gf::Frame a = gf::readFrame(filesA[k]);
        const gf::Frame b = gf::readFrame(filesB[k]);
        const Difference d = compare(a, b);
        if (d.sameParticles && d.diameter == 0) ++sameParticles;
        if (firstApart < 0 && (d.position > 0 || d.velocity > 0)) firstApart = a.time;
        const FrameStatistics sa = statistics(a), sb = statistics(b);
        for (std::size_t q = 0; q < 4; ++q)
        {
            seriesA[q].push_back(sa.value[q]);
            seriesB[q].push_back(sb.value[q]);
        }
    }
    const std::size_t n = filesA.size();
    std::cout << sameParticles << " of " << n << " frames hold the same particles (ids, types, "
              << "diameters); trajectories first differ at t = " << firstApart << " s\n";
    bool ok = sameParticles == long(n) && n >= 16;
    for (std::size_t q = 0; q < 4; ++q)
    {
        const auto [ma, ea] = meanAndError(seriesA[q]);
        const auto [mb, eb] = meanAndError(seriesB[q]);
        const double error = std::hypot(ea, eb);
        const double z = error > 0 ? std::abs(ma - mb) / error : (ma == mb ? 0.0 : HUGE_VAL);
        const bool pass = std::isfinite(ma) && std::isfinite(mb) && z <= sigmas;
        std::cout << FrameStatistics::names[q] << ": " << ma << " +- " << ea << " / " << mb
                  << " +- " << eb << " (difference " << (mb - ma) << ", " << z
                  << " standard errors" << (pass ? ")" : ": too large)") << '\n';
        ok = ok && pass;
    }
    std::cout << (ok ? "PASS" : "FAIL") << std::endl;
    return ok ? 0 : 1;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc == 5 ? argv[3] : "";
    if (argc != 3 && !(argc == 5 && (mode == "-tolerance" || mode == "-statistics")))
    {
        std::cerr << "Usage: compareFrames DIR_A DIR_B [-tolerance X | -statistics S]\n";
        return 2;
    }
    const double tolerance = mode == "-tolerance" ? std::atof(argv[4]) : 0.0;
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
        if (mode == "-statistics") return compareStatistics(filesA, filesB, std::atof(argv[4]));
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
