#include "imaging/SideViewSequence.hpp"
#include "caseTree/Format.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/VtkWriter.hpp"
#include "frames/FrameFile.hpp"
#include "imaging/CameraProperties.hpp"
#include "imaging/ChuteWalls.hpp"
#include "imaging/SideViewRenderer.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gf
{

namespace
{

constexpr int surfaceSampleFrames = 16;        // frames scanned for the default image height
constexpr double surfacePercentile = 0.99;      // of grain tops near the wall
constexpr double evenSpacingTolerance = 1e-3;   // relative scatter allowed in frame intervals

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string imageName(long index, const std::string& extension)
{
    char name[40];
    std::snprintf(name, sizeof(name), "img_%06ld%s", index, extension.c_str());
    return name;
}

std::string truthName(long index)
{
    char name[40];
    std::snprintf(name, sizeof(name), "%06ld.vti", index);
    return name;
}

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
        int listed = 0;
        for (int d = 1; d <= 1000 && listed < 6; ++d)
        {
            const double rate = samplingRate/d;
            valid += (listed ? ", " : "") + formatNumber(rate);
            ++listed;
        }
        // at the line of frameRate in cameraProperties (the file alone when it is not there)
        int line = 0;
        try
        {
            if (const Entry* e = Dictionary::read(camFile).findEntry("frameRate")) line = e->line;
        }
        catch (const Error&)
        {
        }
        throw Error("frameRate " + formatNumber(frameRate) + " Hz does not divide the DEM sampling rate "
                    + formatNumber(samplingRate) + " Hz (valid rates: " + valid + ", ... Hz)")
            .at(camFile, line).forKeyword("frameRate");
    }
    return static_cast<int>(k);
}

//- The directory swap at the end: old output out of the way, staging in, old removed
void commitFolder(const fs::path& staging, const fs::path& target)
{
    std::error_code ec;
    fs::path old;
    if (fs::exists(target))
    {
        // hidden, like caseTree's temporary names, so listings of images/ never show it
        old = target.parent_path() / ("." + target.filename().string() + ".old.tmp");
        fs::remove_all(old, ec);
        fs::rename(target, old, ec);
        if (ec)
        {
            throw Error("cannot move the previous images aside: " + ec.message()).at(target.string());
        }
    }
    fs::rename(staging, target, ec);
    if (ec)
    {
        throw Error("cannot move the rendered images into place: " + ec.message()).at(target.string());
    }
    if (!old.empty())
    {
        fs::remove_all(old, ec);
    }
}

void writeTruth
(
    const SideViewImage& image, const CameraView& view, const fs::path& path
)
{
    const int nx = view.nx, nz = view.nz;
    const std::size_t n = static_cast<std::size_t>(nx)*nz;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> vx(n), vz(n), u(n), w(n), id(n);
    const double toPxPerFrame = view.frameRate > 0.0 ? 1.0/(view.pixelSize*view.frameRate) : 0.0;
    for (int j = 0; j < nz; ++j)
    {
        const int row = nz - 1 - j;   // VTK index j = 0 is the lowest z
        for (int c = 0; c < nx; ++c)
        {
            const std::size_t src = static_cast<std::size_t>(row)*nx + c;
            const std::size_t dst = static_cast<std::size_t>(j)*nx + c;
            vx[dst] = image.truthVx[src];
            vz[dst] = image.truthVz[src];
            id[dst] = image.truthId[src];
            u[dst] = toPxPerFrame > 0.0 ? static_cast<float>(vx[dst]*toPxPerFrame) : nan;
            w[dst] = toPxPerFrame > 0.0 ? static_cast<float>(vz[dst]*toPxPerFrame) : nan;
        }
    }
    VtiImage vti(nx, nz, {view.x0, view.z0}, {view.pixelSize, view.pixelSize});
    vti.addField("u", u);
    vti.addField("w", w);
    vti.addVectorField("U", vx, vz);
    vti.addField("id", id);
    vti.write(path);
}

} // namespace


SideViewSequence::SideViewSequence(CaseTree tree)
:
    tree_(std::move(tree))
{}


