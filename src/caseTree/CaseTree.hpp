/*---------------------------------------------------------------------------*\
Description
    Paths of a case directory (DESIGN.md §3) and atomic file output.

    Every stage writes through AtomicFile or atomicWrite*: the data go to a
    temporary name beside the target and are renamed into place on commit, so
    an output is complete or absent, never half written. A writer killed
    before its commit leaves the temporary; removeStaleTemporaries (run by
    runApplication at the start of every stage) removes those of processes
    that no longer run.

Usage
    gf::CaseTree tree(args.caseDir());
    gf::Dictionary piv = tree.readDict("system/pivDict");
    fs::path out = tree.postProcessing("granularProfiles", "dem");   // created
    gf::atomicWriteText(out / "profiles.dat", text);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace gf
{

namespace fs = std::filesystem;

class CaseTree
{
public:
    explicit CaseTree(const fs::path& caseDir = ".");

    const fs::path& root() const { return root_; }
    fs::path constant() const { return root_ / "constant"; }
    fs::path system() const { return root_ / "system"; }
    fs::path dem() const { return root_ / "dem"; }
    fs::path frames() const { return root_ / "dem" / "frames"; }
    fs::path images(const std::string& view) const { return root_ / "images" / view; }
    fs::path piv(const std::string& view) const { return root_ / "piv" / view; }
    //- postProcessing/<utility>/<subset>/, created when missing (for a stage that writes there)
    fs::path postProcessing(const std::string& utility, const std::string& subset = "") const;
    //- The same folder, not created (for a stage that reads another's output)
    fs::path postProcessingPath(const std::string& utility, const std::string& subset = "") const;

    //- Path relative to the case as a user would type it (for messages)
    std::string display(const fs::path& p) const;

    bool has(const fs::path& relative) const;
    //- removeStaleTemporaries over the folders the stages write (constant,
    //  system, dem, images, piv, postProcessing, and the case folder itself)
    std::vector<fs::path> removeStaleTemporaries() const;
    //- Read constant/... or system/... ; the error names the path when missing
    Dictionary readDict(const fs::path& relative) const;

private:
    fs::path root_;
};

//- Write to `<target>.tmp.<pid>` then rename onto target on commit(); an
//  AtomicFile destroyed without commit() removes its temporary file.
class AtomicFile
{
public:
    explicit AtomicFile(const fs::path& target, bool binary = false);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ofstream& stream() { return stream_; }
    const fs::path& tempPath() const { return temp_; }
    //- Flush, close, check, rename; throws gf::Error naming the target on failure
    void commit();

private:
    fs::path target_;
    fs::path temp_;
    std::ofstream stream_;
    bool committed_ = false;
};

void atomicWriteText(const fs::path& target, const std::string& text);
void atomicWriteBinary(const fs::path& target, const void* data, std::size_t bytes);
//- A temporary path beside `target` for writers that take a file name (VTK, OpenCV);
//  pair with commitTemporary(temp, target). The name is hidden and names the
//  writer: `.<stem>.tmp.<pid>@<host><extension>` (.000037.tmp.4711@node1.vti).
fs::path temporaryPathFor(const fs::path& target);
void commitTemporary(const fs::path& temp, const fs::path& target);

//- The writer of a temporary file named by temporaryPathFor (host empty for
//  names written before the host was part of them)
struct TemporaryWriter
{
    long pid = 0;
    std::string host;
};
std::optional<TemporaryWriter> temporaryWriter(const fs::path& path);

//- This host's short name as temporary names carry it
std::string shortHostName();
//- Whether process `pid` runs on this host
bool processAlive(long pid);

//- Remove the temporaries (files or staging folders) in `dir` (and below it
//  when `recursive`) left by a writer that was killed: written on this host
//  (or with no host in the name) by a process that no longer runs. Returns
//  what was removed; a missing `dir` is nothing to do.
std::vector<fs::path> removeStaleTemporaries(const fs::path& dir, bool recursive = true);

std::string readTextFile(const fs::path& path);

//- One run at a time: an exclusive lock (flock) on `lockFile`, which names the
//  holder ("pid 4711\nhost node1\n") while it runs and is emptied when the
//  lock is released. A second RunLock on the file throws gf::Error naming the
//  holder's pid and host. The kernel releases the lock of a killed process;
//  the pid and host it left in the file are then reported by takenOver().
class RunLock
{
public:
    explicit RunLock(const fs::path& lockFile);
    ~RunLock();
    RunLock(const RunLock&) = delete;
    RunLock& operator=(const RunLock&) = delete;

    //- "pid 4711 on host node1" when the file named a holder that had ended, else ""
    const std::string& takenOver() const { return takenOver_; }

    //- Empty and release every lock this process holds, for an exit handler (a library
    //  that calls exit() skips the destructors); their objects then only close the file
    static void releaseAll();

private:
    static std::vector<int>& held();

    fs::path file_;
    int fd_ = -1;
    std::string takenOver_;
};

} // namespace gf
