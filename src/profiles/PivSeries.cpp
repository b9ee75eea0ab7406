#include "profiles/PivSeries.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace gf
{

std::map<std::uint64_t, double> PivSeries::readTimes(const fs::path& file)
{
    std::ifstream in(file);
    if (!in)
    {
        throw Error("cannot read image times").at(file.string());
    }
    std::map<std::uint64_t, double> times;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#')
        {
            continue;
        }
        std::istringstream row(line);
        double index, time;
        if (!(row >> index >> time) || index < 0)
        {
            throw Error("expected 'index time' on this line").at(file.string(), lineNo);
        }
        times[static_cast<std::uint64_t>(index + 0.5)] = time;
    }
    return times;
}


PivSeries PivSeries::list(const CaseTree& tree, const std::string& view, double frameRate)
{
    const fs::path dir = tree.piv(view);
    if (!fs::is_directory(dir))
    {
        throw Error("no PIV output for view " + view + " (run pivFoam first)")
            .at(tree.display(dir));
    }
    PivSeries s;
    const fs::path timesFile = tree.images(view)/"times.dat";
    std::map<std::uint64_t, double> times;
    if (fs::exists(timesFile))
    {
        times = readTimes(timesFile);
        s.timesFromFile = true;
    }
    for (const auto& entry : fs::directory_iterator(dir))
    {
        const fs::path p = entry.path();
        const std::string stem = p.stem().string();
        if (p.extension() != ".vti" || stem.empty()
         || !std::all_of(stem.begin(), stem.end(), [](unsigned char c) { return std::isdigit(c); }))
        {
            continue;
        }
        Item item;
        item.index = std::stoull(stem);
        item.path = p;
        if (s.timesFromFile)
        {
            const auto t = times.find(item.index);
            if (t == times.end())
            {
                throw Error("image " + std::to_string(item.index) + " of " + tree.display(p)
                            + " is not listed").at(tree.display(timesFile));
            }
            item.time = t->second;
        }
        else
        {
            item.time = double(item.index)/frameRate;
        }
        s.items.push_back(item);
    }
    if (s.items.empty())
    {
        throw Error("no PIV output for view " + view + ": no NNNNNN.vti fields (run pivFoam first)")
            .at(tree.display(dir));
    }
    std::sort(s.items.begin(), s.items.end(),
              [](const Item& a, const Item& b) { return a.index < b.index; });
    return s;
}

} // namespace gf
