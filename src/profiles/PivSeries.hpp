/*---------------------------------------------------------------------------*\
Description
    The PIV fields of one view, in time order: piv/<view>/NNNNNN.vti, NNNNNN
    the index of the pair's first image. The time of a field is that image's
    time from images/<view>/times.dat ("# index time [s]", one line per
    image), or index/frameRate when there is no times.dat.

Usage
    gf::PivSeries series = gf::PivSeries::list(tree, "SV1", frameRate);
    for (const gf::PivSeries::Item& item : series.items)
        gf::PivField f = gf::PivField::read(item.path); f.time = item.time;
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"

#include <cstdint>
#include <map>
#include <vector>

namespace gf
{

class PivSeries
{
public:
    struct Item
    {
        std::uint64_t index = 0;
        double time = 0;
        fs::path path;
    };

    std::vector<Item> items;
    bool timesFromFile = false;

    //- gf::Error "no PIV output" when piv/<view> is missing or holds no .vti
    static PivSeries list(const CaseTree& tree, const std::string& view, double frameRate);

    //- index -> time of images/<view>/times.dat; gf::Error on a malformed line
    static std::map<std::uint64_t, double> readTimes(const fs::path& file);
};

} // namespace gf
