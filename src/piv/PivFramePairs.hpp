/*---------------------------------------------------------------------------*\
Description
    gf::pivRun: the image pairs of a pivFoam run (gf::PivFoamCase): the frame
    range of the command line over pivDict `frames { start; end; stride; }`,
    the pairs it selects (timeResolved: 0-1, 1-2, ...; pairwise: 0-1, 2-3,
    ...) as positions in the sequence, and the check that every pair has a
    positive time interval, made before anything is written.

Usage
    const gf::pivRun::FrameRange r = gf::pivRun::frameRange(pivDict.subOrEmptyDict("frames"), options);
    const auto pairs = gf::pivRun::rangePairs(r, "timeResolved", seq, "SV1", frames, options);
    gf::pivRun::checkPairIntervals(seq, times, pairs, "images/SV1/times.dat");
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"
#include "footage/ImageSequence.hpp"
#include "piv/PivFoamCase.hpp"

#include <string>
#include <utility>
#include <vector>

namespace gf
{
namespace pivRun
{

struct FrameRange
{
    long start = 0;
    long end = -1;     //!< inclusive; -1: the last image
    long stride = 1;
};

//- The options of the command line over pivDict frames { start; end; stride; }, each checked
FrameRange frameRange(const Dictionary& frames, const PivFoamCase::Options& options);

//- The pairs of the range (positions in the sequence); a range that selects no pair is an
//  error naming the option or the pivDict frames entry, and the number of images
std::vector<std::pair<long, long>> rangePairs
(
    const FrameRange& r, const std::string& pairing, const ImageSequence& seq,
    const std::string& view, const Dictionary& frames, const PivFoamCase::Options& options
);

//- Every pair of the run must have a positive time interval
void checkPairIntervals
(
    const ImageSequence& seq, const std::vector<double>& times,
    const std::vector<std::pair<long, long>>& pairs, const std::string& timesFile
);

//- times.dat beside the images of a sequence (a folder, or the folder of a video file)
fs::path timesFile(const ImageSequence& seq);

} // namespace pivRun
} // namespace gf
