#include "dem/ChutePacking.hpp"

#include "caseDict/Error.hpp"
#include "granular/ChuteGeometry.hpp"
#include "granular/Material.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <unordered_map>

namespace gf
{

namespace
{

constexpr double pi = 3.14159265358979323846;

double uniform01(std::mt19937_64& rng)
{
    return (rng() >> 11)*(1.0/9007199254740992.0);
}

// A cell grid over an x-periodic box for overlap checks
class OverlapGrid
{
public:
    OverlapGrid(double length, double cell)
    :
        length_(length),
        nx_(std::max(1, static_cast<int>(std::floor(length/cell)))),
        cell_(length/nx_)
    {}

    bool free(double x, double y, double z, double r) const
    {
        const int cx = cellOf(x), cy = cellOf(y), cz = cellOf(z);
        for (int i = cx - 1; i <= cx + 1; ++i)
        {
            for (int j = cy - 1; j <= cy + 1; ++j)
            {
                for (int k = cz - 1; k <= cz + 1; ++k)
                {
                    auto it = cells_.find(key(wrap(i), j, k));
                    if (it == cells_.end())
                    {
                        continue;
                    }
                    for (const auto& s : it->second)
                    {
                        double dx = x - s[0];
                        dx -= length_*std::round(dx/length_);
                        const double dy = y - s[1], dz = z - s[2], rr = r + s[3];
                        if (dx*dx + dy*dy + dz*dz < rr*rr)
                        {
                            return false;
                        }
                    }
                }
            }
        }
        return true;
    }

    void add(double x, double y, double z, double r)
    {
        cells_[key(wrap(cellOf(x)), cellOf(y), cellOf(z))].push_back({x, y, z, r});
    }

private:
    int cellOf(double v) const { return static_cast<int>(std::floor(v/cell_)); }
    int wrap(int i) const { return ((i % nx_) + nx_) % nx_; }
    static long long key(int i, int j, int k)
    {
        return (static_cast<long long>(i) << 42) ^ (static_cast<long long>(j + (1 << 20)) << 21)
             ^ static_cast<long long>(k + (1 << 20));
    }

    double length_;
    int nx_;
    double cell_;
    std::unordered_map<long long, std::vector<std::array<double, 4>>> cells_;
};

} // namespace

ChutePacking ChutePacking::generate
(
    const ChuteGeometry& chute, const Material& material, double fillFraction, std::uint64_t seed
)
{
    ChutePacking p;
    p.length = chute.length;
    p.width = chute.width;
    p.density = material.density;
    std::mt19937_64 rng(seed);
    // cells no smaller than the largest grain so that neighbours are within one cell
    const double largest = std::max(material.psd.maxDiameter(), chute.basePsd.maxDiameter());
    OverlapGrid grid(chute.length, largest);

    // Base: one layer resting on the floor. Sizes are drawn in random order and each is
    // tried at many positions; the layer ends at the first grain that finds no room, so
    // the grains placed are an unbiased sample of the base distribution.
    constexpr int baseAttempts = 20000;
    double topSum = 0;
    std::size_t nBase = 0;
    for (bool room = true; room;)
    {
        const double d = chute.basePsd.sample(rng);
        const double r = 0.5*d;
        room = false;
        for (int attempt = 0; attempt < baseAttempts && !room; ++attempt)
        {
            const double x = uniform01(rng)*chute.length;
            const double y = r + uniform01(rng)*(chute.width - 2*r);
            const double z = r;
            if (grid.free(x, y, z, r))
            {
                grid.add(x, y, z, r);
                p.particles.push_back({2, d, x, y, z});
                topSum += d;
                ++nBase;
                room = true;
            }
        }
    }
    if (nBase == 0)
    {
        throw Error("no base grain fits the chute");
    }
    p.baseTop = topSum/nBase;
    double baseHighest = 0;
    for (const auto& b : p.particles)
    {
        baseHighest = std::max(baseHighest, b.z + 0.5*b.d);
    }

    // Flow: the mass of `depth` at packingFraction, largest first, at fillFraction
    const double target = chute.length*chute.width*chute.depth*chute.packingFraction;
    std::vector<double> sizes;
    double volume = 0;
    while (volume < target)
    {
        const double d = material.psd.sample(rng);
        sizes.push_back(d);
        volume += pi/6*d*d*d;
    }
    std::sort(sizes.begin(), sizes.end(), std::greater<double>());
    const double z0 = baseHighest + 0.02*material.psd.d43();
    double top = z0 + chute.depth*chute.packingFraction/fillFraction;
    constexpr int attemptsBeforeRaising = 20000;
    for (double d : sizes)
    {
        const double r = 0.5*d;
        bool placed = false;
        while (!placed)
        {
            for (int attempt = 0; attempt < attemptsBeforeRaising && !placed; ++attempt)
            {
                const double x = uniform01(rng)*chute.length;
                const double y = r + uniform01(rng)*(chute.width - 2*r);
                const double z = z0 + r + uniform01(rng)*std::max(0.0, top - z0 - 2*r);
                if (grid.free(x, y, z, r))
                {
                    grid.add(x, y, z, r);
                    p.particles.push_back({1, d, x, y, z});
                    placed = true;
                }
            }
            if (!placed)
            {
                top += largest;
            }
        }
    }
    p.fillTop = top;
    return p;
}

std::string ChutePacking::lammpsData() const
{
    double zHigh = fillTop;
    for (const auto& q : particles)
    {
        zHigh = std::max(zHigh, q.z + q.d);
    }
    std::ostringstream os;
    os.precision(10);
    os << "LAMMPS data file written by demChuteFoam (type 1 flow, type 2 frozen base)\n\n"
       << particles.size() << " atoms\n2 atom types\n\n"
       << "0 " << length << " xlo xhi\n"
       << "0 " << width << " ylo yhi\n"
       << "0 " << 1.2*zHigh << " zlo zhi\n\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const Particle& q = particles[i];
        os << i + 1 << ' ' << q.type << ' ' << q.d << ' ' << density << ' '
           << q.x << ' ' << q.y << ' ' << q.z << '\n';
    }
    return os.str();
}

std::vector<double> ChutePacking::diameters(int type) const
{
    std::vector<double> d;
    for (const auto& q : particles)
    {
        if (q.type == type)
        {
            d.push_back(q.d);
        }
    }
    return d;
}

std::size_t ChutePacking::count(int type) const
{
    return static_cast<std::size_t>(std::count_if(particles.begin(), particles.end(),
                                    [type](const Particle& q) { return q.type == type; }));
}

} // namespace gf
