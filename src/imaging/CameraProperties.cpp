#include "imaging/CameraProperties.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseTree/ViewGeometry.hpp"

#include <algorithm>

namespace gf
{

namespace
{

constexpr double paperPixelSize = 4e-5;     // m/px, paper section 2.3 (0.04 mm/pixel)
constexpr double paperDepthOfField = 2.0;   // d43, paper section 2.4
constexpr double defaultSurfaceMargin = 4.0;  // d43 of head room for saltating grains

//- A view key from the view's own dictionary, else the top level
const Dictionary& owner(const Dictionary& view, const Dictionary& top, const std::string& key)
{
    return view.found(key) ? view : top;
}

} // namespace


std::vector<std::string> CameraProperties::keywords()
{
    // a view's own keys (also those the analysis stages read: gf::ViewGeometry), the top
    // level's (the lens of calibrateCamera not looked into), render's
    std::vector<std::string> k{"pixelSize", "depthOfField", "origin", "resolution", "surfaceMargin",
        "frameRate", "d43", "imageFormat", "truth", "lens", "bitDepth"};
    for (const char* v : {"wall", "pixelSize", "depthOfField", "origin", "resolution", "surfaceMargin",
                          "frameRate", "d43", "footage", "bitDepth"})
    {
        k.push_back(std::string("views/*/") + v);
    }
    for (const std::string& r : RenderOptions::keywords()) k.push_back("render/" + r);
    // the chessboard calibrateCamera reads when not given on its command line
    for (const char* b : {"corners", "pitch", "images"}) k.push_back(std::string("board/") + b);
    return k;
}


CameraProperties CameraProperties::read(const std::filesystem::path& path, const ChuteWalls& walls)
{
    CameraProperties cam;
    cam.file_ = path.string();
    Dictionary dict = std::filesystem::exists(path)
                    ? Dictionary::read(path.string())
                    : Dictionary::parse("", path.string());
    dict.setD43(walls.flowD43);

    // each entry within its documented range at its line (docs/dictionaries.md)
    using namespace viewRange;
    cam.frameRate_ = dict.lookupOrDefault<double>("frameRate", "Hz", 0.0);   // 0: every DEM frame
    if (dict.found("frameRate")) dict.requireRange("frameRate", cam.frameRate_, 0, fastestCamera, false, "Hz");
    cam.imageFormat_ = dict.lookupChoiceOrDefault("imageFormat", {"png16", "png8", "tiff16"}, "png8");
    cam.truth_ = dict.lookupOrDefault<bool>("truth", false);

    dict.checkKeywords(keywords());
    const Dictionary render = dict.subOrEmptyDict("render");
    cam.render_ = RenderOptions::read(render, walls.flowD43);

    std::vector<std::pair<std::string, Dictionary>> viewDicts;
    if (dict.found("views"))
    {
        const Dictionary& views = dict.subDict("views");
        cam.viewsLine_ = views.line();
        for (const Entry& e : views.entries())
        {
            if (!e.isDict())
            {
                throw views.error("entry '" + e.keyword + "' of views is not a dictionary "
                                  "(expected e.g. SV1 { wall yLow; })", e.keyword);
            }
            viewDicts.emplace_back(e.keyword, *e.dict);
        }
        if (viewDicts.empty())
        {
            throw dict.error("views is empty", "views");
        }
    }
    else
    {
        viewDicts.emplace_back("SV1", Dictionary::parse("wall yLow;", cam.file_));
        viewDicts.emplace_back("SV2", Dictionary::parse("wall yHigh;", cam.file_));
    }

    for (auto& [name, view] : viewDicts)
    {
        view.setD43(walls.flowD43);
        ViewSpec spec;
        CameraView& v = spec.view;
        v.name = name;
        v.d43 = walls.flowD43;
        v.wall = view.lookupChoice("wall", {"yHigh", "yLow"}) == "yLow"
               ? CameraView::Wall::yLow : CameraView::Wall::yHigh;
        v.wallY = v.wall == CameraView::Wall::yLow ? walls.yLow : walls.yHigh;
        const Dictionary& pixelDict = owner(view, dict, "pixelSize");
        v.pixelSize = pixelDict.requireRange("pixelSize",
            pixelDict.lookupOrDefault<double>("pixelSize", "m", paperPixelSize), smallestPixel, largestLength,
            true, "m");
        const Dictionary& depthDict = owner(view, dict, "depthOfField");
        v.depthOfField = depthDict.requireRange("depthOfField",
            depthDict.lookupOrDefault<double>("depthOfField", "m", paperDepthOfField*walls.flowD43), 0,
            largestLength, false, "m");
        const Dictionary& marginDict = owner(view, dict, "surfaceMargin");
        spec.surfaceMargin = marginDict.requireRange("surfaceMargin",
            marginDict.lookupOrDefault<double>("surfaceMargin", "m", defaultSurfaceMargin*walls.flowD43), 0,
            largestLength, true, "m");
        const Dictionary& originDict = owner(view, dict, "origin");
        if (originDict.found("origin"))
        {
            const auto o = originDict.lookup<std::vector<double>>("origin", "m");
            if (o.size() != 2)
            {
                throw originDict.error("origin must be (x0 z0) with a length unit", "origin");
            }
            v.x0 = originDict.requireRange("origin", o[0], -farthest, farthest, true, "m");
            v.z0 = originDict.requireRange("origin", o[1], -farthest, farthest, true, "m");
            spec.hasOrigin = true;
        }
        const Dictionary& resolutionDict = owner(view, dict, "resolution");
        if (resolutionDict.found("resolution"))
        {
            const auto r = resolutionDict.lookup<std::vector<int>>("resolution");
            if (r.size() != 2)
            {
                throw resolutionDict.error("resolution must be (nx nz), both >= 1", "resolution");
            }
            for (int pixels : r) resolutionDict.requireRange("resolution", pixels, 1, largestImage, true, "px");
            v.nx = r[0];
            v.nz = r[1];
            spec.hasResolution = true;
        }
        cam.views_.push_back(spec);
    }
    return cam;
}


std::vector<CameraProperties::ViewSpec> CameraProperties::select
(
    const std::vector<std::string>& names
) const
{
    if (names.empty())
    {
        return views_;
    }
    std::vector<ViewSpec> chosen;
    for (const std::string& name : names)
    {
        auto it = std::find_if(views_.begin(), views_.end(),
                               [&name](const ViewSpec& s) { return s.view.name == name; });
        if (it == views_.end())
        {
            std::vector<std::string> valid;
            for (const ViewSpec& s : views_) valid.push_back(s.view.name);
            std::sort(valid.begin(), valid.end());
            std::string list;
            for (const std::string& v : valid) list += (list.empty() ? "" : " ") + v;
            throw Error("view '" + name + "' is not defined in views (valid: " + list + ")")
                .at(file_, viewsLine_).forKeyword("views");
        }
        chosen.push_back(*it);
    }
    return chosen;
}

} // namespace gf
