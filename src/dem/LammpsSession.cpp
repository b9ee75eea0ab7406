#include "dem/LammpsSession.hpp"

#include "caseDict/Error.hpp"

#ifdef GF_WITH_MPI
#include <mpi.h>
#define LAMMPS_LIB_MPI 1
#endif
#include <library.h>

#include <algorithm>
#include <numeric>

namespace gf
{

namespace
{

std::string& current()
{
    static std::string c;
    return c;
}

bool& inside()
{
    static bool b = false;
    return b;
}

std::string& logName()
{
    static std::string l;
    return l;
}

#ifdef GF_WITH_MPI
//- Whether this process initialised MPI (and so finalises it): set by the first session or
//  worldRank() that found it uninitialised
bool& initialisedHere()
{
    static bool b = false;
    return b;
}

void initialiseMpi()
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        MPI_Init(nullptr, nullptr);
        initialisedHere() = true;
    }
}
#endif

} // namespace

int LammpsSession::worldRank(bool parallel)
{
    int rank = 0;
#ifdef GF_WITH_MPI
    if (parallel)
    {
        initialiseMpi();
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    }
#endif
    return rank;
}

void LammpsSession::worldBarrier(bool parallel)
{
#ifdef GF_WITH_MPI
    if (parallel)
    {
        initialiseMpi();
        MPI_Barrier(MPI_COMM_WORLD);
    }
#endif
}

bool LammpsSession::parallelBuild()
{
#ifdef GF_WITH_MPI
    return true;
#else
    return false;
#endif
}

const std::string& LammpsSession::currentCommand() { return current(); }
bool LammpsSession::inCommand() { return inside(); }
const std::string& LammpsSession::logFile() { return logName(); }

LammpsSession::LammpsSession(const std::string& logFile, bool parallel)
{
    logName() = logFile;
    std::vector<std::string> args = {"demChuteFoam", "-log", logFile, "-screen", "none",
                                     "-nocite"};
    std::vector<char*> argv;
    for (auto& a : args)
    {
        argv.push_back(a.data());
    }
    current() = "(starting LAMMPS)";
    inside() = true;
    if (parallel)
    {
#ifdef GF_WITH_MPI
        initialiseMpi();
        ownsMpi_ = initialisedHere();
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
        handle_ = lammps_open(static_cast<int>(argv.size()), argv.data(), MPI_COMM_WORLD, nullptr);
#else
        inside() = false;
        throw Error("-parallel needs a build with GF_WITH_MPI=ON");
#endif
    }
    else
    {
        handle_ = lammps_open_no_mpi(static_cast<int>(argv.size()), argv.data(), nullptr);
    }
    inside() = false;
    current().clear();
    if (!handle_)
    {
        throw Error("LAMMPS could not be started").at(logFile);
    }
}

LammpsSession::~LammpsSession()
{
    if (handle_)
    {
        lammps_close(handle_);
    }
#ifdef GF_WITH_MPI
    if (ownsMpi_)
    {
        MPI_Finalize();
    }
#endif
}

void LammpsSession::command(const std::string& line)
{
    current() = line;
    inside() = true;
    lammps_command(handle_, line.c_str());
    inside() = false;
    current().clear();
}

void LammpsSession::commands(const std::vector<std::string>& lines)
{
    for (const auto& l : lines)
    {
        command(l);
    }
}

long LammpsSession::step() const
{
    // ntimestep is a bigint (int64_t in this build)
    const void* p = lammps_extract_global(handle_, "ntimestep");
    return p ? static_cast<long>(*static_cast<const int64_t*>(p)) : 0L;
}

double LammpsSession::atoms() const
{
    return lammps_get_natoms(handle_);
}

ParticleArrays LammpsSession::gather() const
{
    const int n = static_cast<int>(lammps_get_natoms(handle_));
    std::vector<int> id(n), type(n);
    std::vector<double> radius(n), x(3*n), v(3*n);
    char idName[] = "id", typeName[] = "type", radiusName[] = "radius", xName[] = "x",
         vName[] = "v";
    current() = "(gathering atoms)";
    inside() = true;
    lammps_gather_atoms_concat(handle_, idName, 0, 1, id.data());
    lammps_gather_atoms_concat(handle_, typeName, 0, 1, type.data());
    lammps_gather_atoms_concat(handle_, radiusName, 1, 1, radius.data());
    lammps_gather_atoms_concat(handle_, xName, 1, 3, x.data());
    lammps_gather_atoms_concat(handle_, vName, 1, 3, v.data());
    inside() = false;
    current().clear();

    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&id](int a, int b) { return id[a] < id[b]; });
    ParticleArrays a;
    a.id.resize(n); a.type.resize(n); a.radius.resize(n); a.x.resize(3*n); a.v.resize(3*n);
    for (int k = 0; k < n; ++k)
    {
        const int i = order[k];
        a.id[k] = id[i];
        a.type[k] = type[i];
        a.radius[k] = radius[i];
        for (int c = 0; c < 3; ++c)
        {
            a.x[3*k + c] = x[3*i + c];
            a.v[3*k + c] = v[3*i + c];
        }
    }
    return a;
}

Frame frameFromParticles
(
    const ParticleArrays& a, std::uint64_t index, double time, double xLength, double width
)
{
    Frame frame;
    frame.index = index;
    frame.time = time;
    frame.box = {0, xLength, 0, width, 0, 0};
    const std::size_t n = a.size();
    frame.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        frame.id[i] = static_cast<float>(a.id[i]);
        frame.type[i] = static_cast<float>(a.type[i]);
        frame.d[i] = static_cast<float>(2*a.radius[i]);
        frame.x[i] = static_cast<float>(a.x[3*i]);
        frame.y[i] = static_cast<float>(a.x[3*i + 1]);
        frame.z[i] = static_cast<float>(a.x[3*i + 2]);
        frame.vx[i] = static_cast<float>(a.v[3*i]);
        frame.vy[i] = static_cast<float>(a.v[3*i + 1]);
        frame.vz[i] = static_cast<float>(a.v[3*i + 2]);
        frame.box[5] = std::max(frame.box[5], a.x[3*i + 2] + a.radius[i]);
    }
    return frame;
}

} // namespace gf
