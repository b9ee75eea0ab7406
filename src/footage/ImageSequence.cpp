/*---------------------------------------------------------------------------*\
Description
    gf::ImageSequence (see ImageSequence.hpp).
\*---------------------------------------------------------------------------*/
#include "footage/ImageSequence.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"
#include "footage/PngCheck.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace gf
{

namespace fs = std::filesystem;

struct ImageSequence::Video
{
    cv::VideoCapture capture;
    long next = 0;           // frame the capture will return next
};

namespace
{

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

//- The last run of digits in a file stem, or -1
long numberIn(const std::string& stem)
{
    long value = -1;
    std::size_t end = stem.size();
    while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
    std::size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
    if (begin < end) value = std::stol(stem.substr(begin, end - begin));
    return value;
}

bool isTiff(const fs::path& p)
{
    const std::string e = lower(p.extension().string());
    return e == ".tif" || e == ".tiff";
}

} // namespace

bool ImageSequence::isVideoFile(const fs::path& p)
{
    static const std::vector<std::string> ext{".avi", ".mp4", ".mov", ".mkv", ".m4v", ".wmv", ".mpg", ".mpeg", ".cine"};
    return std::find(ext.begin(), ext.end(), lower(p.extension().string())) != ext.end();
}

bool ImageSequence::isImageFile(const fs::path& p)
{
    static const std::vector<std::string> ext{".png", ".bmp", ".tif", ".tiff", ".jpg", ".jpeg", ".pgm"};
    return std::find(ext.begin(), ext.end(), lower(p.extension().string())) != ext.end();
}

ImageSequence::ImageSequence() = default;
ImageSequence::~ImageSequence() = default;
ImageSequence::ImageSequence(ImageSequence&&) noexcept = default;
ImageSequence& ImageSequence::operator=(ImageSequence&&) noexcept = default;

ImageSequence ImageSequence::open(const fs::path& source)
{
    ImageSequence seq;
    seq.source_ = source;
    if (!fs::exists(source))
    {
        throw Error("no images: " + source.string() + " does not exist").at(source.string());
    }
    fs::path single;
    if (fs::is_directory(source))
    {
        std::vector<fs::path> images, videos;
        for (const auto& e : fs::directory_iterator(source))
        {
            if (!e.is_regular_file()) continue;
            if (isImageFile(e.path())) images.push_back(e.path());
            else if (isVideoFile(e.path())) videos.push_back(e.path());
        }
        if (images.size() == 1 && isTiff(images[0]) && videos.empty())
        {
            single = images[0];
        }
        else if (images.empty() && videos.size() == 1)
        {
            single = videos[0];
        }
        else if (images.empty())
        {
            throw Error
            (
                "no images (png, bmp, tif, jpg) or single video file in " + source.string()
            ).at(source.string());
        }
        else
        {
            std::vector<std::pair<long, fs::path>> numbered;
            bool allNumbered = true;
            for (const fs::path& p : images)
            {
                const long n = numberIn(p.stem().string());
                allNumbered = allNumbered && n >= 0;
                numbered.emplace_back(n, p);
            }
            std::sort(numbered.begin(), numbered.end(), [allNumbered](const auto& a, const auto& b)
            {
                return allNumbered && a.first != b.first ? a.first < b.first : a.second < b.second;
            });
            for (std::size_t k = 0; k < numbered.size(); ++k)
            {
                seq.files_.push_back(numbered[k].second);
                seq.indices_.push_back(allNumbered ? numbered[k].first : static_cast<long>(k));
            }
            for (std::size_t k = 1; k < seq.indices_.size(); ++k)
            {
                if (seq.indices_[k] == seq.indices_[k - 1])
                {
                    throw Error
                    (
                        "two images carry the number " + std::to_string(seq.indices_[k]) + ": "
                      + seq.files_[k - 1].filename().string() + " and "
                      + seq.files_[k].filename().string()
                    ).at(source.string());
                }
            }
            seq.kind_ = Kind::folder;
            return seq;
        }
    }
    else
    {
        single = source;
    }

    if (isVideoFile(single))
    {
        seq.kind_ = Kind::video;
        seq.files_ = {single};
        seq.video_ = std::make_unique<Video>();
        if (!seq.video_->capture.open(single.string()))
        {
            throw Error("cannot open the video (OpenCV videoio)").at(single.string());
        }
        const long n = static_cast<long>(seq.video_->capture.get(cv::CAP_PROP_FRAME_COUNT));
        if (n <= 0) throw Error("the video reports no frames").at(single.string());
        for (long k = 0; k < n; ++k) seq.indices_.push_back(k);
        return seq;
    }
    if (isTiff(single))
    {
        seq.kind_ = Kind::multiPage;
        seq.files_ = {single};
        const std::size_t n = cv::imcount(single.string(), cv::IMREAD_UNCHANGED);
        if (n == 0) throw Error("cannot read the TIFF (no pages)").at(single.string());
        for (std::size_t k = 0; k < n; ++k) seq.indices_.push_back(static_cast<long>(k));
        return seq;
    }
    throw Error("not an image sequence: unknown file type").at(single.string());
}

void ImageSequence::setDataBits(int bits)
{
    if (bits != 0 && (bits < 8 || bits > 16))
    {
        throw Error("data bits must be in [8, 16], not " + std::to_string(bits)).at(source_.string());
    }
    dataBits_ = bits;
}


std::string ImageSequence::label(std::size_t i) const
{
    if (kind_ == Kind::folder) return files_.at(i).string();
    return files_.at(0).string() + " frame " + std::to_string(indices_.at(i));
}

cv::Mat ImageSequence::toFloat(const cv::Mat& raw, const std::string& what) const
{
    if (raw.empty()) throw Error("cannot read the image (unreadable or truncated)").at(what);
    cv::Mat grey;
    if (raw.channels() == 3) cv::cvtColor(raw, grey, cv::COLOR_BGR2GRAY);
    else if (raw.channels() == 4) cv::cvtColor(raw, grey, cv::COLOR_BGRA2GRAY);
    else grey = raw;
    double scale = 1.0;
    int bits = 8;
    switch (grey.depth())
    {
        case CV_8U: scale = 1.0 / 255.0; bits = 8; break;
        case CV_16U: scale = 1.0 / (dataBits_ > 0 ? double((1 << dataBits_) - 1) : 65535.0); bits = 16; break;
        case CV_32F: scale = 1.0; bits = 32; break;
        default:
            throw Error("unsupported pixel type (8 or 16 bit unsigned, or float)").at(what);
    }
    if (size_.area() == 0)
    {
        size_ = grey.size();
        bits_ = bits;
    }
    else if (grey.size() != size_)
    {
        throw Error
        (
            "image of " + std::to_string(grey.cols) + "x" + std::to_string(grey.rows)
          + " px in a sequence of " + std::to_string(size_.width) + "x"
          + std::to_string(size_.height) + " px images"
        ).at(what);
    }
    // the counts of 16-bit frames only: whether they fit the data bits, or look like 12-bit data
    double lo = 0.0, hi = 0.0;
    if (bits == 16) cv::minMaxLoc(grey, &lo, &hi);
    largest_ = std::max(largest_, hi);
    if (bits == 16 && dataBits_ > 0 && hi > double((1 << dataBits_) - 1))
    {
        throw Error
        (
            "a count of " + std::to_string(long(hi)) + " is above the " + std::to_string(dataBits_)
          + "-bit full scale " + std::to_string((1 << dataBits_) - 1) + " (bitDepth in "
            "constant/cameraProperties: the data bits of this footage)"
        ).at(what);
    }
    cv::Mat out;
    grey.convertTo(out, CV_32F, scale);
    return out;
}

cv::Mat ImageSequence::decode(const fs::path& file)
{
    std::string extension = file.extension().string();
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".png") return cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    // a damaged PNG: one message of ours, not libpng's line on stderr before it
    const std::vector<unsigned char> bytes = readFileBytes(file);
    if (const std::string why = pngDamage(bytes); !why.empty()) throw Error(why).at(file.string());
    return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}


