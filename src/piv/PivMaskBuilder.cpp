/*---------------------------------------------------------------------------*\
Description
    gf::PivMaskBuilder (see PivMaskBuilder.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/PivMaskBuilder.hpp"

#include "caseDict/Dictionary.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace gf
{

namespace
{

constexpr double largestKernel = 1e5;   // px, larger than any image

} // namespace

PivMaskBuilder::PivMaskBuilder(const Settings& s)
:
    settings_(s)
{
    if (!s.staticFile.empty())
    {
        const cv::Mat m = cv::imread(s.staticFile.string(), cv::IMREAD_GRAYSCALE);
        if (m.empty())
        {
            throw Error("cannot read the static mask image").at(s.staticFile.string());
        }
        staticMask_ = (m == 0);
    }
}

std::vector<std::string> PivMaskBuilder::keywords()
{
    return {"static", "dynamic/enabled", "dynamic/threshold", "dynamic/kernel"};
}

PivMaskBuilder PivMaskBuilder::read
(
    const Dictionary& mask, const std::filesystem::path& caseDir, double pixelSize, double d43
)
{
    Settings s;
    if (mask.found("static"))
    {
        s.staticFile = caseDir / mask.lookup<std::string>("static");
    }
    if (mask.found("dynamic"))
    {
        const Dictionary& dyn = mask.subDict("dynamic");
        s.dynamic = dyn.lookupOrDefault<bool>("enabled", true);
        s.threshold = dyn.requireRange("threshold", dyn.lookup<double>("threshold"), 0, 1, true);
        if (dyn.found("kernel"))
        {
            const Quantity q = dyn.lookupQuantity("kernel");
            s.kernel = (!q.hasUnit || q.unit.dimension == Unit::parse("px").dimension)
                ? (q.hasUnit ? q.in("px") : q.value)
                : q.in("m", d43) / pixelSize;
        }
        dyn.requireRange("kernel", s.kernel, 1, largestKernel, true, "px");
    }
    return PivMaskBuilder(s);
}

PivMask PivMaskBuilder::build(const cv::Mat& a, const cv::Mat& b) const
{
    if (!any()) return {};
    cv::Mat excluded(a.size(), CV_8U, cv::Scalar(0));
    if (!staticMask_.empty())
    {
        if (staticMask_.size() != a.size())
        {
            throw Error
            (
                "the static mask is " + std::to_string(staticMask_.cols) + "x"
              + std::to_string(staticMask_.rows) + " px but the images are "
              + std::to_string(a.cols) + "x" + std::to_string(a.rows) + " px"
            ).at(settings_.staticFile.string());
        }
        excluded |= staticMask_;
    }
    if (settings_.dynamic)
    {
        const int k = std::max(1, static_cast<int>(std::lround(settings_.kernel)));
        for (const cv::Mat* img : {&a, &b})
        {
            cv::Mat local;
            cv::boxFilter(*img, local, CV_32F, cv::Size(k, k), cv::Point(-1, -1), true, cv::BORDER_REFLECT);
            excluded |= (local < settings_.threshold);
        }
    }
    PivMask m(static_cast<std::size_t>(a.rows) * a.cols);
    for (int y = 0; y < a.rows; ++y)
    {
        const std::uint8_t* row = excluded.ptr<std::uint8_t>(y);
        for (int x = 0; x < a.cols; ++x) m[static_cast<std::size_t>(y) * a.cols + x] = row[x] ? 1 : 0;
    }
    return m;
}

} // namespace gf
