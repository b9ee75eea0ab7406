/*---------------------------------------------------------------------------*\
Description
    Paths of a case directory (DESIGN.md §3) and atomic file output.

    Every stage writes through AtomicFile or atomicWrite*: the data go to a
    temporary name beside the target and are renamed into place on commit, so
    an output is complete or absent, never half written.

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
#include <string>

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
    //- postProcessing/<utility>/<subset>/, created when missing
    fs::path postProcessing(const std::string& utility, const std::string& subset = "") const;

    //- Path relative to the case as a user would type it (for messages)
    std::string display(const fs::path& p) const;

    bool has(const fs::path& relative) const;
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
//  pair with commitTemporary(temp, target).
fs::path temporaryPathFor(const fs::path& target);
void commitTemporary(const fs::path& temp, const fs::path& target);

std::string readTextFile(const fs::path& path);

} // namespace gf