cv::Mat ImageSequence::read(std::size_t i) const
{
    if (i >= size())
    {
        throw Error("frame " + std::to_string(i) + " requested from a sequence of "
                  + std::to_string(size()) + " frames").at(source_.string());
    }
    switch (kind_)
    {
        case Kind::folder:
        {
            const std::string what = files_[i].string();
            if (!fs::exists(files_[i])) throw Error("the image has disappeared").at(what);
            return toFloat(decode(files_[i]), what);
        }
        case Kind::multiPage:
        {
            if (pages_.empty())
            {
                if (!cv::imreadmulti(files_[0].string(), pages_, cv::IMREAD_UNCHANGED))
                {
                    throw Error("cannot read the multi-page TIFF").at(files_[0].string());
                }
            }
            if (i >= pages_.size()) throw Error("missing page " + std::to_string(i)).at(files_[0].string());
            return toFloat(pages_[i], label(i));
        }
        case Kind::video:
        {
            const long want = indices_[i];
            if (video_->next != want)
            {
                video_->capture.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(want));
                video_->next = want;
            }
            cv::Mat frame;
            if (!video_->capture.read(frame)) throw Error("cannot decode the frame").at(label(i));
            ++video_->next;
            return toFloat(frame, label(i));
        }
    }
    return {};
}