SideViewSequence::Summary SideViewSequence::run(const Progress::Sink& sink) const
{
    const Clock::time_point start = Clock::now();
    Summary summary;

    const ChuteWalls walls = ChuteWalls::read(tree_.dem() / "chuteGeometry");
    const CameraProperties cam = CameraProperties::read(tree_.constant() / "cameraProperties", walls);
    std::vector<CameraProperties::ViewSpec> specs = cam.select(viewNames_);
    summary.warnings = cam.warnings();
    const bool truth = forceTruth_ || cam.truth();

    // Frames: all headers first, so that a bad file stops us before any rendering
    const std::vector<fs::path> allFiles = listFrames(tree_.frames());
    if (allFiles.empty())
    {
        throw Error("no frame files (*.gfr) in the frames folder").at(tree_.frames().string());
    }
    std::vector<Frame> headers;
    std::vector<double> times;
    for (const fs::path& file : allFiles)
    {
        headers.push_back(readFrameHeader(file));
        times.push_back(headers.back().time);
    }
    summary.framesAvailable = static_cast<long>(allFiles.size());
    summary.samplingRate = samplingRateOf(allFiles, times);
    summary.stride = strideFor(cam.frameRate(), summary.samplingRate, cam.file());
    const double frameRate = cam.frameRate() > 0.0 ? cam.frameRate() : summary.samplingRate;

    std::vector<std::size_t> selected;
    for (std::size_t i = 0; i < allFiles.size(); i += summary.stride)
    {
        selected.push_back(i);
    }
    const long nImages = static_cast<long>(selected.size());
    summary.images = nImages;

    // Field of view defaults
    const Frame& first = headers.front();
    const double xlo = first.box[1] > first.box[0] ? first.box[0] : 0.0;
    std::vector<Frame> surfaceFrames;
    bool needSurface = false;
    for (const auto& spec : specs) needSurface = needSurface || !spec.hasResolution;
    if (needSurface)
    {
        const long samples = std::min<long>(surfaceSampleFrames, nImages);
        for (long k = 0; k < samples; ++k)
        {
            const long pick = samples > 1 ? k*(nImages - 1)/(samples - 1) : 0;
            surfaceFrames.push_back(readFrame(allFiles[selected[pick]]));
        }
    }
    // Views without a resolution share one top (the highest over every view of the
    // dictionary, selected or not), so that SV1 and SV2 images of a case have the same
    // height however they are rendered
    double commonTop = 0.0;
    for (const auto& spec : cam.views())
    {
        if (spec.hasResolution)
        {
            continue;
        }
        const CameraView& v = spec.view;
        double surface = walls.baseTop;
        for (const Frame& f : surfaceFrames)
        {
            std::vector<double> tops;
            for (std::size_t i = 0; i < f.size(); ++i)
            {
                const double top = f.z[i] + 0.5*f.d[i];
                if (v.distanceFromWall(f.y[i]) <= v.depthOfField && std::isfinite(top))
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
        commonTop = std::max(commonTop, surface + spec.surfaceMargin);
    }
    for (auto& spec : specs)
    {
        CameraView& v = spec.view;
        v.frameRate = frameRate;
        const double p = v.pixelSize;
        if (!spec.hasOrigin)
        {
            v.x0 = xlo + 0.5*p;
            v.z0 = 0.5*p;
        }
        if (!spec.hasResolution)
        {
            v.nx = std::max(1, static_cast<int>(std::ceil(walls.xLength/p - 1e-6)));
            v.nz = std::max(1, static_cast<int>(std::ceil((commonTop - (v.z0 - 0.5*p))/p - 1e-6)));
        }
        summary.views.push_back(v);
    }
    surfaceFrames.clear();

    // Staging folders
    std::vector<fs::path> staging;
    for (const auto& spec : specs)
    {
        const fs::path target = tree_.images(spec.view.name);
        fs::path temp = temporaryPathFor(target);
        std::error_code ec;
        fs::remove_all(temp, ec);
        fs::create_directories(truth ? temp / "truth" : temp, ec);
        if (ec)
        {
            throw Error("cannot create the image folder: " + ec.message()).at(temp.string());
        }
        staging.push_back(temp);
    }
    auto removeStaging = [&staging]()
    {
        for (const fs::path& s : staging)
        {
            std::error_code ec;
            fs::remove_all(s, ec);
        }
    };

    const SideViewRenderer renderer(cam.render());
    const double periodLength = walls.periodic ? walls.xLength : 0.0;
    const std::string extension = cam.imageExtension();
    const int bits = cam.imageBits();
    const std::vector<int> pngParams{cv::IMWRITE_PNG_COMPRESSION, 1};

    Progress progress("renderSideViews", nImages, sink);
    std::atomic<bool> failed{false};
    std::exception_ptr firstError;
    std::mutex mutex;
    double readSeconds = 0.0, renderSeconds = 0.0, writeSeconds = 0.0, drawnTotal = 0.0;

#ifdef _OPENMP
    summary.threads = omp_get_max_threads();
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
            const fs::path& file = allFiles[selected[image]];
            Clock::time_point t0 = Clock::now();
            const Frame frame = readFrame(file);
            const double tRead = secondsSince(t0);
            double tRender = 0.0, tWrite = 0.0, drawn = 0.0;
            for (std::size_t v = 0; v < summary.views.size(); ++v)
            {
                const CameraView& view = summary.views[v];
                t0 = Clock::now();
                const SideViewImage rendered = renderer.render(frame, view, periodLength,
                                                               static_cast<std::uint64_t>(image), truth);
                const cv::Mat out = SideViewRenderer::quantise(rendered.intensity, bits);
                tRender += secondsSince(t0);
                drawn += rendered.drawn;

                t0 = Clock::now();
                const fs::path path = staging[v] / imageName(image, extension);
                bool ok = false;
                try
                {
                    ok = extension == ".png" ? cv::imwrite(path.string(), out, pngParams)
                                             : cv::imwrite(path.string(), out);
                }
                catch (const cv::Exception& e)
                {
                    throw Error(std::string("OpenCV could not write the image: ") + e.what())
                        .at(path.string());
                }
                if (!ok)
                {
                    throw Error("OpenCV could not write the image").at(path.string());
                }
                if (truth)
                {
                    #pragma omp critical(gfVtkWrite)
                    writeTruth(rendered, view, staging[v] / "truth" / truthName(image));
                }
                tWrite += secondsSince(t0);
            }
            {
                std::lock_guard<std::mutex> lock(mutex);
                readSeconds += tRead;
                renderSeconds += tRender;
                writeSeconds += tWrite;
                drawnTotal += drawn;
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
        removeStaging();
        std::rethrow_exception(firstError);
    }
    progress.finish();

    try
    {
        for (std::size_t v = 0; v < summary.views.size(); ++v)
        {
            // DatTable's 8 digits would cost 1e-4 of the frame interval at t ~ 10 s; the same
            // format with 15 digits keeps PIV's dt exact
            std::ostringstream table;
            table.precision(15);
            table << "# renderSideViews: view " << summary.views[v].name << ", " << nImages
                  << " images at " << formatNumber(frameRate) << " Hz\n# index time [s]\n";
            for (long image = 0; image < nImages; ++image)
            {
                table << image << " " << times[selected[image]] << "\n";
            }
            atomicWriteText(staging[v] / "times.dat", table.str());
            atomicWriteText(staging[v] / "viewInfo", summary.views[v].viewInfoText());
        }
        for (std::size_t v = 0; v < summary.views.size(); ++v)
        {
            commitFolder(staging[v], tree_.images(summary.views[v].name));
        }
    }
    catch (...)
    {
        removeStaging();
        throw;
    }

    summary.readSeconds = readSeconds;
    summary.renderSeconds = renderSeconds;
    summary.writeSeconds = writeSeconds;
    summary.meanDrawn = nImages > 0 ? drawnTotal/(nImages*static_cast<double>(summary.views.size())) : 0.0;
    summary.wallSeconds = secondsSince(start);
    return summary;
}

} // namespace gf
