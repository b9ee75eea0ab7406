/*---------------------------------------------------------------------------*\
Description
    gf::ImagePreprocessor (see ImagePreprocessor.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/ImagePreprocessor.hpp"

#include "caseDict/Dictionary.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace gf
{

namespace
{

// the documented ranges' bounds (docs/dictionaries.md, pivDict preprocessing): beyond any
// image sequence, image or contrast factor
constexpr int mostImages = 1000000;
constexpr double largestWindow = 1e5;   // px
constexpr double largestFactor = 1000.0;

//- `name yes;` / `name { enabled yes; ... }` / absent
bool enabledStep(const Dictionary& d, const std::string& name, Dictionary& sub)
{
    if (!d.found(name)) return false;
    if (d.isDict(name))
    {
        sub = d.subDict(name);
        return sub.lookupOrDefault<bool>("enabled", true);
    }
    return d.lookup<bool>(name);
}

//- A length given in [px], [m]-like units or [d43], in pixels
double pixels(const Dictionary& d, const std::string& key, double pixelSize, double d43, double deflt)
{
    if (!d.found(key)) return deflt;
    const Quantity q = d.lookupQuantity(key);
    if (!q.hasUnit) return q.value;
    if (q.unit.dimension == Unit::parse("px").dimension) return q.in("px");
    return q.in("m", d43) / pixelSize;
}

} // namespace

std::vector<std::string> ImagePreprocessor::keywords()
{
    return {
        "backgroundSubtraction/enabled", "backgroundSubtraction/frames",
        "intensityCap/enabled", "intensityCap/n",
        "clahe/enabled", "clahe/tileSize", "clahe/clipLimit",
        "highPass/enabled", "highPass/size"};
}

ImagePreprocessor ImagePreprocessor::read(const Dictionary& pre, double pixelSize, double d43)
{
    Settings s;
    Dictionary sub;
    if (enabledStep(pre, "backgroundSubtraction", sub))
    {
        s.background = true;
        s.backgroundFrames = sub.lookupOrDefault<int>("frames", 20);
        sub.requireRange("frames", s.backgroundFrames, 1, mostImages, true);
    }
    sub = Dictionary();
    if (enabledStep(pre, "intensityCap", sub))
    {
        s.intensityCap = true;
        s.capStd = sub.requireRange("n", sub.lookupOrDefault<double>("n", 2.0), 0, largestFactor);
    }
    sub = Dictionary();
    if (enabledStep(pre, "clahe", sub))
    {
        s.clahe = true;
        s.claheTile = static_cast<int>(std::lround(pixels(sub, "tileSize", pixelSize, d43, 64.0)));
        s.claheClipLimit = sub.requireRange("clipLimit", sub.lookupOrDefault<double>("clipLimit", 2.0), 0,
                                            largestFactor);
        sub.requireRange("tileSize", s.claheTile, 8, largestWindow, true, "px");   // OpenCV's tiles from 8 px
    }
    sub = Dictionary();
    if (enabledStep(pre, "highPass", sub))
    {
        s.highPass = true;
        s.highPassSize = pixels(sub, "size", pixelSize, d43, 15.0);
        sub.requireRange("size", s.highPassSize, 0, largestWindow, false, "px");
    }
    return ImagePreprocessor(s);
}

cv::Mat ImagePreprocessor::apply(const cv::Mat& image) const
{
    cv::Mat img = image.clone();
    if (settings_.background && !background_.empty())
    {
        img = cv::max(img - background_, 0.0);
    }
    if (settings_.intensityCap)
    {
        std::vector<float> values(img.begin<float>(), img.end<float>());
        auto mid = values.begin() + values.size() / 2;
        std::nth_element(values.begin(), mid, values.end());
        cv::Scalar mean, stddev;
        cv::meanStdDev(img, mean, stddev);
        const double cap = *mid + settings_.capStd * stddev[0];
        img = cv::min(img, cap);
    }
    if (settings_.clahe)
    {
        double lo, hi;
        cv::minMaxLoc(img, &lo, &hi);
        const double range = hi > lo ? hi - lo : 1.0;
        cv::Mat u16;
        img.convertTo(u16, CV_16U, 65535.0 / range, -lo * 65535.0 / range);
        const int tx = std::max(1, img.cols / settings_.claheTile);
        const int ty = std::max(1, img.rows / settings_.claheTile);
        cv::Ptr<cv::CLAHE> clahe = cv::createCLAHE(settings_.claheClipLimit, cv::Size(tx, ty));
        cv::Mat out;
        clahe->apply(u16, out);
        out.convertTo(img, CV_32F, 1.0 / 65535.0);
    }
    if (settings_.highPass)
    {
        cv::Mat blur;
        cv::GaussianBlur(img, blur, cv::Size(0, 0), settings_.highPassSize);
        img = img - blur;
    }
    return img;
}

} // namespace gf
