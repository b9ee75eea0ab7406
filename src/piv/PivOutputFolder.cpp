/*---------------------------------------------------------------------------*\
Description
    gf::pivRun output folder (see PivOutputFolder.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PivOutputFolder.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/VtkWriter.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <exception>
#include <map>

namespace gf
{
namespace pivRun
{

std::string vtiName(long index)
{
    char name[32];
    std::snprintf(name, sizeof(name), "%06ld.vti", index);
    return name;
}


//- The grid of an existing field (for the summary of a run that computed no pair);
//  0 x 0 when it cannot be read
std::pair<int, int> fieldGrid(const fs::path& vti)
{
    try
    {
        const VtiData data = readVti(vti);
        return {data.nx, data.nz};
    }
    catch (const Error&)
    {
        return {0, 0};
    }
}

//- NNNNNN.vti: the index of the pair's first image, -1 for other names
long vtiIndex(const std::string& name)
{
    const std::size_t digits = name.size() >= 4 ? name.size() - 4 : 0;
    if (digits < 6 || name.compare(digits, 4, ".vti") != 0) return -1;
    for (std::size_t c = 0; c < digits; ++c)
    {
        if (!std::isdigit(static_cast<unsigned char>(name[c]))) return -1;
    }
    return std::stol(name.substr(0, digits));
}

//- The collection of every complete output of a view folder (this run's and
//  earlier runs' over other frame ranges), by time. The time of a field is
//  that of its first image in the sequence, else its time in the earlier
//  piv.pvd; a field with neither is left out with a warning.
std::vector<std::pair<double, std::string>> outputCollection
(
    const fs::path& outDir, const ImageSequence& seq, const std::vector<double>& times,
    const std::function<void(const std::string&)>& warn
)
{
    std::map<long, double> timeOfIndex;
    for (std::size_t p = 0; p < seq.size() && p < times.size(); ++p) timeOfIndex[seq.index(p)] = times[p];
    std::map<std::string, double> earlier;
    const fs::path pvd = outDir / "piv.pvd";
    if (fs::exists(pvd))
    {
        try
        {
            for (const auto& [time, file] : readPvd(pvd)) earlier[file] = time;
        }
        catch (const Error&)
        {
            // an unreadable collection is rewritten from the folder
        }
    }
    std::vector<std::pair<double, std::string>> collection;
    for (const auto& e : fs::directory_iterator(outDir))
    {
        const std::string name = e.path().filename().string();
        const long index = vtiIndex(name);
        if (index < 0 || !e.is_regular_file()) continue;
        if (const auto t = timeOfIndex.find(index); t != timeOfIndex.end())
        {
            collection.emplace_back(t->second, name);
        }
        else if (const auto t = earlier.find(name); t != earlier.end())
        {
            collection.emplace_back(t->second, name);
        }
        else
        {
            warn((outDir / name).lexically_normal().string() + ": image " + std::to_string(index)
                 + " is not in the sequence and the field is not in piv.pvd: left out of piv.pvd");
        }
    }
    std::sort(collection.begin(), collection.end());
    return collection;
}

CollectionOnError::CollectionOnError(std::function<void()> write)
:
    write_(std::move(write)), exceptions_(std::uncaught_exceptions())
{}


CollectionOnError::~CollectionOnError()
{
    if (std::uncaught_exceptions() <= exceptions_) return;
    try
    {
        write_();
    }
    catch (...)
    {
        // the error that stopped the run is the one to report
    }
}

} // namespace pivRun
} // namespace gf
