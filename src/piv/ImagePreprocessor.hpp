/*---------------------------------------------------------------------------*\
Description
    gf::ImagePreprocessor: the optional image filters applied before the
    correlation (pivDict `preprocessing`), in this order:

    Step                 | What                                          | Default
    backgroundSubtraction| subtract a background image (pivFoam: the     | off
                         | per-pixel minimum of `frames` sampled images) |
    intensityCap         | clip at median + n std (Shavit et al. 2007)   | off, n 2
    clahe                | contrast-limited adaptive histogram           | off, tileSize
                         | equalisation (OpenCV), tiles of tileSize px,  | 64 px, clipLimit 2
                         | clipLimit                                     |
    highPass             | subtract a Gaussian blur of std `size` px     | off, 15 px

    Each is written `name yes;` or `name { ... }` (enabled unless
    `enabled no;`). Images are single-channel float in [0, 1].

Usage
    gf::ImagePreprocessor pre = gf::ImagePreprocessor::read(pivDict.subOrEmptyDict("preprocessing"), pixelSize, d43);
    pre.setBackground(minImage);
    cv::Mat out = pre.apply(image);
\*---------------------------------------------------------------------------*/
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace gf
{

class Dictionary;

class ImagePreprocessor
{
public:
    struct Settings
    {
        bool background = false;
        int backgroundFrames = 20;
        bool intensityCap = false;
        double capStd = 2.0;
        bool clahe = false;
        int claheTile = 64;          //!< px
        double claheClipLimit = 2.0;
        bool highPass = false;
        double highPassSize = 15.0;  //!< px (std of the blur)
    };

    ImagePreprocessor() = default;
    explicit ImagePreprocessor(const Settings& s) : settings_(s) {}

    static ImagePreprocessor read(const Dictionary& preprocessing, double pixelSize, double d43);
    //- The keywords of `preprocessing`, as slash paths (Dictionary::checkKeywords)
    static std::vector<std::string> keywords();

    const Settings& settings() const { return settings_; }
    bool any() const
    {
        return settings_.background || settings_.intensityCap || settings_.clahe || settings_.highPass;
    }
    void setBackground(const cv::Mat& background) { background_ = background.clone(); }

    //- CV_32FC1 in, CV_32FC1 out
    cv::Mat apply(const cv::Mat& image) const;

private:
    Settings settings_;
    cv::Mat background_;
};

} // namespace gf
