#include "profiles/ProfileSettings.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/ViewGeometry.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

std::optional<Dictionary> readIfPresent(const CaseTree& tree, const fs::path& relative,
                                        double d43)
{
    if (!tree.has(relative))
    {
        return std::nullopt;
    }
    Dictionary d = Dictionary::read(tree.display(tree.root()/relative));
    if (d43 > 0)
    {
        d.setD43(d43);
    }
    return d;
}

} // namespace


std::vector<std::string> ProfileSettings::keywords()
{
    std::vector<std::string> k{"binHeight", "baseTop", "d43", "steadyWindow", "boundary", "bulking"};
    for (const char* s : {"interval", "tolerance", "heightTolerance", "trendDuration",
                          "minimumIntervals", "duration"})
    {
        k.push_back(std::string("steadyState/") + s);
    }
    for (const char* s : {"columnWidth", "regionWidth", "columnCentre"})
    {
        k.push_back(std::string("transient/") + s);
    }
    for (const char* s : {"binWidth", "surfaceLayer"})
    {
        k.push_back(std::string("crossSlope/") + s);
    }
    return k;
}


namespace
{

//- Is the entry the one word (steadyWindow all, baseTop auto) instead of a value?
bool isWord(const Dictionary& d, const std::string& key, const std::string& word)
{
    const Entry* e = d.findEntry(key);
    return e && e->tokens.size() == 1 && e->tokens[0].text == word;
}

//- baseTop: postProcessDict's (a height, or `auto`: found by the PIV stage), else the DEM's
void readBaseTop(ProfileSettings& s, const CaseTree& tree, const Dictionary* post, const std::string& source)
{
    if (!post)
    {
        if (s.hasGeometry) return;
        throw Error("no dem/chuteGeometry and no system/postProcessDict giving d43 and baseTop")
            .at(tree.display(tree.root()/"system/postProcessDict"));
    }
    if (isWord(*post, "baseTop", "auto"))
    {
        s.baseTopAuto = true;
        if (source == "dem" && !s.hasGeometry)
        {
            throw post->error("baseTop auto is found from PIV fields (-source piv); the DEM source needs"
                              " dem/chuteGeometry or baseTop in metres", "baseTop");
        }
    }
    else if (post->found("baseTop"))
    {
        s.baseTop = post->lookup<double>("baseTop", "m");
    }
    else if (!s.hasGeometry)
    {
        throw post->error("keyword 'baseTop' is needed when there is no dem/chuteGeometry");
    }
}

//- binHeight (at least 0.01 d43) and steadyWindow ((t0 t1) or all)
void readBins(const Dictionary& p, ProfileSettings& s)
{
    s.binHeight = p.lookupOrDefault<double>("binHeight", "m", s.d43);
    if (!(s.binHeight > 0))
    {
        throw p.error("binHeight must be positive", "binHeight");
    }
    if (!(s.binHeight >= 0.01*s.d43))
    {
        // a bin of a hundredth of a grain holds no grain; 1e-12 [m] asked for 1e9 bins
        std::ostringstream msg;
        msg << "binHeight " << s.binHeight << " m is below 0.01 d43 (" << 0.01*s.d43
            << " m): a bin must hold grains (1 d43 is the paper's)";
        throw p.error(msg.str(), "binHeight");
    }
    if (isWord(p, "steadyWindow", "all"))
    {
        s.steadyWindow = ProfileSettings::allFrames();
    }
    else if (p.found("steadyWindow"))
    {
        const auto w = p.lookup<std::vector<double>>("steadyWindow", "s");
        if (w.size() != 2 || !(w[1] > w[0]))
        {
            throw p.error("steadyWindow must be (t0 t1) with t1 > t0, in [s]", "steadyWindow");
        }
        s.steadyWindow = std::make_pair(w[0], w[1]);
    }

}

//- steadyState { }: the criterion of the steady window
void readSteadyState(const Dictionary& p, const std::string& source, ProfileSettings& s)
{
    // each entry within its documented range at its line (docs/dictionaries.md), also when
    // this run does not use it (-transient: steadyState; steady profiles: transient)
    constexpr double longestTime = 1e4;   // s
    const Dictionary steady = p.subOrEmptyDict("steadyState");
    s.steadyState.interval = steady.requireRange("interval",
        steady.lookupOrDefault<double>("interval", "s", 0.25), 0, longestTime, false, "s");
    s.steadyState.tolerance = steady.requireRange("tolerance", steady.lookupOrDefault<double>
    (
        "tolerance", source == "dem" ? ProfileSettings::demTolerance : ProfileSettings::footageTolerance
    ), 0, 100);
    s.steadyState.heightTolerance = steady.requireRange("heightTolerance",
        steady.lookupOrDefault<double>("heightTolerance", 0.10), 0, 100);
    s.steadyState.trendDuration = steady.requireRange("trendDuration",
        steady.lookupOrDefault<double>("trendDuration", "s", 1.0), 0, longestTime, true, "s");
    s.steadyState.minimumIntervals = steady.lookupOrDefault<int>("minimumIntervals", 2);
    steady.requireRange("minimumIntervals", s.steadyState.minimumIntervals, 2, 1000, true);
    s.steadyState.maximumDuration = steady.requireRange("duration",
        steady.lookupOrDefault<double>("duration", "s", 0.0), 0, longestTime, true, "s");

}

//- transient { } (the -transient maps), the depth of field, crossSlope { }
void readTransientAndCrossSlope(const Dictionary& p, ProfileSettings& s)
{
    const Dictionary transient = p.subOrEmptyDict("transient");
    const double widest = 1e4*s.d43;   // a column of ten thousand grains is the whole of any chute
    s.columnWidth = transient.requireRange("columnWidth",
        transient.lookupOrDefault<double>("columnWidth", "m", ProfileSettings::defaultColumnWidth*s.d43), 0, widest,
        false, "m");
    s.regionWidth = transient.requireRange("regionWidth",
        transient.lookupOrDefault<double>("regionWidth", "m", ProfileSettings::defaultRegionWidth*s.d43), 0, widest,
        false, "m");
    if (transient.found("columnCentre"))
    {
        s.columnCentre = transient.requireRange("columnCentre",
            transient.lookup<double>("columnCentre", "m"), -widest, widest, true, "m");
    }

    s.depthOfField = ProfileSettings::defaultDepthOfField*s.d43;

    // the free surface across the chute (DEM truth of a top view): bins and layer depth,
    // each between a tenth of a grain and ten thousand grains
    const Dictionary cross = p.subOrEmptyDict("crossSlope");
    s.crossSlopeBinWidth = cross.requireRange("binWidth",
        cross.lookupOrDefault<double>("binWidth", "m", s.d43), 0.1*s.d43, widest, true, "m");
    s.surfaceLayer = cross.requireRange("surfaceLayer",
        cross.lookupOrDefault<double>("surfaceLayer", "m", ProfileSettings::defaultSurfaceLayer*s.d43), 0.1*s.d43, widest,
        true, "m");

}

} // namespace


