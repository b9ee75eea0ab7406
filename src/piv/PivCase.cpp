/*---------------------------------------------------------------------------*\
Description
    gf::PivCase (see PivCase.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PivCase.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseTree/Format.hpp"
#include "caseTree/PivSetup.hpp"
#include "caseTree/ViewGeometry.hpp"
#include "caseTree/VtkWriter.hpp"
#include "footage/ImageSequence.hpp"
#include "footage/LensCalibration.hpp"
#include "piv/ImagePreprocessor.hpp"
#include "piv/MultiPassPiv.hpp"
#include "piv/PivMaskBuilder.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <cstdlib>
#include <sstream>
#include <thread>
#include <tuple>

namespace gf
{

namespace
{

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

PivImage toPivImage(const cv::Mat& m)
{
    PivImage img(m.cols, m.rows);
    for (int y = 0; y < m.rows; ++y)
    {
        const float* src = m.ptr<float>(y);
        std::copy(src, src + m.cols, img.row(y));
    }
    return img;
}

std::string vtiName(long index)
{
    char name[32];
    std::snprintf(name, sizeof(name), "%06ld.vti", index);
    return name;
}

//- The largest displacement [px] of the valid vectors (flag 0) of a field
double largestValidDisplacement(const VectorField& f)
{
    double largest = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        if (f.flag[k] == VectorFlag::valid) largest = std::max(largest, std::hypot(f.u[k], f.v[k]));
    }
    return largest;
}

//- A pair of frames as read (for the masks) and as correlated
struct FramePair
{
    std::array<cv::Mat, 2> raw;
    std::array<PivImage, 2> image;
};

//- quarterRule adapt: the largest valid displacement [px] the chain with
//  `settings` measures on the probe pairs
double probeDisplacement
(
    const PivSettings& settings, const std::vector<FramePair>& probes, const PivMaskBuilder& masks
)
{
    MultiPassPiv piv(settings);
    double largest = 0.0;
    for (const FramePair& p : probes)
    {
        const PivMask mask = masks.build(p.raw[0], p.raw[1]);
        largest = std::max(largest, largestValidDisplacement(piv.process(p.image[0], p.image[1], mask)));
    }
    return largest;
}

std::string str(double v, int digits = 4)
{
    std::ostringstream s;
    s.precision(digits);
    s << v;
    return s.str();
}


//- The images to pair, as positions in the sequence: the options of the
//  command line over pivDict frames { start; end; stride; }
struct FrameRange
{
    long start = 0;
    long end = -1;     //!< inclusive; -1: the last image
    long stride = 1;
};

FrameRange frameRange(const Dictionary& frames, const PivCase::Options& options)
{
    FrameRange r;
    r.start = options.start ? *options.start : frames.lookupOrDefault<long>("start", 0);
    r.end = options.end ? *options.end : frames.lookupOrDefault<long>("end", -1);
    r.stride = options.stride ? *options.stride : frames.lookupOrDefault<long>("stride", 1);
    if (!options.start && r.start < 0)
    {
        throw frames.error("frames start " + std::to_string(r.start) + " must be 0 or more", "start");
    }
    if (!options.end && r.end < -1)
    {
        throw frames.error("frames end " + std::to_string(r.end) + " must be -1 (the last) or more", "end");
    }
    if (!options.stride && r.stride < 1)
    {
        throw frames.error("frames stride " + std::to_string(r.stride) + " must be 1 or more", "stride");
    }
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
    const std::string& view, const Dictionary& frames, const PivCase::Options& options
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

//- validation/minValidFraction: a pair with a smaller share of valid vectors
//  (flag 0 among all) is counted and warned about
double validSharePerPair(const Dictionary& validation)
{
    const double share = validation.lookupOrDefault<double>("minValidFraction", 0.5);
    if (!(share >= 0.0 && share <= 1.0))
    {
        throw validation.error
        (
            "keyword 'minValidFraction' is " + formatNumber(share, 6) + ", outside [0, 1]",
            "minValidFraction"
        );
    }
    return share;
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
    const PivCase::Warn& warn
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

//- Rewrites piv.pvd from the folder when a view stops on an error, so that
//  the pairs it finished are listed (the normal end writes it after waiting
//  for the other ranks)
class CollectionOnError
{
public:
    explicit CollectionOnError(std::function<void()> write)
    :
        write_(std::move(write)), exceptions_(std::uncaught_exceptions())
    {}
    ~CollectionOnError()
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
    CollectionOnError(const CollectionOnError&) = delete;
    CollectionOnError& operator=(const CollectionOnError&) = delete;

private:
    std::function<void()> write_;
    int exceptions_;
};

} // namespace

PivCase::PivCase(const CaseTree& tree, const Options& options)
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

std::vector<std::string> PivCase::pivDictKeywords()
{
    std::vector<std::string> keywords = {
        "views", "d43", "pairing", "quarterRule", "frames/start", "frames/end", "frames/stride",
        "validation/minValidFraction"};
    for (const std::string& k : PivSettings::keywords()) keywords.push_back(k);
    for (const std::string& k : ImagePreprocessor::keywords()) keywords.push_back("preprocessing/" + k);
    for (const std::string& k : PivMaskBuilder::keywords()) keywords.push_back("mask/" + k);
    return keywords;
}

fs::path PivCase::lockFile(const CaseTree& tree, int rank)
{
    return tree.root() / (rank == 0 ? ".pivFoam.lock" : ".pivFoam.rank" + std::to_string(rank) + ".lock");
}

std::pair<int, int> PivCase::launcherRank()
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

PivCase::Summary PivCase::run(const Progress::Sink& progressSink, const Warn& warn) const
{
    const Dictionary pivDict = tree_.readDict("system/pivDict");
    pivDict.checkKeywords(pivDictKeywords());
    std::optional<Dictionary> cam;
    if (tree_.has("constant/cameraProperties")) cam = tree_.readDict("constant/cameraProperties");

    // Views: option, pivDict, else every folder of images/ and every footage entry
    std::vector<std::string> views = options_.views;
    if (views.empty() && pivDict.found("views"))
    {
        views = pivDict.lookup<std::vector<std::string>>("views");
    }
    if (views.empty())
    {
        const fs::path images = tree_.root() / "images";
        if (fs::is_directory(images))
        {
            for (const auto& e : fs::directory_iterator(images))
            {
                const std::string name = e.path().filename().string();
                if (e.is_directory() && !name.empty() && name[0] != '.') views.push_back(name);
            }
        }
        if (cam && cam->isDict("views"))
        {
            for (const std::string& v : cam->subDict("views").keywords())
            {
                if (cam->subDict("views").isDict(v) && cam->subDict("views").subDict(v).found("footage")
                    && std::find(views.begin(), views.end(), v) == views.end())
                {
                    views.push_back(v);
                }
            }
        }
        std::sort(views.begin(), views.end());
    }
    if (views.empty())
    {
        throw Error
        (
            "no views to process: images/ holds no view folder and cameraProperties names no footage"
        ).at(tree_.display(tree_.root() / "images"));
    }

    const std::string pairing = options_.pairing.empty()
        ? pivDict.lookupChoiceOrDefault("pairing", {"pairwise", "timeResolved"}, "timeResolved")
        : options_.pairing;
    if (pairing != "pairwise" && pairing != "timeResolved")
    {
        throw Error("unknown pairing '" + pairing + "'; valid: pairwise timeResolved");
    }
    const FrameRange range = frameRange(pivDict.subOrEmptyDict("frames"), options_);
    const double minValidFraction = validSharePerPair
    (
        pivDict.isDict("validation") ? pivDict.subDict("validation") : Dictionary("validation")
    );
    const long start = range.start, endOpt = range.end;

    Summary summary;
    for (const std::string& view : views)
    {
        ViewSummary vs;
        vs.name = view;

        // Source of the frames
        fs::path source = tree_.images(view);
        if (cam)
        {
            const Dictionary camViews = cam->subOrEmptyDict("views");
            if (camViews.isDict(view) && camViews.subDict(view).found("footage"))
            {
                source = tree_.root() / camViews.subDict(view).lookup<std::string>("footage");
            }
        }
        ImageSequence seq = ImageSequence::open(source);

        // Geometry: one precedence for every stage (gf::ViewGeometry)
        const ViewGeometry g = ViewGeometry::resolve(tree_, view, {&pivDict});
        g.requirePixelSize();
        const std::string quarterRule = pivDict.lookupChoiceOrDefault
        (
            "quarterRule", {"warn", "adapt"}, "warn"
        );
        const std::vector<double> times = seq.times(g.frameRate);
        if (times.empty())
        {
            throw Error
            (
                "no times for view " + view + ": no times.dat beside the images and no "
                "'frameRate' in constant/cameraProperties"
            ).at(tree_.display(tree_.constant() / "cameraProperties")).forKeyword("frameRate");
        }

        PivSettings settings = PivSettings::read(pivDict, g.pixelSize, g.d43);
        ImagePreprocessor pre = ImagePreprocessor::read
        (
            pivDict.subOrEmptyDict("preprocessing"), g.pixelSize, g.d43
        );
        const PivMaskBuilder masks = PivMaskBuilder::read
        (
            pivDict.subOrEmptyDict("mask"), tree_.root(), g.pixelSize, g.d43
        );
        std::optional<LensCalibration> lens;
        if (cam && cam->isDict("lens"))
        {
            lens = LensCalibration::fromDict(cam->subDict("lens"));
            vs.undistorted = true;
        }
        // a window larger than the images is an error at windowSizes in pivDict
        auto checkWindowsFit = [&](int width, int height)
        {
            try
            {
                settings.check(width, height);
            }
            catch (const Error& e)
            {
                throw PivSettings::located(e, pivDict);
            }
        };
        vs.windowSizes = settings.windowSizes;
        vs.raw = !settings.validateLastPass;
        vs.pixelSize = g.pixelSize;
        vs.d43 = g.d43;
        if (g.d43 > 0.0 && settings.windowSizes[0] * g.pixelSize < 4.0 * g.d43 * (1 - 1e-9))
        {
            warn
            (
                "view " + view + ": first window " + std::to_string(settings.windowSizes[0])
              + " px = " + str(settings.windowSizes[0] * g.pixelSize / g.d43, 3)
              + " d43 is below the 4 d43 the paper requires (section 2.4)"
            );
        }

        // Pairs over the selected frame range (positions in the sequence); the times of the
        // pairs and the windows against the image size are checked before a pair is skipped
        // or computed, and before anything is written
        const long n = static_cast<long>(seq.size());
        const long last = endOpt < 0 ? n - 1 : std::min(endOpt, n - 1);
        const std::vector<std::pair<long, long>> allPairs = rangePairs
        (
            range, pairing, seq, view, pivDict.subOrEmptyDict("frames"), options_
        );
        checkPairIntervals(seq, times, allPairs, tree_.display(timesFile(seq)));
        {
            const cv::Mat first = seq.read(static_cast<std::size_t>(allPairs.front().first));
            vs.width = first.cols;
            vs.height = first.rows;
            checkWindowsFit(vs.width, vs.height);
        }
        std::vector<std::pair<long, long>> pairs;
        for (std::size_t p = 0; p < allPairs.size(); ++p)
        {
            if (static_cast<int>(p % options_.ranks) == options_.rank) pairs.push_back(allPairs[p]);
        }
        vs.pairs = static_cast<long>(pairs.size());

        const fs::path outDir = tree_.piv(view);
        fs::create_directories(outDir);

        // The background: per-pixel minimum of sampled frames of the range
        auto prepare = [&](const cv::Mat& raw)
        {
            cv::Mat img = raw;
            if (lens) img = lens->undistort(img);
            return img;
        };
        auto loadImage = [&](long i, cv::Mat& raw, PivImage& image)
        {
            raw = prepare(seq.read(static_cast<std::size_t>(i)));
            image = toPivImage(pre.any() ? pre.apply(raw) : raw);
        };
        if (pre.settings().background && !pairs.empty())
        {
            cv::Mat background;
            const long count = std::max<long>(1, pre.settings().backgroundFrames);
            for (long k = 0; k < count; ++k)
            {
                const long i = start + (last - start) * k / std::max<long>(1, count - 1);
                const cv::Mat img = prepare(seq.read(static_cast<std::size_t>(std::min(i, last))));
                background = background.empty() ? img.clone() : cv::min(background, img);
            }
            pre.setBackground(background);
        }

        // quarterRule adapt: the first window from probe pairs spread over the
        // range (the same on every rank), enlarged until it is at least 4x the
        // largest displacement the chain measures with it (paper §2.4)
        if (quarterRule == "adapt" && !allPairs.empty())
        {
            const std::size_t count = std::min<std::size_t>(quarterRuleProbes, allPairs.size());
            std::vector<FramePair> probes(count);
            for (std::size_t p = 0; p < count; ++p)
            {
                const auto& [ia, ib] = allPairs[count > 1 ? p * (allPairs.size() - 1) / (count - 1) : 0];
                loadImage(ia, probes[p].raw[0], probes[p].image[0]);
                loadImage(ib, probes[p].raw[1], probes[p].image[1]);
            }
            const int configured = settings.windowSizes[0];
            const int width = probes[0].image[0].width(), height = probes[0].image[0].height();
            checkWindowsFit(width, height);
            for (int round = 0; round < 8; ++round)
            {
                const double largest = probeDisplacement(settings, probes, masks);
                vs.probeDisplacement = largest;
                const int needed = PivSettings::evenAtLeast(4.0 * largest);
                if (needed <= settings.windowSizes[0]) break;
                if (needed > std::min(width, height))
                {
                    throw pivDict.error
                    (
                        "quarterRule adapt, view " + view + ": the largest displacement, " + str(largest, 3)
                      + " px per frame, needs a first window of " + std::to_string(needed) + " px (4x), "
                        "larger than the " + std::to_string(width) + " x " + std::to_string(height)
                      + " px images: use a higher frame rate or a coarser pixel size", "quarterRule"
                    );
                }
                settings.enlargeFirstWindow(needed);
            }
            vs.windowSizes = settings.windowSizes;
            vs.adaptedFrom = configured;
        }

        MultiPassPiv piv(settings);
        Progress progress("pivFoam " + view, vs.pairs, progressSink);
        long cachedIndex = -1;
        cv::Mat cachedRaw;
        PivImage cachedImage;
        bool displacementChecked = false;
        double validSum = 0.0;
        double lowestValid = 1.0;
        std::string lowestPair;
        const auto viewStart = Clock::now();
        std::vector<std::pair<double, std::string>> collection;

        const CollectionOnError listFinishedPairs([&]
        {
            writePvd(outDir / "piv.pvd", outputCollection(outDir, seq, times, [](const std::string&) {}));
        });
        for (const auto& [ia, ib] : pairs)
        {
            const long firstIndex = seq.index(static_cast<std::size_t>(ia));
            const std::string name = vtiName(firstIndex);
            const fs::path target = outDir / name;
            const double t0 = times[static_cast<std::size_t>(ia)];
            if (!options_.overwrite && fs::exists(target))
            {
                ++vs.skipped;
                progress.advance();
                continue;
            }
            auto load = [&](long i, cv::Mat& raw, PivImage& image)
            {
                if (i == cachedIndex) { raw = cachedRaw; image = cachedImage; return; }
                loadImage(i, raw, image);
            };
            cv::Mat rawA, rawB;
            PivImage a, b;
            load(ia, rawA, a);
            load(ib, rawB, b);
            cachedIndex = ib;
            cachedRaw = rawB;
            cachedImage = b;
            const double dt = times[static_cast<std::size_t>(ib)] - t0;   // > 0: checkPairIntervals
            vs.dt = dt;
            vs.width = a.width();
            vs.height = a.height();

            if (vs.computed == 0)
            {
                const auto planStart = Clock::now();
                piv.planTransforms();
                vs.planSeconds = since(planStart);
            }
            const auto pivStart = Clock::now();
            const std::clock_t cpuStart = std::clock();
            VectorField f;
            try
            {
                f = piv.process(a, b, masks.build(rawA, rawB));
            }
            catch (const Error& e)
            {
                throw Error(e.message()).at(seq.label(static_cast<std::size_t>(ia)));
            }
            vs.pivSeconds += since(pivStart);
            vs.pivCpuSeconds += static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;

            // x-z output: row j = 0 is the lowest z = the last image row of windows
            const int nx = f.nx(), nz = f.ny();
            const std::size_t count = f.size();
            std::vector<float> u(count), w(count), ux(count), uz(count), flag(count), ratio(count), corr(count);
            const double toSpeed = g.pixelSize / dt;
            const double maxDisplacement = largestValidDisplacement(f);
            std::size_t valid = 0;
            for (int j = 0; j < nz; ++j)
            {
                const int row = nz - 1 - j;
                for (int i = 0; i < nx; ++i)
                {
                    const std::size_t k = f.index(i, row);
                    const std::size_t o = static_cast<std::size_t>(j) * nx + i;
                    const VectorFlag fl = f.flag[k] == VectorFlag::rejected ? VectorFlag::masked : f.flag[k];
                    const bool data = fl != VectorFlag::masked;
                    const float nan = std::numeric_limits<float>::quiet_NaN();
                    u[o] = data ? static_cast<float>(f.u[k]) : nan;
                    w[o] = data ? static_cast<float>(-f.v[k]) : nan;
                    ux[o] = data ? static_cast<float>(f.u[k] * toSpeed) : nan;
                    uz[o] = data ? static_cast<float>(-f.v[k] * toSpeed) : nan;
                    flag[o] = static_cast<float>(static_cast<int>(fl));
                    ratio[o] = static_cast<float>(f.peakRatio[k]);
                    corr[o] = static_cast<float>(f.correlation[k]);
                    if (fl == VectorFlag::valid) ++valid;
                }
            }
            const double validShare = count ? static_cast<double>(valid) / count : 0.0;
            validSum += validShare;
            if (validShare < minValidFraction) ++vs.pairsBelowValid;
            if (lowestPair.empty() || validShare < lowestValid)
            {
                lowestValid = validShare;
                lowestPair = name;
            }
            vs.nx = nx;
            vs.nz = nz;
            if (!displacementChecked && valid > 0)
            {
                displacementChecked = true;
                if (settings.windowSizes[0] < 4.0 * maxDisplacement)
                {
                    warn
                    (
                        "view " + view + ": first window " + std::to_string(settings.windowSizes[0])
                      + " px is below 4x the largest displacement (" + str(maxDisplacement, 3)
                      + " px in pair " + name + "); use a larger first window"
                    );
                }
            }
            const double x0 = g.x0 + f.grid.centreX(0) * g.pixelSize;
            const double z0 = g.z0 + (a.height() - 1 - f.grid.centreY(nz - 1)) * g.pixelSize;
            const double spacing = f.grid.step * g.pixelSize;
            VtiImage vti(nx, nz, {x0, z0}, {spacing, spacing});
            vti.addField("u", u);
            vti.addField("w", w);
            vti.addVectorField("U", ux, uz);
            vti.addField("flag", flag);
            vti.addField("peakRatio", ratio);
            vti.addField("correlation", corr);
            vti.write(target);
            ++vs.computed;
            progress.advance();
        }
        progress.finish();
        if (vs.computed == 0 && !pairs.empty())
        {
            std::tie(vs.nx, vs.nz) = fieldGrid(outDir / vtiName(seq.index(static_cast<std::size_t>(pairs.front().first))));
        }
        vs.seconds = since(viewStart);
        vs.validFraction = vs.computed ? validSum / vs.computed : 0.0;
        if (vs.pairsBelowValid > 0)
        {
            warn
            (
                "view " + view + ": " + std::to_string(vs.pairsBelowValid) + " of "
              + std::to_string(vs.computed) + " pairs have fewer than "
              + formatNumber(100.0 * minValidFraction, 3) + " % valid vectors (pivDict validation/"
                "minValidFraction), " + formatNumber(100.0 * vs.validFraction, 3) + " % on average, "
              + formatNumber(100.0 * lowestValid, 3) + " % in " + lowestPair
              + ": blank or unseeded images, windows too small for the displacement, or a mask "
                "covering the flow?"
            );
        }

        // The collection lists every field in the folder; with several
        // ranks, wait for the others' pairs of this range first
        for (const auto& [ia, ib] : allPairs)
        {
            collection.emplace_back
            (
                times[static_cast<std::size_t>(ia)], vtiName(seq.index(static_cast<std::size_t>(ia)))
            );
        }
        auto missing = [&]()
        {
            long n = 0;
            for (const auto& entry : collection) n += !fs::exists(outDir / entry.second);
            return n;
        };
        if (options_.ranks > 1)
        {
            const double patience = 2.0 * since(viewStart) + 60.0;
            const auto waitStart = Clock::now();
            while (missing() > 0 && since(waitStart) < patience)
            {
                std::this_thread::sleep_for(std::chrono::milliseconds(200));
            }
            if (const long n = missing())
            {
                warn("view " + view + ": " + std::to_string(n) + " pairs of other ranks are missing; "
                     "piv.pvd lists the pairs present (rerun pivFoam to complete it)");
            }
        }
        writePvd(outDir / "piv.pvd", outputCollection(outDir, seq, times, warn));
        // the settings of these fields, for calibratePIV and granularProfiles (gf::PivSetup)
        const auto& [firstA, firstB] = allPairs.front();
        const PivSetup setup{g.pixelSize, g.d43, times[static_cast<std::size_t>(firstB)]
                             - times[static_cast<std::size_t>(firstA)], settings.windowSizes};
        atomicWriteText(outDir / "pivSetup", setup.dictionaryText());
        summary.views.push_back(vs);
    }
    return summary;
}

} // namespace gf
