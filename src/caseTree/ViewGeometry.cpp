#include "caseTree/ViewGeometry.hpp"

#include "caseDict/Error.hpp"

#include <cmath>

namespace gf
{

using namespace viewRange;

namespace
{

ViewGeometry::Where where(const Entry& e)
{
    return {e.file, e.line};
}

} // namespace


//- The dictionaries of a view in precedence order: viewInfo, cameraProperties
//  views/<view>, cameraProperties (each only when present)
struct ViewGeometry::Sources
{
    std::optional<Dictionary> viewInfo, camera, cameraView;
    std::string viewInfoFile, cameraFile;

    Sources(const CaseTree& tree, const std::string& view)
    {
        cameraFile = tree.display(tree.constant() / "cameraProperties");
        if (!view.empty())
        {
            viewInfoFile = tree.display(tree.images(view) / "viewInfo");
            if (tree.has(std::filesystem::path("images") / view / "viewInfo"))
            {
                viewInfo = Dictionary::read(viewInfoFile);
            }
        }
        if (tree.has("constant/cameraProperties"))
        {
            camera = Dictionary::read(cameraFile);
            const Dictionary views = camera->subOrEmptyDict("views");
            if (!view.empty() && views.isDict(view)) cameraView = views.subDict(view);
        }
    }

    std::vector<const Dictionary*> inOrder() const
    {
        std::vector<const Dictionary*> out;
        for (const auto* d : {&viewInfo, &cameraView, &camera})
        {
            if (*d) out.push_back(&**d);
        }
        return out;
    }

    void setD43(double d43)
    {
        if (!(d43 > 0.0)) return;
        for (auto* d : {&viewInfo, &cameraView, &camera})
        {
            if (*d) (*d)->setD43(d43);
        }
    }

