/*---------------------------------------------------------------------------*\
Description
    gf::sideViewRun: what renderSideViews writes into a view's staging
    folder (gf::RenderSideViewsCase), and the swap of a finished staging folder
    onto images/<view>/:

        img_NNNNNN.png|.tif   imageName, writeImage (OpenCV; PNG compression 1)
        truth/NNNNNN.vti      truthName, writeTruth (vx, vz of the grain seen)
        times.dat             timesTable (index time [s], 15 digits)

Usage
    gf::sideViewRun::writeImage(image, staging / gf::sideViewRun::imageName(7, ".png"));
    gf::atomicWriteText(staging / "times.dat", gf::sideViewRun::timesTable("SV1", 2000, times));
    gf::sideViewRun::recoverInterruptedCommit(tree.root(), {"SV1"});     // at the start
    gf::sideViewRun::commitFolders(tree.root(), {staging}, {"SV1"});      // at the end
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/EarlierOutputs.hpp"

#include "caseTree/CaseTree.hpp"
#include "imaging/CameraView.hpp"
#include "imaging/SideViewRenderer.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace gf
{
namespace sideViewRun
{

//- img_NNNNNN<extension>, NNNNNN the image index from 0
std::string imageName(long index, const std::string& extension);

//- NNNNNN.vti
std::string truthName(long index);

//- The quantised image at `path` (PNG or TIFF by its extension); a gf::Error naming the path
//  when OpenCV cannot write it
void writeImage(const cv::Mat& image, const fs::path& path);

//- The truth fields of a rendered image as a VTK image: u, w [px/frame], U [m/s] and id
void writeTruth(const SideViewImage& image, const CameraView& view, const fs::path& path);

//- times.dat of a view: `index time` per image, with the view and frame rate in the header
std::string timesTable(const std::string& viewName, double frameRate, const std::vector<double>& imageTimes);

//- The earlier images/<view>/ folders of the case that a run of `views` replaces
//  (gf::EarlierOutputs, stage renderSideViews), with every view a killed commit holds
EarlierOutputs earlierViews(const fs::path& caseRoot, const std::vector<std::string>& views);

//- A commit a kill interrupted: finished (a half-done move) or undone (the earlier views
//  back in images/, the killed run's new ones removed); returns the views moved back
std::size_t recoverInterruptedCommit(const fs::path& caseRoot, const std::vector<std::string>& views);

//- The swap at the end: the earlier views set aside (EarlierOutputs), every staging folder
//  renamed onto images/<view>/, the earlier views removed; on an error they are put back
void commitFolders(const fs::path& caseRoot, const std::vector<fs::path>& staging,
                   const std::vector<std::string>& views);

} // namespace sideViewRun
} // namespace gf
