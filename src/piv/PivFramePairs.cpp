/*---------------------------------------------------------------------------*\
Description
    gf::pivRun frame pairs (see PivFramePairs.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PivFramePairs.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <optional>

namespace gf
{
namespace pivRun
{

FrameRange frameRange(const Dictionary& frames, const PivFoamCase::Options& options)
{
    FrameRange r;
    r.start = options.start ? *options.start : frames.lookupOrDefault<long>("start", 0);
    r.end = options.end ? *options.end : frames.lookupOrDefault<long>("end", -1);
    r.stride = options.stride ? *options.stride : frames.lookupOrDefault<long>("stride", 1);
    // pivDict's within their documented ranges at their lines (the options are checked as options)
    constexpr double mostImages = 1e9;
    if (!options.start) frames.requireRange("start", r.start, 0, mostImages, true);
    if (!options.end) frames.requireRange("end", r.end, -1, mostImages, true);   // -1: the last
    if (!options.stride) frames.requireRange("stride", r.stride, 1, mostImages, true);
    if (r.end >= 0 && r.start > r.end)
    {
        const std::string what = (options.start ? "option -start " : "frames start ")
            + std::to_string(r.start) + " is after " + (options.end ? "option -end " : "frames end ")
            + std::to_string(r.end) + ": the range would be empty";
        throw frames.error(what, options.start ? "end" : "start");
    }
    return r;
}

//- The pairs of the range (positions in the sequence); a range that selects no pair is an
//  error naming the option or the pivDict frames entry, and the number of images
std::vector<std::pair<long, long>> rangePairs
(
    const FrameRange& r, const std::string& pairing, const ImageSequence& seq,
    const std::string& view, const Dictionary& frames, const PivFoamCase::Options& options
)
{
    const long images = static_cast<long>(seq.size());
    const long last = r.end < 0 ? images - 1 : std::min(r.end, images - 1);
    const long step = pairing == "pairwise" ? 2 * r.stride : r.stride;
    std::vector<std::pair<long, long>> pairs;
    for (long i = r.start; i + 1 <= last; i += step) pairs.emplace_back(i, i + 1);
    if (!pairs.empty()) return pairs;

    const auto part = [&](const std::optional<long>& option, const std::string& key, long value)
    {
        if (option) return "option -" + key + " " + std::to_string(value);
        return frames.found(key) ? "frames " + key + " " + std::to_string(value) : std::string();
    };
    std::string what = part(options.start, "start", r.start);
    const std::string end = part(options.end, "end", r.end);
    what += (what.empty() || end.empty() ? "" : ", ") + end;
    const std::string counted = "view " + view + " has " + std::to_string(images) + " image"
        + (images == 1 ? "" : "s") + (images > 1 ? " (positions 0.." + std::to_string(images - 1) + ")" : "");
    if (what.empty()) throw Error(counted + ": no image pair to correlate").at(seq.source().string());
    const std::string message = what + " selects no image pair: " + counted;
    const bool fromDict = (!options.start && frames.found("start")) || (!options.end && frames.found("end"));
    if (!fromDict) throw Error(message);
    throw frames.error(message, !options.start && frames.found("start") ? "start" : "end");
}

//- Every pair of the run must have a positive time interval; checked before anything is
//  written (a failing run rewrote piv.pvd with the bad times)
void checkPairIntervals
(
    const ImageSequence& seq, const std::vector<double>& times,
    const std::vector<std::pair<long, long>>& pairs, const std::string& timesFile
)
{
    for (const auto& [ia, ib] : pairs)
    {
        const auto a = static_cast<std::size_t>(ia), b = static_cast<std::size_t>(ib);
        if (!(times[b] - times[a] > 0.0))
        {
            throw Error
            (
                "images " + seq.label(a) + " and " + seq.label(b) + " have no positive time interval"
            ).at(timesFile);
        }
    }
}

//- times.dat beside the images of a sequence (a folder, or the folder of a video file)
fs::path timesFile(const ImageSequence& seq)
{
    return (fs::is_directory(seq.source()) ? seq.source() : seq.source().parent_path()) / "times.dat";
}

} // namespace pivRun
} // namespace gf
