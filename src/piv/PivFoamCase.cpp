/*---------------------------------------------------------------------------*\
Description
    gf::PivFoamCase (see PivFoamCase.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PivFoamCase.hpp"

#include "caseDict/Dictionary.hpp"
#include "piv/PivViewRun.hpp"

#include <algorithm>
#include <cstdlib>

namespace gf
{

PivFoamCase::PivFoamCase(const CaseTree& tree, const Options& options)
:
    tree_(tree), options_(options)
{
    if (options_.ranks < 1 || options_.rank < 0 || options_.rank >= options_.ranks)
    {
        throw Error("rank " + std::to_string(options_.rank) + " of " + std::to_string(options_.ranks));
    }
    if (options_.start && *options_.start < 0)
    {
        throw Error("option -start " + std::to_string(*options_.start) + " must be 0 or more");
    }
    if (options_.end && *options_.end < 0)
    {
        throw Error("option -end " + std::to_string(*options_.end) + " must be 0 or more");
    }
    if (options_.stride && *options_.stride < 1)
    {
        throw Error("option -stride " + std::to_string(*options_.stride) + " must be 1 or more");
    }
    if (options_.start && options_.end && *options_.start > *options_.end)
    {
        throw Error
        (
            "option -start " + std::to_string(*options_.start) + " is after -end "
          + std::to_string(*options_.end) + ": the range would be empty"
        );
    }
}

std::vector<std::string> PivFoamCase::pivDictKeywords()
{
    std::vector<std::string> keywords = {
        "views", "d43", "pairing", "quarterRule", "frames/start", "frames/end", "frames/stride",
        "validation/minValidFraction"};
    for (const std::string& k : PivSettings::keywords()) keywords.push_back(k);
    for (const std::string& k : ImagePreprocessor::keywords()) keywords.push_back("preprocessing/" + k);
    for (const std::string& k : PivMaskBuilder::keywords()) keywords.push_back("mask/" + k);
    return keywords;
}

std::pair<int, int> PivFoamCase::launcherRank()
{
    const char* pairs[][2] = {
        {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, {"PMI_RANK", "PMI_SIZE"},
        {"MV2_COMM_WORLD_RANK", "MV2_COMM_WORLD_SIZE"}, {"SLURM_PROCID", "SLURM_NTASKS"}};
    for (const auto& p : pairs)
    {
        const char* r = std::getenv(p[0]);
        const char* n = std::getenv(p[1]);
        if (r && n) return {std::atoi(r), std::max(1, std::atoi(n))};
    }
    return {0, 1};
}


PivFoamCase::Summary PivFoamCase::run(const Progress::Sink& progressSink, const Warn& warn) const
{
    const pivRun::RunInputs in = pivRun::readRunInputs(tree_, options_);
    Summary summary;
    for (const std::string& view : in.views)
    {
        pivRun::ViewRun v(tree_, options_, in, view, warn);
        v.openFrames();
        v.readSettings();
        v.selectPairs();
        v.subtractBackground();
        v.adaptFirstWindow();
        v.correlatePairs(progressSink);
        v.reportValidShares();
        v.writeCollection();
        summary.views.push_back(v.summary());
    }
    return summary;
}

} // namespace gf
