/*---------------------------------------------------------------------------*\
Description
    gf::ImageSequence: the frames of one camera view, from
      - a folder of single images (PNG, BMP, JPEG, 8/16-bit TIFF), sorted by
        the number in the file name (img_000012.png -> index 12), or
      - one multi-page TIFF, or
      - one video file (AVI, MP4, MOV, MKV, ... through cv::VideoCapture),
    read as single-channel float images scaled to [0, 1] (8 bit / 255,
    16 bit / 65535; colour is converted to grey). Every error (unreadable or
    truncated file, a frame of another size, a missing frame) is a gf::Error
    naming the file.

    times(): from `times.dat` beside the images (`# index time [s]` then one
    line per image), else index / frameRate when a frame rate is given. An
    image listed in times.dat whose file is missing from the folder is an
    error naming the file and the line of times.dat (img_000000 and
    img_000002 would otherwise be paired as consecutive images).

Usage
    gf::ImageSequence seq = gf::ImageSequence::open(tree.images("SV1"));
    for (std::size_t i = 0; i < seq.size(); ++i) { cv::Mat m = seq.read(i); ... }
    long index = seq.index(i);        // number in the file name (or frame number)
    std::string what = seq.label(i);  // for messages: "images/SV1/img_000012.png"
\*---------------------------------------------------------------------------*/
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace gf
{

class ImageSequence
{
public:
    enum class Kind { folder, multiPage, video };

    //- A folder of images (or a folder holding one video / multi-page TIFF),
    //  or a video / multi-page TIFF file
    static ImageSequence open(const std::filesystem::path& source);

    ImageSequence();
    ~ImageSequence();
    ImageSequence(ImageSequence&&) noexcept;
    ImageSequence& operator=(ImageSequence&&) noexcept;

    Kind kind() const { return kind_; }
    std::size_t size() const { return indices_.size(); }
    long index(std::size_t i) const { return indices_.at(i); }
    std::string label(std::size_t i) const;
    const std::filesystem::path& source() const { return source_; }

    //- Frame i as CV_32FC1 in [0, 1]; all frames must have the size of frame 0
    cv::Mat read(std::size_t i) const;
    //- Bits per sample of the source (8 or 16), known after the first read
    int bits() const { return bits_; }
    //- Footage whose 16-bit containers hold fewer bits of data (12 for most high-speed
    //  cameras): counts are scaled by 1/(2^bits − 1), and a count above that is an error
    //  naming the file. 0: the container's full scale
    void setDataBits(int bits);
    int dataBits() const { return dataBits_; }
    //- The largest count of the 16-bit frames read so far (0 for 8-bit and float sources)
    double largestCount() const { return largest_; }

    //- Time of each frame [s]: times.dat when present, else index/frameRate;
    //  empty when neither is available
    std::vector<double> times(double frameRate = 0.0) const;

    static bool isVideoFile(const std::filesystem::path& p);
    static bool isImageFile(const std::filesystem::path& p);

private:
    struct Video;

    cv::Mat toFloat(const cv::Mat& raw, const std::string& what) const;
    //- One image file, a PNG checked first (gf::pngDamage)
    static cv::Mat decode(const std::filesystem::path& file);

    Kind kind_ = Kind::folder;
    std::filesystem::path source_;
    std::vector<std::filesystem::path> files_;
    std::vector<long> indices_;
    mutable std::vector<cv::Mat> pages_;          // multi-page TIFF, loaded on first use
    mutable std::unique_ptr<Video> video_;
    mutable int bits_ = 0;
    mutable cv::Size size_;
    int dataBits_ = 0;
    mutable double largest_ = 0.0;
};

} // namespace gf