namespace
{

struct TimesRow
{
    long index;
    double time;
    int line;
};

bool byIndex(const TimesRow& row, long index) { return row.index < index; }

//- The rows of times.dat ("# index time [s]" then "index time"), sorted by index
std::vector<TimesRow> readTimesFile(const fs::path& file)
{
    std::ifstream in(file);
    std::string line;
    std::vector<TimesRow> rows;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        TimesRow row{0, 0.0, lineNo};
        if (!(s >> row.index >> row.time))
        {
            throw Error("expected 'index time' on this line").at(file.string(), lineNo);
        }
        rows.push_back(row);
    }
    std::sort(rows.begin(), rows.end(), [](const TimesRow& a, const TimesRow& b)
    {
        return a.index != b.index ? a.index < b.index : a.time < b.time;
    });
    return rows;
}

//- The file image `index` of a numbered folder would have: the name of `model` with
//  its last run of digits replaced by the index, zero-padded to the same width
fs::path numberedLike(const fs::path& model, long index)
{
    const std::string stem = model.stem().string();
    std::size_t end = stem.size();
    while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
    std::size_t begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
    std::string digits = std::to_string(index);
    if (digits.size() < end - begin) digits.insert(0, end - begin - digits.size(), '0');
    return model.parent_path()
         / (stem.substr(0, begin) + digits + stem.substr(end) + model.extension().string());
}

//- Every image listed in times.dat must be in the folder: a missing one is an error naming
//  the file (named after its neighbour in the numbering) and its line of times.dat
void requireListedImages
(
    const std::vector<fs::path>& files, const std::vector<long>& indices,
    const std::vector<TimesRow>& rows, const fs::path& timesFile
)
{
    if (files.empty()) return;
    for (const TimesRow& row : rows)
    {
        const auto next = std::lower_bound(indices.begin(), indices.end(), row.index);
        if (next != indices.end() && *next == row.index) continue;
        const std::size_t model = next == indices.end() ? files.size() - 1
                                                        : static_cast<std::size_t>(next - indices.begin());
        throw Error
        (
            "image " + std::to_string(row.index) + " is listed here but "
          + numberedLike(files[model], row.index).string() + " is missing"
        ).at(timesFile.string(), row.line);
    }
}

} // namespace

std::vector<double> ImageSequence::times(double frameRate) const
{
    const fs::path dir = fs::is_directory(source_) ? source_ : source_.parent_path();
    const fs::path file = dir / "times.dat";
    std::vector<double> t(size(), 0.0);
    if (fs::exists(file))
    {
        const std::vector<TimesRow> rows = readTimesFile(file);
        if (kind_ == Kind::folder) requireListedImages(files_, indices_, rows, file);
        for (std::size_t i = 0; i < size(); ++i)
        {
            const auto it = std::lower_bound(rows.begin(), rows.end(), indices_[i], byIndex);
            if (it == rows.end() || it->index != indices_[i])
            {
                throw Error("no time for image " + std::to_string(indices_[i])).at(file.string());
            }
            t[i] = it->time;
        }
        return t;
    }
    if (frameRate > 0.0)
    {
        for (std::size_t i = 0; i < size(); ++i) t[i] = indices_[i] / frameRate;
        return t;
    }
    return {};
}

} // namespace gf
