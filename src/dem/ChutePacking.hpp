/*---------------------------------------------------------------------------*\
Description
    gf::ChutePacking: the initial particles of a chute, placed without overlap
    by random sequential addition (largest first), so the fill is a packed
    insertion that settles in a fraction of a second rather than a slow rain:

    - the fixed rough base: one layer of grains drawn from the substrate size
      distribution, resting on the floor z = 0 at random x, y (type 2, frozen);
      baseTop = mean top of these grains;
    - the flow: grains drawn from the flow size distribution, their volume
      length × width × depth × packingFraction, placed in a box above the base
      at solid fraction fillFraction (type 1).

    Random numbers come from std::mt19937_64 raw draws, so one seed gives the same
    packing on every platform. Writes a LAMMPS data file (atom_style sphere).

Usage
    gf::ChutePacking p = gf::ChutePacking::generate(chute, material, fillFraction, seed);
    gf::atomicWriteText(tree.dem() / "initial.data", p.lammpsData());
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gf
{

class ChuteGeometry;
class Material;

class ChutePacking
{
public:
    struct Particle
    {
        int type;
        double d, x, y, z;
    };

    static ChutePacking generate(const ChuteGeometry& chute, const Material& material,
                                 double fillFraction, std::uint64_t seed);

    std::string lammpsData() const;

    std::vector<double> diameters(int type) const;
    std::size_t count(int type) const;

    std::vector<Particle> particles;
    double length = 0, width = 0;
    double baseTop = 0;        //!< mean top of the frozen base grains [m]
    double fillTop = 0;        //!< top of the inserted flow grains [m]
    double density = 0;
};

} // namespace gf
