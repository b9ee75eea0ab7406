/*---------------------------------------------------------------------------*\
Description
    gf::pivRun::ViewRun (see PivViewRun.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PivViewRun.hpp"

#include "caseTree/Format.hpp"
#include "caseTree/PivSetup.hpp"
#include "caseTree/VtkWriter.hpp"
#include "piv/MultiPassPiv.hpp"
#include "piv/PivOutputFolder.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <sstream>
#include <thread>
#include <tuple>

namespace gf
{
namespace pivRun
{

namespace
{

using Clock = std::chrono::steady_clock;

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


//- validation/minValidFraction: a pair with a smaller share of valid vectors
//  (flag 0 among all) is counted and warned about
double validSharePerPair(const Dictionary& validation)
{
    return validation.requireRange("minValidFraction", validation.lookupOrDefault<double>("minValidFraction", 0.5),
                                   0, 1, true);
}

//- Views: the option, pivDict `views`, else every folder of images/ and every footage entry
std::vector<std::string> viewsOf
(
    const CaseTree& tree, const PivFoamCase::Options& options, const Dictionary& pivDict,
    const std::optional<Dictionary>& cam
)
{
    std::vector<std::string> views = options.views;
    if (views.empty() && pivDict.found("views"))
    {
        views = pivDict.lookup<std::vector<std::string>>("views");
    }
    if (views.empty())
    {
        const fs::path images = tree.root() / "images";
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
        ).at(tree.display(tree.root() / "images"));
    }
    return views;
}


} // namespace


RunInputs readRunInputs(const CaseTree& tree, const PivFoamCase::Options& options)
{
    RunInputs in;
    in.pivDict = tree.readDict("system/pivDict");
    in.pivDict.checkKeywords(PivFoamCase::pivDictKeywords());
    if (tree.has("constant/cameraProperties")) in.cam = tree.readDict("constant/cameraProperties");
    in.views = viewsOf(tree, options, in.pivDict, in.cam);
    in.pairing = options.pairing.empty()
        ? in.pivDict.lookupChoiceOrDefault("pairing", {"pairwise", "timeResolved"}, "timeResolved")
        : options.pairing;
    if (in.pairing != "pairwise" && in.pairing != "timeResolved")
    {
        throw Error("unknown pairing '" + in.pairing + "'; valid: pairwise timeResolved");
    }
    in.range = frameRange(in.pivDict.subOrEmptyDict("frames"), options);
    in.minValidFraction = validSharePerPair
    (
        in.pivDict.isDict("validation") ? in.pivDict.subDict("validation") : Dictionary("validation")
    );
    return in;
}


cv::Mat ViewRun::prepare(const cv::Mat& raw) const
{
    return lens_ ? lens_->undistort(raw) : raw;
}


void ViewRun::loadImage(long i, cv::Mat& raw, PivImage& image) const
{
    raw = prepare(seq_.read(static_cast<std::size_t>(i)));
    image = toPivImage(pre_.any() ? pre_.apply(raw) : raw);
}

void ViewRun::openFrames()
{
    fs::path source = tree_.images(view_);
    if (in_.cam)
    {
        const Dictionary camViews = in_.cam->subOrEmptyDict("views");
        if (camViews.isDict(view_) && camViews.subDict(view_).found("footage"))
        {
            source = tree_.root() / camViews.subDict(view_).lookup<std::string>("footage");
        }
    }
    seq_ = ImageSequence::open(source);

    // Geometry: one precedence for every stage (gf::ViewGeometry)
    g_ = ViewGeometry::resolve(tree_, view_, {&in_.pivDict});
    dataBits();
    g_.requirePixelSize();
    quarterRule_ = in_.pivDict.lookupChoiceOrDefault("quarterRule", {"warn", "adapt"}, "warn");
    times_ = seq_.times(g_.frameRate);
    if (times_.empty())
    {
        throw Error
        (
            "no times for view " + view_ + ": no times.dat beside the images and no "
            "'frameRate' in constant/cameraProperties"
        ).at(tree_.display(tree_.constant() / "cameraProperties")).forKeyword("frameRate");
    }
}


void ViewRun::dataBits()
{
    // the data bits of 16-bit footage: gf::ViewGeometry's bitDepth (the view's over the top level's)
    if (g_.bitDepth > 0) seq_.setDataBits(g_.bitDepth);
    if (seq_.size() == 0) return;
    seq_.read(0);
    if (seq_.bits() == 16 && seq_.dataBits() == 0 && seq_.largestCount() < 4096.0)
    {
        warn_
        (
            "view " + view_ + ": the 16-bit frames never exceed " + std::to_string(long(seq_.largestCount()))
          + " (first frame): 12-bit data in 16-bit containers? Read as a fraction of 65535 they are"
            " nearly black (masks and thresholds are fractions of full scale): set 'bitDepth 12;' in"
            " constant/cameraProperties"
        );
    }
}


void ViewRun::readSettings()
{
    const Dictionary& pivDict = in_.pivDict;
    settings_ = PivSettings::read(pivDict, g_.pixelSize, g_.d43);
    pre_ = ImagePreprocessor::read(pivDict.subOrEmptyDict("preprocessing"), g_.pixelSize, g_.d43);
    masks_ = PivMaskBuilder::read(pivDict.subOrEmptyDict("mask"), tree_.root(), g_.pixelSize, g_.d43);
    if (in_.cam && in_.cam->isDict("lens"))
    {
        lens_ = LensCalibration::fromDict(in_.cam->subDict("lens"));
        vs_.undistorted = true;
    }
    vs_.windowSizes = settings_.windowSizes;
    vs_.raw = !settings_.validateLastPass;
    vs_.pixelSize = g_.pixelSize;
    vs_.d43 = g_.d43;
    if (g_.d43 > 0.0 && settings_.windowSizes[0] * g_.pixelSize < 4.0 * g_.d43 * (1 - 1e-9))
    {
        warn_
        (
            "view " + view_ + ": first window " + std::to_string(settings_.windowSizes[0])
          + " px = " + formatNumber(settings_.windowSizes[0] * g_.pixelSize / g_.d43, 3)
          + " d43 is below the 4 d43 the paper requires (section 2.4)"
        );
    }
}


void ViewRun::checkWindowsFit(int width, int height) const
{
    try
    {
        settings_.check(width, height);
    }
    catch (const Error& e)
    {
        throw PivSettings::located(e, in_.pivDict);
    }
}


void ViewRun::selectPairs()
{
    const long n = static_cast<long>(seq_.size());
    last_ = in_.range.end < 0 ? n - 1 : std::min(in_.range.end, n - 1);
    allPairs_ = rangePairs(in_.range, in_.pairing, seq_, view_, in_.pivDict.subOrEmptyDict("frames"), options_);
    checkPairIntervals(seq_, times_, allPairs_, tree_.display(timesFile(seq_)));
    {
        const cv::Mat first = seq_.read(static_cast<std::size_t>(allPairs_.front().first));
        vs_.width = first.cols;
        vs_.height = first.rows;
        checkWindowsFit(vs_.width, vs_.height);
    }
    for (std::size_t p = 0; p < allPairs_.size(); ++p)
    {
        if (static_cast<int>(p % options_.ranks) == options_.rank) pairs_.push_back(allPairs_[p]);
    }
    vs_.pairs = static_cast<long>(pairs_.size());
    outDir_ = tree_.piv(view_);
    fs::create_directories(outDir_);
}


void ViewRun::subtractBackground()
{
    if (!pre_.settings().background || pairs_.empty()) return;
    const long start = in_.range.start;
    cv::Mat background;
    const long count = std::max<long>(1, pre_.settings().backgroundFrames);
    for (long k = 0; k < count; ++k)
    {
        const long i = start + (last_ - start) * k / std::max<long>(1, count - 1);
        const cv::Mat img = prepare(seq_.read(static_cast<std::size_t>(std::min(i, last_))));
        background = background.empty() ? img.clone() : cv::min(background, img);
    }
    pre_.setBackground(background);
}


void ViewRun::adaptFirstWindow()
{
    if (quarterRule_ != "adapt" || allPairs_.empty()) return;
    const std::size_t count = std::min<std::size_t>(PivFoamCase::quarterRuleProbes, allPairs_.size());
    std::vector<FramePair> probes(count);
    for (std::size_t p = 0; p < count; ++p)
    {
        const auto& [ia, ib] = allPairs_[count > 1 ? p * (allPairs_.size() - 1) / (count - 1) : 0];
        loadImage(ia, probes[p].raw[0], probes[p].image[0]);
        loadImage(ib, probes[p].raw[1], probes[p].image[1]);
    }
    const int configured = settings_.windowSizes[0];
    const int width = probes[0].image[0].width(), height = probes[0].image[0].height();
    checkWindowsFit(width, height);
    for (int round = 0; round < 8; ++round)
    {
        const double largest = probeDisplacement(settings_, probes, masks_);
        vs_.probeDisplacement = largest;
        const int needed = PivSettings::evenAtLeast(4.0 * largest);
        if (needed <= settings_.windowSizes[0]) break;
        if (needed > std::min(width, height))
        {
            throw in_.pivDict.error
            (
                "quarterRule adapt, view " + view_ + ": the largest displacement, " + formatNumber(largest, 3)
              + " px per frame, needs a first window of " + std::to_string(needed) + " px (4x), "
                "larger than the " + std::to_string(width) + " x " + std::to_string(height)
              + " px images: use a higher frame rate or a coarser pixel size", "quarterRule"
            );
        }
        settings_.enlargeFirstWindow(needed);
    }
    vs_.windowSizes = settings_.windowSizes;
    vs_.adaptedFrom = configured;
}


void ViewRun::correlatePairs(const Progress::Sink& progressSink)
{
    MultiPassPiv piv(settings_);
    Progress progress("pivFoam " + view_, vs_.pairs, progressSink);
    long cachedIndex = -1;
    cv::Mat cachedRaw;
    PivImage cachedImage;
    viewStart_ = Clock::now();

    const CollectionOnError listFinishedPairs([&]
    {
        writePvd(outDir_ / "piv.pvd", outputCollection(outDir_, seq_, times_, [](const std::string&) {}));
    });
    for (const auto& [ia, ib] : pairs_)
    {
        const std::string name = vtiName(seq_.index(static_cast<std::size_t>(ia)));
        const fs::path target = outDir_ / name;
        if (!options_.overwrite && fs::exists(target))
        {
            ++vs_.skipped;
            progress.resumedFrom(1);   // an earlier run's pair: done, not in this run's rate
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
        // > 0: checkPairIntervals
        const double dt = times_[static_cast<std::size_t>(ib)] - times_[static_cast<std::size_t>(ia)];
        vs_.dt = dt;
        vs_.width = a.width();
        vs_.height = a.height();

        if (vs_.computed == 0)
        {
            const auto planStart = Clock::now();
            piv.planTransforms();
            vs_.planSeconds = secondsSince(planStart);
        }
        const auto pivStart = Clock::now();
        const std::clock_t cpuStart = std::clock();
        VectorField f;
        try
        {
            f = piv.process(a, b, masks_.build(rawA, rawB));
        }
        catch (const Error& e)
        {
            throw Error(e.message()).at(seq_.label(static_cast<std::size_t>(ia)));
        }
        vs_.pivSeconds += secondsSince(pivStart);
        vs_.pivCpuSeconds += static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        writeField(f, a, dt, name, target);
        ++vs_.computed;
        progress.advance();
    }
    progress.finish();
    if (vs_.computed == 0 && !pairs_.empty())
    {
        std::tie(vs_.nx, vs_.nz) = fieldGrid(outDir_ / vtiName(seq_.index(static_cast<std::size_t>(pairs_.front().first))));
    }
    vs_.seconds = secondsSince(viewStart_);
    vs_.validFraction = vs_.computed ? validSum_ / vs_.computed : 0.0;
}


void ViewRun::writeField
(
    const VectorField& f, const PivImage& a, double dt, const std::string& name, const fs::path& target
)
{
    // x-z output: row j = 0 is the lowest z = the last image row of windows
    const int nx = f.nx(), nz = f.ny();
    const std::size_t count = f.size();
    std::vector<float> u(count), w(count), ux(count), uz(count), flag(count), ratio(count), corr(count);
    const double toSpeed = g_.pixelSize / dt;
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
    validSum_ += validShare;
    if (validShare < in_.minValidFraction) ++vs_.pairsBelowValid;
    if (lowestPair_.empty() || validShare < lowestValid_)
    {
        lowestValid_ = validShare;
        lowestPair_ = name;
    }
    vs_.nx = nx;
    vs_.nz = nz;
    if (!displacementChecked_ && valid > 0)
    {
        displacementChecked_ = true;
        if (settings_.windowSizes[0] < 4.0 * maxDisplacement)
        {
            warn_
            (
                "view " + view_ + ": first window " + std::to_string(settings_.windowSizes[0])
              + " px is below 4x the largest displacement (" + formatNumber(maxDisplacement, 3)
              + " px in pair " + name + "); use a larger first window"
            );
        }
    }
    const double x0 = g_.x0 + f.grid.centreX(0) * g_.pixelSize;
    const double z0 = g_.z0 + (a.height() - 1 - f.grid.centreY(nz - 1)) * g_.pixelSize;
    const double spacing = f.grid.step * g_.pixelSize;
    VtiImage vti(nx, nz, {x0, z0}, {spacing, spacing});
    vti.addField("u", u);
    vti.addField("w", w);
    vti.addVectorField("U", ux, uz);
    vti.addField("flag", flag);
    vti.addField("peakRatio", ratio);
    vti.addField("correlation", corr);
    vti.write(target);
}


void ViewRun::reportValidShares() const
{
    if (vs_.pairsBelowValid == 0) return;
    warn_
    (
        "view " + view_ + ": " + std::to_string(vs_.pairsBelowValid) + " of "
      + std::to_string(vs_.computed) + " pairs have fewer than "
      + formatNumber(100.0 * in_.minValidFraction, 3) + " % valid vectors (pivDict validation/"
        "minValidFraction), " + formatNumber(100.0 * vs_.validFraction, 3) + " % on average, "
      + formatNumber(100.0 * lowestValid_, 3) + " % in " + lowestPair_
      + ": blank or unseeded images, windows too small for the displacement, or a mask "
        "covering the flow?"
    );
}


void ViewRun::writeCollection()
{
    std::vector<std::pair<double, std::string>> collection;
    for (const auto& [ia, ib] : allPairs_)
    {
        collection.emplace_back
        (
            times_[static_cast<std::size_t>(ia)], vtiName(seq_.index(static_cast<std::size_t>(ia)))
        );
    }
    auto missing = [&]()
    {
        long n = 0;
        for (const auto& entry : collection) n += !fs::exists(outDir_ / entry.second);
        return n;
    };
    if (options_.ranks > 1)
    {
        const double patience = 2.0 * secondsSince(viewStart_) + 60.0;
        const auto waitStart = Clock::now();
        while (missing() > 0 && secondsSince(waitStart) < patience)
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
        }
        if (const long n = missing())
        {
            warn_("view " + view_ + ": " + std::to_string(n) + " pairs of other ranks are missing; "
                  "piv.pvd lists the pairs present (rerun pivFoam to complete it)");
        }
    }
    writePvd(outDir_ / "piv.pvd", outputCollection(outDir_, seq_, times_, warn_));
    // the settings of these fields, for calibratePIV and granularProfiles (gf::PivSetup)
    const auto& [firstA, firstB] = allPairs_.front();
    const PivSetup setup{g_.pixelSize, g_.d43, times_[static_cast<std::size_t>(firstB)]
                         - times_[static_cast<std::size_t>(firstA)], settings_.windowSizes};
    atomicWriteText(outDir_ / "pivSetup", setup.dictionaryText());
}

} // namespace pivRun
} // namespace gf
