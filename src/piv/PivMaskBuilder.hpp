/*---------------------------------------------------------------------------*\
Description
    gf::PivMaskBuilder: which pixels get no vectors (pivDict `mask`).

    Property       | Description                                      | Default
    static         | image file (case-relative): black (0) = excluded | none
    dynamic        | { threshold t; kernel k [px|d43]; } per frame:   | off
                   | a pixel is excluded where the local mean         |
                   | intensity (box of k) is below t (0..1 of full    |
                   | scale): empty space above the free surface, dark |
                   | wall or base. Both images of a pair are combined |
    maskedFraction | windows more masked than this get no vector      | 0.5

Usage
    gf::PivMaskBuilder masks = gf::PivMaskBuilder::read(pivDict.subOrEmptyDict("mask"), caseDir, ps, d43);
    gf::PivMask m = masks.build(imageA, imageB);   // empty when no mask is set
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/PivImage.hpp"

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace gf
{

class Dictionary;

class PivMaskBuilder
{
public:
    struct Settings
    {
        std::filesystem::path staticFile;
        bool dynamic = false;
        double threshold = 0.05;
        double kernel = 15.0;      //!< px
    };

    PivMaskBuilder() = default;
    explicit PivMaskBuilder(const Settings& s);

    static PivMaskBuilder read
    (
        const Dictionary& mask, const std::filesystem::path& caseDir, double pixelSize, double d43
    );
    //- The keywords of `mask` read here, as slash paths (Dictionary::checkKeywords)
    static std::vector<std::string> keywords();

    bool any() const { return !staticMask_.empty() || settings_.dynamic; }
    const Settings& settings() const { return settings_; }

    //- Images CV_32FC1 in [0, 1]; an empty mask when nothing is masked
    PivMask build(const cv::Mat& a, const cv::Mat& b) const;

private:
    Settings settings_;
    cv::Mat staticMask_;   // CV_8U, nonzero = excluded
};

} // namespace gf
