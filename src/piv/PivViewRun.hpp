/*---------------------------------------------------------------------------*\
Description
    gf::pivRun::ViewRun: one view of a pivFoam run (gf::PivFoamCase::run), as
    named steps called in order: openFrames (images/<view>/ or the view's
    footage, geometry by gf::ViewGeometry, times), readSettings (PIV,
    preprocessing, masks, lens), selectPairs (the range, this rank's share;
    times and window sizes checked before anything is written),
    subtractBackground, adaptFirstWindow (quarterRule adapt),
    correlatePairs (each pair not done yet, written as NNNNNN.vti),
    reportValidShares, writeCollection (piv.pvd of every field in the
    folder, and pivSetup). readRunInputs reads what the views share.

Usage
    const gf::pivRun::RunInputs in = gf::pivRun::readRunInputs(tree, options);
    for (const std::string& view : in.views)
    {
        gf::pivRun::ViewRun v(tree, options, in, view, warn);
        v.openFrames(); v.readSettings(); ... v.writeCollection();
    }
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/Progress.hpp"
#include "caseTree/ViewGeometry.hpp"
#include "footage/ImageSequence.hpp"
#include "footage/LensCalibration.hpp"
#include "piv/ImagePreprocessor.hpp"
#include "piv/PivFoamCase.hpp"
#include "piv/PivFramePairs.hpp"
#include "piv/PivImage.hpp"
#include "piv/PivMaskBuilder.hpp"
#include "piv/PivSettings.hpp"
#include "piv/VectorField.hpp"

#include <opencv2/core.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gf
{
namespace pivRun
{

//- What every view of a run shares: system/pivDict, cameraProperties, the views, the pairing,
//  the frame range and the valid share below which a pair is warned about
struct RunInputs
{
    Dictionary pivDict{"pivDict"};
    std::optional<Dictionary> cam;
    std::vector<std::string> views;
    std::string pairing;
    FrameRange range;
    double minValidFraction = 0.5;
};

//- system/pivDict (keywords checked), cameraProperties, the views (the option, pivDict `views`,
//  else every folder of images/ and every footage entry), pairing, range, minValidFraction
RunInputs readRunInputs(const CaseTree& tree, const PivFoamCase::Options& options);


//- One view of a run, step by step (PivFoamCase::run calls them in order)
class ViewRun
{
public:
    ViewRun(const CaseTree& tree, const PivFoamCase::Options& options, const RunInputs& in,
            const std::string& view, const PivFoamCase::Warn& warn)
    :
        tree_(tree), options_(options), in_(in), view_(view), warn_(warn)
    {
        vs_.name = view;
    }

    //- The frames (images/<view>/ or the view's footage), the view's geometry and times
    void openFrames();
    //- bitDepth of constant/cameraProperties, and a warning for 12-bit data read as 16
    void dataBits();
    //- PIV settings, preprocessing, masks and lens of the view
    void readSettings();
    //- The pairs of the range and this rank's; their times and the windows against the image
    //  size are checked before a pair is skipped or computed, and before anything is written
    void selectPairs();
    //- The background: per-pixel minimum of sampled frames of the range
    void subtractBackground();
    //- quarterRule adapt: the first window from probe pairs spread over the range (the same
    //  on every rank), enlarged until it is at least 4x the largest displacement (paper §2.4)
    void adaptFirstWindow();
    //- Every pair of this rank not done yet: correlate and write its field
    void correlatePairs(const Progress::Sink& progressSink);
    //- The warning about pairs below validation/minValidFraction
    void reportValidShares() const;
    //- piv.pvd lists every field in the folder (with several ranks, after waiting for the
    //  others' pairs of this range), and pivSetup the settings of the fields
    void writeCollection();

    const PivFoamCase::ViewSummary& summary() const { return vs_; }

private:
    //- A frame as read, undistorted with the lens when there is one
    cv::Mat prepare(const cv::Mat& raw) const;
    //- Frame i as read (for the masks) and as correlated (preprocessed)
    void loadImage(long i, cv::Mat& raw, PivImage& image) const;
    //- A window larger than the images is an error at windowSizes in pivDict
    void checkWindowsFit(int width, int height) const;
    //- One pair's field as piv/<view>/NNNNNN.vti; its share of valid vectors counted
    void writeField(const VectorField& f, const PivImage& a, double dt, const std::string& name,
                    const fs::path& target);

    const CaseTree& tree_;
    const PivFoamCase::Options& options_;
    const RunInputs& in_;
    const std::string view_;
    const PivFoamCase::Warn& warn_;

    PivFoamCase::ViewSummary vs_;
    ImageSequence seq_;
    ViewGeometry g_;
    std::string quarterRule_;
    std::vector<double> times_;
    PivSettings settings_;
    ImagePreprocessor pre_;
    PivMaskBuilder masks_;
    std::optional<LensCalibration> lens_;
    std::vector<std::pair<long, long>> allPairs_, pairs_;
    long last_ = 0;
    fs::path outDir_;
    std::chrono::steady_clock::time_point viewStart_;
    bool displacementChecked_ = false;
    double validSum_ = 0.0, lowestValid_ = 1.0;
    std::string lowestPair_;
};

} // namespace pivRun
} // namespace gf
