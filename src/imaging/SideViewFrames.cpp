/*---------------------------------------------------------------------------*\
Description
    gf::sideViewRun frame selection (see SideViewFrames.hpp).
\*---------------------------------------------------------------------------*/
#include "imaging/SideViewFrames.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/Format.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gf
{
namespace sideViewRun
{

namespace
{

constexpr int surfaceSampleFrames = 16;        // frames scanned for the default image height
constexpr double surfacePercentile = 0.99;      // of grain tops near the wall
constexpr double evenSpacingTolerance = 1e-3;   // relative scatter allowed in frame intervals

//- DEM sampling rate from the frame times; 0 for a single frame
double samplingRateOf(const std::vector<fs::path>& files, const std::vector<double>& times)
{
    const std::size_t n = times.size();
    if (n < 2)
    {
        return 0.0;
    }
    const double dt = (times.back() - times.front())/(n - 1);
    if (!(dt > 0.0))
    {
        throw Error("frame times do not increase (first " + formatNumber(times.front())
                    + " s, last " + formatNumber(times.back()) + " s)").at(files.back().string());
    }
    for (std::size_t i = 1; i < n; ++i)
    {
        if (std::abs((times[i] - times[i - 1]) - dt) > evenSpacingTolerance*dt)
        {
            throw Error("frames are not evenly spaced in time: interval "
                        + formatNumber(times[i] - times[i - 1]) + " s before this frame, mean "
                        + formatNumber(dt) + " s").at(files[i].string());
        }
    }
    return 1.0/dt;
}

//- The line of frameRate in cameraProperties (0 when it is not there or the file cannot be read)
int frameRateLine(const std::string& camFile)
{
    try
    {
        if (const Entry* e = Dictionary::read(camFile).findEntry("frameRate")) return e->line;
    }
    catch (const Error&)
    {
    }
    return 0;
}

//- How many DEM frames per camera frame; the camera rate must divide the sampling rate
int strideFor(double frameRate, double samplingRate, const std::string& camFile)
{
    if (frameRate <= 0.0 || samplingRate <= 0.0)
    {
        return 1;
    }
    const double ratio = samplingRate/frameRate;
    const double k = std::round(ratio);
    if (k < 1.0 || std::abs(ratio - k) > 1e-6*ratio)
    {
        std::string valid;
        for (int d = 1; d <= 6; ++d)
        {
            valid += (d > 1 ? ", " : "") + formatNumber(samplingRate/d);
        }
        throw Error("frameRate " + formatNumber(frameRate) + " Hz does not divide the DEM sampling rate "
                    + formatNumber(samplingRate) + " Hz (valid rates: " + valid + ", ... Hz)")
            .at(camFile, frameRateLine(camFile)).forKeyword("frameRate");
    }
    return static_cast<int>(k);
}

} // namespace


std::vector<double> FrameSelection::imageTimes() const
{
    std::vector<double> t;
    for (std::size_t i : selected) t.push_back(times[i]);
    return t;
}

FrameSelection selectFrames(const fs::path& framesDir, const CameraProperties& cam)
{
    FrameSelection s;
    s.files = listFrames(framesDir);
    if (s.files.empty())
    {
        throw Error("no frame files (*.gfr) in the frames folder").at(framesDir.string());
    }
    for (const fs::path& file : s.files)
    {
        s.headers.push_back(readFrameHeader(file));
        s.times.push_back(s.headers.back().time);
    }
    s.samplingRate = samplingRateOf(s.files, s.times);
    s.stride = strideFor(cam.frameRate(), s.samplingRate, cam.file());
    for (std::size_t i = 0; i < s.files.size(); i += s.stride)
    {
        s.selected.push_back(i);
    }
    return s;
}

std::vector<Frame> surfaceSamples(const FrameSelection& frames)
{
    const long nImages = frames.images();
    const long samples = std::min<long>(surfaceSampleFrames, nImages);
    std::vector<Frame> sampled;
    for (long k = 0; k < samples; ++k)
    {
        const long pick = samples > 1 ? k*(nImages - 1)/(samples - 1) : 0;
        sampled.push_back(readFrame(frames.imageFile(pick)));
    }
    return sampled;
}

double freeSurface(const CameraView& view, const std::vector<Frame>& frames, double baseTop)
{
    double surface = baseTop;
    for (const Frame& f : frames)
    {
        std::vector<double> tops;
        for (std::size_t i = 0; i < f.size(); ++i)
        {
            const double top = f.z[i] + 0.5*f.d[i];
            if (view.distanceFromWall(f.y[i]) <= view.depthOfField && std::isfinite(top))
            {
                tops.push_back(top);
            }
        }
        if (!tops.empty())
        {
            const std::size_t k = static_cast<std::size_t>(surfacePercentile*(tops.size() - 1));
            std::nth_element(tops.begin(), tops.begin() + k, tops.end());
            surface = std::max(surface, static_cast<double>(tops[k]));
        }
    }
    return surface;
}

} // namespace sideViewRun
} // namespace gf
