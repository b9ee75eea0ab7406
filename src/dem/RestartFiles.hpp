/*---------------------------------------------------------------------------*\
Description
    gf::RestartFiles: the LAMMPS restarts of a DEM run in dem/restart/, each a
    pair restart_<k>.lammps (LAMMPS) + state_<k> (the driver's state, a
    dictionary), k the frame count at the write. LAMMPS writes to
    writing.lammps; commit() renames it to restart_<k>.lammps, writes the
    state atomically and keeps the two newest pairs, so an interrupted run
    always finds a complete pair. Used by the fixed-bed and erodible runs.

Usage
    gf::RestartFiles restarts(tree.dem() / "restart");
    if (auto r = restarts.newest()) resumeFrom(r->first, r->second);
    lmp.command("write_restart " + relative(restarts.writing()));
    restarts.commit(k, stateText(state), framesPerRestart);
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>

namespace gf
{

namespace fs = std::filesystem;

class RestartFiles
{
public:
    explicit RestartFiles(fs::path dir);

    const fs::path& dir() const { return dir_; }
    //- Where LAMMPS writes a restart before commit()
    fs::path writing() const { return dir_ / "writing.lammps"; }

    //- Newest (restart, state) pair whose two files both exist
    std::optional<std::pair<fs::path, fs::path>> newest() const;

    //- Rename writing() to restart_<k>.lammps, write state_<k> atomically, and remove
    //  the pair of frame k - 2*every (the two newest are kept)
    void commit(long k, const std::string& stateText, long every) const;

private:
    fs::path dir_;
};

} // namespace gf