    //- The first dictionary holding a value entry `key` (sub-dictionaries are
    //  not values: viewInfo never holds one, cameraProperties' `views` is one)
    const Dictionary* owner(const std::string& key) const
    {
        for (const Dictionary* d : inOrder())
        {
            const Entry* e = d->findEntry(key);
            if (e && !e->isDict()) return d;
        }
        return nullptr;
    }
};


namespace
{

//- A length or rate from the first owner, within (lo, hi] (closedLow: [lo, hi]) at its line,
//  with where it came from
bool lookupFirst
(
    const ViewGeometry::Sources& sources, const std::string& key, const std::string& units,
    double lo, double hi, bool closedLow, double& value, ViewGeometry::Where& from
)
{
    const Dictionary* d = sources.owner(key);
    if (!d) return false;
    value = d->requireRange(key, d->lookup<double>(key, units), lo, hi, closedLow, units);
    from = where(*d->findEntry(key));
    return true;
}

} // namespace


namespace
{

//- The flow d43 by its precedence; `sources` (the view's viewInfo and cameraProperties) read
//  only when the stage and dem/chuteGeometry do not give it, and kept for the caller
std::pair<double, ValueSource> d43Of
(
    const CaseTree& tree,
    const std::string& view,
    const std::vector<const Dictionary*>& d43Overrides,
    std::optional<ViewGeometry::Sources>& sources
)
{
    for (const Dictionary* d : d43Overrides)
    {
        if (d && d->found("d43"))
        {
            return {d->requireRange("d43", d->lookup<double>("d43", "m"), 0, largestLength, false, "m"),
                    where(*d->findEntry("d43"))};
        }
    }
    if (tree.has("dem/chuteGeometry"))
    {
        const Dictionary geometry = tree.readDict("dem/chuteGeometry");
        if (const Entry* e = geometry.findEntry("flowD43"))
        {
            const double d43 = geometry.lookup<double>("flowD43", "m");
            if (!(d43 > 0.0) || !std::isfinite(d43))
            {
                throw geometry.error("flowD43 must be > 0 (rerun demChuteFoam)", "flowD43");
            }
            return {d43, where(*e)};
        }
    }
    if (!sources) sources.emplace(tree, view);
    if (sources->viewInfo && sources->viewInfo->found("flowD43"))
    {
        return {sources->viewInfo->lookup<double>("flowD43", "m"),
                where(*sources->viewInfo->findEntry("flowD43"))};
    }
    for (const auto* d : {&sources->cameraView, &sources->camera})
    {
        if (*d && (*d)->found("d43"))
        {
            return {(*d)->requireRange("d43", (*d)->lookup<double>("d43", "m"), 0, largestLength, false, "m"),
                    where(*(*d)->findEntry("d43"))};
        }
    }
    return {0.0, {}};
}

} // namespace


std::pair<double, ViewGeometry::Where> ViewGeometry::resolveD43
(
    const CaseTree& tree,
    const std::string& view,
    const std::vector<const Dictionary*>& d43Overrides
)
{
    std::optional<ViewGeometry::Sources> sources;
    return d43Of(tree, view, d43Overrides, sources);
}


ViewGeometry ViewGeometry::resolve
(
    const CaseTree& tree,
    const std::string& view,
    const std::vector<const Dictionary*>& d43Overrides
)
{
    std::optional<ViewGeometry::Sources> sources;
    const auto [d43, from] = d43Of(tree, view, d43Overrides, sources);
    if (!sources) sources.emplace(tree, view);
    return fromSources(view, *sources, d43, from);
}


ViewGeometry ViewGeometry::withD43
(
    const CaseTree& tree, const std::string& view, double d43, const Where& d43From
)
{
    return fromSources(view, ViewGeometry::Sources(tree, view), d43, d43From);
}


ViewGeometry ViewGeometry::fromSources
(
    const std::string& view, ViewGeometry::Sources sources, double d43, const Where& d43From
)
{
    ViewGeometry g;
    g.view = view;
    g.d43 = d43;
    g.d43From = d43From;

    sources.setD43(g.d43);
    g.viewInfoFile_ = sources.viewInfoFile;
    g.cameraFile_ = sources.cameraFile;

    // the documented ranges (docs/dictionaries.md, constant/cameraProperties)
    lookupFirst(sources, "pixelSize", "m", smallestPixel, largestLength, true, g.pixelSize, g.pixelSizeFrom);
    lookupFirst(sources, "frameRate", "Hz", 0, fastestCamera, false, g.frameRate, g.frameRateFrom);
    // the data bits of 16-bit footage (12-bit cameras): an integer, 0 = the container's
    double bits = 0.0;
    if (lookupFirst(sources, "bitDepth", "", 8, 16, true, bits, g.bitDepthFrom))
    {
        if (bits != std::round(bits))
        {
            throw Error("bitDepth " + std::to_string(bits) + " is not an integer number of bits")
                .at(g.bitDepthFrom.file, g.bitDepthFrom.line).forKeyword("bitDepth");
        }
        g.bitDepth = int(bits);
    }
    lookupFirst(sources, "depthOfField", "m", 0, largestLength, false, g.depthOfField, g.depthOfFieldFrom);

    if (const Dictionary* d = sources.owner("origin"))
    {
        const auto o = d->lookup<std::vector<double>>("origin", "m");
        if (o.size() != 2)
        {
            throw d->error("origin must be (x0 z0) with a length unit", "origin");
        }
        g.hasOrigin = true;
        g.x0 = d->requireRange("origin", o[0], -farthest, farthest, true, "m");
        g.z0 = d->requireRange("origin", o[1], -farthest, farthest, true, "m");
    }

    if (const Dictionary* d = sources.owner("wall"))
    {
        const Entry& e = *d->findEntry("wall");
        g.wallFrom = where(e);
        if (e.tokens.empty())
        {
            throw Error("wall of view " + view + " is empty: give yLow, yHigh or a y coordinate")
                .at(e.file, e.line).forKeyword("wall");
        }
        const Token& first = e.tokens.front();
        if (first.text == "yLow" || first.text == "yHigh")
        {
            g.wall = first.text;
        }
        else if (first.kind == Token::Kind::number)
        {
            // a coordinate (a bare number is taken as metres)
            g.wall = "y";
            g.wallY = d->requireRange("wall", e.tokens.size() > 1 ? d->lookup<double>("wall", "m")
                                                                 : first.number(), -farthest, farthest, true, "m");
        }
        else
        {
            throw Error("wall of view " + view + " must be yLow or yHigh, found '" + first.text + "'")
                .at(e.file, e.line).forKeyword("wall");
        }
    }

    if (g.d43From.given() && !(g.d43 > 0.0))
    {
        throw Error("the flow d43 must be > 0").at(g.d43From.file, g.d43From.line).forKeyword("d43");
    }
    return g;
}


std::string ValueSource::text() const
{
    return line > 0 ? file + ":" + std::to_string(line) : file;
}


std::string ViewGeometry::searchedFiles() const
{
    return viewInfoFile_ + ", " + cameraFile_ + " (views/" + view + " or the top level)";
}


double ViewGeometry::requirePixelSize() const
{
    if (!(pixelSize > 0.0))
    {
        throw Error
        (
            "no pixel size for view " + view + ": give 'pixelSize' in " + searchedFiles()
          + " (or run calibrateCamera)"
        ).at(cameraFile_).forKeyword("pixelSize");
    }
    return pixelSize;
}


double ViewGeometry::requireFrameRate() const
{
    if (!(frameRate > 0.0))
    {
        throw Error
        (
            "no frame rate for view " + view + ": give 'frameRate' in " + searchedFiles()
        ).at(cameraFile_).forKeyword("frameRate");
    }
    return frameRate;
}


double ViewGeometry::requireD43() const
{
    if (!(d43 > 0.0))
    {
        throw Error
        (
            "the flow d43 of view " + view + " is unknown: no dem/chuteGeometry (run demChuteFoam), "
            "no flowD43 in " + viewInfoFile_ + " and no 'd43' in " + cameraFile_
          + " or the stage's dictionary"
        ).at(cameraFile_).forKeyword("d43");
    }
    return d43;
}


double ViewGeometry::velocityScale() const
{
    return requirePixelSize()*requireFrameRate();
}

} // namespace gf