ProfileSettings ProfileSettings::read
(
    const CaseTree& tree, const std::string& source, const std::string& view
)
{
    ProfileSettings s;
    s.tree_ = &tree;

    const auto geometry = readIfPresent(tree, "dem/chuteGeometry", 0.0);
    auto post = readIfPresent(tree, "system/postProcessDict", 0.0);
    if (post) post->checkKeywords(keywords());
    if (geometry)
    {
        s.hasGeometry = true;
        s.xLength = geometry->lookup<double>("xLength", "m");
        s.yLow = geometry->lookup<double>("yLow", "m");
        s.yHigh = geometry->lookup<double>("yHigh", "m");
        s.baseTop = geometry->lookup<double>("baseTop", "m");
    }
    // postProcessDict d43, else dem/chuteGeometry, the view's viewInfo, cameraProperties
    s.d43 = ViewGeometry::resolveD43(tree, view, {post ? &*post : nullptr}).first;
    if (!(s.d43 > 0))
    {
        throw Error(std::string("the flow d43 is unknown: ")
                    + (geometry ? "dem/chuteGeometry has no flowD43" : "no dem/chuteGeometry (run demChuteFoam)")
                    + " and no 'd43' in system/postProcessDict or constant/cameraProperties")
            .at(tree.display(tree.root()/"dem/chuteGeometry")).forKeyword("flowD43");
    }
    if (post) post->setD43(s.d43);
    readBaseTop(s, tree, post ? &*post : nullptr, source);

    const Dictionary empty("postProcessDict");
    const Dictionary& p = post ? *post : empty;
    readBins(p, s);
    readSteadyState(p, source, s);
    readTransientAndCrossSlope(p, s);
    if (tree.has("constant/pivCalibration"))
    {
        const auto calibration = readIfPresent(tree, "constant/pivCalibration", s.d43);
        s.pivCalibrationFile = tree.display(tree.root()/"constant/pivCalibration");
        s.temperatureFactor = calibration->lookup<double>("temperatureFactor");
        if (calibration->isDict("setup"))
        {
            s.calibrationSetup = PivSetup::fromDict(calibration->subDict("setup"));
        }
    }
    return s;
}


