/*---------------------------------------------------------------------------*\
Description
    gf::LammpsSession: one LAMMPS instance in this process, through the C
    library API (library.h). Serial by default; with `parallel` (and a build
    with GF_WITH_MPI) on MPI_COMM_WORLD with LAMMPS's domain decomposition.

    This LAMMPS has no C++ exceptions: an error inside a command calls exit(1).
    The session therefore records the command being executed (currentCommand,
    inCommand) so that the executable can say which command failed and point
    at dem/log.lammps from an exit handler.

    gather() collects id, type, radius, x, v of every atom on every rank with
    lammps_gather_atoms_concat (lammps_gather_atoms returns nothing when ids
    have gaps) and sorts them by id.

Usage
    gf::LammpsSession lmp("dem/log.lammps", args.parallel());
    lmp.command("units si");
    gf::ParticleArrays a = lmp.gather();
    gf::Frame f = gf::frameFromParticles(a, index, t, xLength, width);
\*---------------------------------------------------------------------------*/
#pragma once

#include "frames/FrameFile.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace gf
{

struct ParticleArrays
{
    std::vector<int> id, type;
    std::vector<double> radius;
    std::vector<double> x, v;    //!< 3 per atom, interleaved
    std::size_t size() const { return id.size(); }
};

//- One DEM frame of gathered atoms (box x 0..xLength, y 0..width, z 0..highest top)
Frame frameFromParticles(const ParticleArrays& a, std::uint64_t index, double time,
                         double xLength, double width);

class LammpsSession
{
public:
    LammpsSession(const std::string& logFile, bool parallel);
    ~LammpsSession();
    LammpsSession(const LammpsSession&) = delete;
    LammpsSession& operator=(const LammpsSession&) = delete;

    void command(const std::string& line);
    void commands(const std::vector<std::string>& lines);

    ParticleArrays gather() const;
    long step() const;
    double atoms() const;

    int rank() const { return rank_; }
    int ranks() const { return ranks_; }

    static bool parallelBuild();
    //- This process's rank before a session exists (MPI is initialised for a parallel run;
    //  0 for a serial one), and a barrier of all ranks (nothing when serial)
    static int worldRank(bool parallel);
    static void worldBarrier(bool parallel);
    //- The command LAMMPS is executing (empty outside a command)
    static const std::string& currentCommand();
    static bool inCommand();
    static const std::string& logFile();

private:
    void* handle_ = nullptr;
    int rank_ = 0;
    int ranks_ = 1;
    bool ownsMpi_ = false;
};

} // namespace gf
