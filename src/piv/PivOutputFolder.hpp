/*---------------------------------------------------------------------------*\
Description
    gf::pivRun: the output folder of a view (piv/<view>/): the field names
    NNNNNN.vti (the index of the pair's first image), the grid of an
    existing field, the collection of every complete field in the folder
    for piv.pvd (this run's and earlier runs' over other frame ranges), and
    a guard that rewrites piv.pvd when a view stops on an error, so that the
    pairs it finished are listed.

Usage
    const fs::path target = outDir / gf::pivRun::vtiName(seq.index(ia));
    gf::pivRun::CollectionOnError guard([&] { gf::writePvd(pvd, gf::pivRun::outputCollection(...)); });
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "footage/ImageSequence.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace gf
{
namespace pivRun
{

//- "000012.vti"
std::string vtiName(long index);

//- NNNNNN.vti: the index of the pair's first image, -1 for other names
long vtiIndex(const std::string& name);

//- The grid of an existing field (for the summary of a run that computed no pair);
//  0 x 0 when it cannot be read
std::pair<int, int> fieldGrid(const fs::path& vti);

//- The collection of every complete output of a view folder, by time. The time of a field is
//  that of its first image in the sequence, else its time in the earlier piv.pvd; a field with
//  neither is left out with a warning.
std::vector<std::pair<double, std::string>> outputCollection
(
    const fs::path& outDir, const ImageSequence& seq, const std::vector<double>& times,
    const std::function<void(const std::string&)>& warn
);

//- Calls `write` when destroyed during stack unwinding (a view stopped on an error); its own
//  errors are swallowed (the error that stopped the run is the one to report)
class CollectionOnError
{
public:
    explicit CollectionOnError(std::function<void()> write);
    ~CollectionOnError();
    CollectionOnError(const CollectionOnError&) = delete;
    CollectionOnError& operator=(const CollectionOnError&) = delete;

private:
    std::function<void()> write_;
    int exceptions_;
};

} // namespace pivRun
} // namespace gf