std::pair<double, double> ProfileSettings::allFrames()
{
    return {-HUGE_VAL, HUGE_VAL};
}


ProfileSettings::Slice ProfileSettings::wholeDomain() const
{
    if (!hasGeometry)
    {
        throw Error("DEM profiles need dem/chuteGeometry (run demChuteFoam first)");
    }
    std::ostringstream d;
    d << "whole width, y from " << yLow << " to " << yHigh << " m";
    return {"dem", yLow, yHigh, d.str()};
}


std::string ProfileSettings::wallOf(const std::string& view) const
{
    const ViewGeometry g = geometry(view);
    if (g.wallY)
    {
        // a coordinate: the nearer wall
        return std::abs(*g.wallY - yLow) <= std::abs(*g.wallY - yHigh) ? "yLow" : "yHigh";
    }
    if (!g.wall.empty()) return g.wall;
    return view == "SV2" ? "yHigh" : "yLow";
}


std::vector<std::string> ProfileSettings::viewNames() const
{
    std::vector<std::string> names;
    if (tree_ && tree_->has("constant/cameraProperties"))
    {
        const Dictionary camera = Dictionary::read
        (
            tree_->display(tree_->root()/"constant/cameraProperties")
        );
        const Dictionary views = camera.subOrEmptyDict("views");
        for (const std::string& name : views.keywords())
        {
            if (views.isDict(name)) names.push_back(name);
        }
    }
    if (names.empty())
    {
        names = {"SV1", "SV2"};
    }
    return names;
}


ProfileSettings::Slice ProfileSettings::viewSlice(const std::string& view) const
{
    wholeDomain();
    const std::string wall = wallOf(view);
    // the depth of field the renderer used for this view (viewInfo), else cameraProperties
    const ViewGeometry g = geometry(view);
    const double depth = g.depthOfField > 0.0 ? g.depthOfField : depthOfField;
    Slice s;
    s.name = "dem" + view;
    if (wall == "yLow")
    {
        s.yMin = yLow;
        s.yMax = yLow + depth;
    }
    else
    {
        s.yMin = yHigh - depth;
        s.yMax = yHigh;
    }
    std::ostringstream d;
    d << "view " << view << ": centres within " << depth << " m of the wall " << wall
      << " (y from " << s.yMin << " to " << s.yMax << " m)";
    s.description = d.str();
    return s;
}


ViewGeometry ProfileSettings::geometry(const std::string& view) const
{
    if (!tree_) throw Error("ProfileSettings: not read from a case");
    // d43 as this stage resolved it (postProcessDict's override included)
    return ViewGeometry::withD43(*tree_, view, d43);
}


double ProfileSettings::pixelSize(const std::string& view) const
{
    return geometry(view).requirePixelSize();
}


double ProfileSettings::frameRate(const std::string& view) const
{
    return geometry(view).requireFrameRate();
}

} // namespace gf
