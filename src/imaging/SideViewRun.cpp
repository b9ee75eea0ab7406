/*---------------------------------------------------------------------------*\
Description
    gf::sideViewRun::SequenceRun (see SideViewRun.hpp).
\*---------------------------------------------------------------------------*/
#include "imaging/SideViewRun.hpp"

#include "caseDict/Error.hpp"
#include "imaging/SideViewOutput.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gf
{
namespace sideViewRun
{

using Clock = std::chrono::steady_clock;

SequenceRun::SequenceRun
(
    const CaseTree& tree, const std::vector<std::string>& viewNames, bool forceTruth
)
:
    tree_(tree), viewNames_(viewNames), forceTruth_(forceTruth), start_(Clock::now())
{}

void SequenceRun::readCamera()
{
    walls_ = ChuteWalls::read(tree_.dem() / "chuteGeometry");
    cam_ = CameraProperties::read(tree_.constant() / "cameraProperties", walls_);
    specs_ = cam_.select(viewNames_);
    summary_.warnings = cam_.warnings();
    truth_ = forceTruth_ || cam_.truth();
    extension_ = cam_.imageExtension();
}

void SequenceRun::selectFrames()
{
    frames_ = sideViewRun::selectFrames(tree_.frames(), cam_);
    summary_.framesAvailable = static_cast<long>(frames_.files.size());
    summary_.samplingRate = frames_.samplingRate;
    summary_.stride = frames_.stride;
    summary_.images = frames_.images();
    frameRate_ = cam_.frameRate() > 0.0 ? cam_.frameRate() : frames_.samplingRate;
}

double SequenceRun::commonTop() const
{
    std::vector<Frame> samples;
    const bool needSurface = std::any_of(specs_.begin(), specs_.end(),
                                         [](const auto& spec) { return !spec.hasResolution; });
    if (needSurface) samples = surfaceSamples(frames_);
    double top = 0.0;
    for (const auto& spec : cam_.views())
    {
        if (spec.hasResolution)
        {
            continue;
        }
        top = std::max(top, freeSurface(spec.view, samples, walls_.baseTop) + spec.surfaceMargin);
    }
    return top;
}

void SequenceRun::resolveFieldOfView()
{
    const Frame& first = frames_.headers.front();
    const double xlo = first.box[1] > first.box[0] ? first.box[0] : 0.0;
    const double top = commonTop();
    for (auto& spec : specs_)
    {
        CameraView& v = spec.view;
        v.frameRate = frameRate_;
        const double p = v.pixelSize;
        if (!spec.hasOrigin)
        {
            v.x0 = xlo + 0.5*p;
            v.z0 = 0.5*p;
        }
        if (!spec.hasResolution)
        {
            v.nx = std::max(1, static_cast<int>(std::ceil(walls_.xLength/p - 1e-6)));
            v.nz = std::max(1, static_cast<int>(std::ceil((top - (v.z0 - 0.5*p))/p - 1e-6)));
        }
        summary_.views.push_back(v);
    }
}

void SequenceRun::makeStagingFolders()
{
    // a commit a kill interrupted leaves the earlier views aside: back first
    recoverInterruptedCommit(tree_.root(), viewNames());
    for (const auto& spec : specs_)
    {
        const fs::path temp = temporaryPathFor(tree_.images(spec.view.name));
        std::error_code ec;
        fs::remove_all(temp, ec);
        fs::create_directories(truth_ ? temp / "truth" : temp, ec);
        if (ec)
        {
            throw Error("cannot create the image folder: " + ec.message()).at(temp.string());
        }
        staging_.push_back(temp);
    }
}

void SequenceRun::writeViewImage
(
    const SideViewImage& rendered, const cv::Mat& quantised, std::size_t v, long image
) const
{
    writeImage(quantised, staging_[v] / imageName(image, extension_));
    if (truth_)
    {
        #pragma omp critical(gfVtkWrite)
        writeTruth(rendered, summary_.views[v], staging_[v] / "truth" / truthName(image));
    }
}

SequenceRun::ImageCost SequenceRun::renderImage(const SideViewRenderer& renderer, long image) const
{
    const double periodLength = walls_.periodic ? walls_.xLength : 0.0;
    ImageCost cost;
    Clock::time_point t0 = Clock::now();
    const Frame frame = readFrame(frames_.imageFile(image));
    cost.read = secondsSince(t0);
    for (std::size_t v = 0; v < summary_.views.size(); ++v)
    {
        t0 = Clock::now();
        const SideViewImage rendered = renderer.render(frame, summary_.views[v], periodLength,
                                                       static_cast<std::uint64_t>(image), truth_);
        const cv::Mat quantised = SideViewRenderer::quantise(rendered.intensity, cam_.imageBits());
        cost.render += secondsSince(t0);
        cost.drawn += rendered.drawn;
        t0 = Clock::now();
        writeViewImage(rendered, quantised, v, image);
        cost.write += secondsSince(t0);
    }
    return cost;
}

void SequenceRun::renderImages(const Progress::Sink& sink)
{
    const SideViewRenderer renderer(cam_.render());
    const long nImages = summary_.images;
    Progress progress("renderSideViews", nImages, sink);
    std::atomic<bool> failed{false};
    std::exception_ptr firstError;
    std::mutex mutex;
#ifdef _OPENMP
    summary_.threads = omp_get_max_threads();
#endif
    #pragma omp parallel for schedule(dynamic, 1)
    for (long image = 0; image < nImages; ++image)
    {
        if (failed.load())
        {
            continue;
        }
        try
        {
            const ImageCost c = renderImage(renderer, image);
            {
                std::lock_guard<std::mutex> lock(mutex);
                cost_.add(c);
            }
            progress.advance();
        }
        catch (...)
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (!failed.exchange(true))
            {
                firstError = std::current_exception();
            }
        }
    }
    if (failed.load())
    {
        std::rethrow_exception(firstError);
    }
    progress.finish();
}

void SequenceRun::writeTables() const
{
    const std::vector<double> times = frames_.imageTimes();
    for (std::size_t v = 0; v < summary_.views.size(); ++v)
    {
        atomicWriteText(staging_[v] / "times.dat", timesTable(summary_.views[v].name, frameRate_, times));
        atomicWriteText(staging_[v] / "viewInfo", summary_.views[v].viewInfoText());
    }
}

std::vector<std::string> SequenceRun::viewNames() const
{
    std::vector<std::string> names;
    for (const auto& spec : specs_) names.push_back(spec.view.name);
    return names;
}

void SequenceRun::commitViews() const
{
    commitFolders(tree_.root(), staging_, viewNames());
}

void SequenceRun::removeStaging() const
{
    for (const fs::path& s : staging_)
    {
        std::error_code ec;
        fs::remove_all(s, ec);
    }
}

RenderSideViewsCase::Summary SequenceRun::finish()
{
    const long nImages = summary_.images;
    summary_.readSeconds = cost_.read;
    summary_.renderSeconds = cost_.render;
    summary_.writeSeconds = cost_.write;
    summary_.meanDrawn = nImages > 0 ? cost_.drawn/(nImages*static_cast<double>(summary_.views.size())) : 0.0;
    summary_.wallSeconds = secondsSince(start_);
    return summary_;
}

} // namespace sideViewRun
} // namespace gf
