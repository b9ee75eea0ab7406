/*---------------------------------------------------------------------------*\
Description
    gf::sideViewRun output files (see SideViewOutput.hpp).
\*---------------------------------------------------------------------------*/
#include "imaging/SideViewOutput.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/Format.hpp"
#include "caseTree/VtkWriter.hpp"

#include <opencv2/imgcodecs.hpp>

#include <set>

#include <cstdio>
#include <limits>
#include <sstream>

namespace gf
{
namespace sideViewRun
{

std::string imageName(long index, const std::string& extension)
{
    char name[40];
    std::snprintf(name, sizeof(name), "img_%06ld%s", index, extension.c_str());
    return name;
}

std::string truthName(long index)
{
    char name[40];
    std::snprintf(name, sizeof(name), "%06ld.vti", index);
    return name;
}

void writeImage(const cv::Mat& image, const fs::path& path)
{
    const std::vector<int> pngParams{cv::IMWRITE_PNG_COMPRESSION, 1};
    bool ok = false;
    try
    {
        ok = path.extension() == ".png" ? cv::imwrite(path.string(), image, pngParams)
                                        : cv::imwrite(path.string(), image);
    }
    catch (const cv::Exception& e)
    {
        throw Error(std::string("OpenCV could not write the image: ") + e.what())
            .at(path.string());
    }
    if (!ok)
    {
        throw Error("OpenCV could not write the image").at(path.string());
    }
}

void writeTruth(const SideViewImage& image, const CameraView& view, const fs::path& path)
{
    const int nx = view.nx, nz = view.nz;
    const std::size_t n = static_cast<std::size_t>(nx)*nz;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> vx(n), vz(n), u(n), w(n), id(n);
    const double toPxPerFrame = view.frameRate > 0.0 ? 1.0/(view.pixelSize*view.frameRate) : 0.0;
    for (int j = 0; j < nz; ++j)
    {
        const int row = nz - 1 - j;   // VTK index j = 0 is the lowest z
        for (int c = 0; c < nx; ++c)
        {
            const std::size_t src = static_cast<std::size_t>(row)*nx + c;
            const std::size_t dst = static_cast<std::size_t>(j)*nx + c;
            vx[dst] = image.truthVx[src];
            vz[dst] = image.truthVz[src];
            id[dst] = image.truthId[src];
            u[dst] = toPxPerFrame > 0.0 ? static_cast<float>(vx[dst]*toPxPerFrame) : nan;
            w[dst] = toPxPerFrame > 0.0 ? static_cast<float>(vz[dst]*toPxPerFrame) : nan;
        }
    }
    VtiImage vti(nx, nz, {view.x0, view.z0}, {view.pixelSize, view.pixelSize});
    vti.addField("u", u);
    vti.addField("w", w);
    vti.addVectorField("U", vx, vz);
    vti.addField("id", id);
    vti.write(path);
}

std::string timesTable(const std::string& viewName, double frameRate, const std::vector<double>& imageTimes)
{
    // DatTable's 8 digits would cost 1e-4 of the frame interval at t ~ 10 s; the same
    // format with 15 digits keeps PIV's dt exact
    std::ostringstream table;
    table.precision(15);
    table << "# renderSideViews: view " << viewName << ", " << imageTimes.size()
          << " images at " << formatNumber(frameRate) << " Hz\n# index time [s]\n";
    for (std::size_t image = 0; image < imageTimes.size(); ++image)
    {
        table << image << " " << imageTimes[image] << "\n";
    }
    return table.str();
}

EarlierOutputs earlierViews(const fs::path& caseRoot, const std::vector<std::string>& views)
{
    std::set<std::string> names(views.begin(), views.end());
    for (std::string& n : EarlierOutputs::namesHeldIn(caseRoot, "renderSideViews", "images")) names.insert(n);
    std::vector<fs::path> outputs;
    for (const std::string& n : names) outputs.push_back(fs::path("images")/n);
    return EarlierOutputs(caseRoot, "renderSideViews", outputs);
}

std::size_t recoverInterruptedCommit(const fs::path& caseRoot, const std::vector<std::string>& views)
{
    EarlierOutputs earlier = earlierViews(caseRoot, views);
    const std::size_t back = earlier.finishInterrupted();
    return back + (earlier.held() ? earlier.restore() : 0);
}

void commitFolders(const fs::path& caseRoot, const std::vector<fs::path>& staging,
                   const std::vector<std::string>& views)
{
    EarlierOutputs earlier = earlierViews(caseRoot, views);
    earlier.setAside();
    try
    {
        for (std::size_t v = 0; v < views.size(); ++v)
        {
            const fs::path target = caseRoot/"images"/views[v];
            std::error_code ec;
            fs::rename(staging[v], target, ec);
            if (ec)
            {
                throw Error("cannot move the rendered images into place: " + ec.message()).at(target.string());
            }
        }
    }
    catch (...)
    {
        earlier.restore();
        throw;
    }
    earlier.discard();
}

} // namespace sideViewRun
} // namespace gf
