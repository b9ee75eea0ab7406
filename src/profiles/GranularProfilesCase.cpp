/*---------------------------------------------------------------------------*\
Description
    The driver of granularProfiles (GranularProfilesCase.hpp).
\*---------------------------------------------------------------------------*/
#include "profiles/GranularProfilesCase.hpp"

#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/Gnuplot.hpp"
#include "caseTree/PivSetup.hpp"
#include "frames/FrameFile.hpp"
#include "profiles/BagnoldFit.hpp"
#include "profiles/CrossSlopeProfile.hpp"
#include "profiles/DemProfile.hpp"
#include "profiles/PivBaseTop.hpp"
#include "profiles/PivField.hpp"
#include "profiles/PivSeries.hpp"
#include "profiles/ProfileSettings.hpp"
#include "profiles/ProfileTables.hpp"
#include "profiles/TransientProfiles.hpp"
#include "profiles/WindowedProfiles.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>


namespace gf
{

const std::string GranularProfilesCase::stage = "granularProfiles";

namespace
{

const std::string& utility = GranularProfilesCase::stage;

std::string number(double v)
{
    std::ostringstream s;
    s << std::setprecision(8) << v;
    return s.str();
}

//- Run gnuplot on `script` in its folder; a missing or failing gnuplot is a warning only
void drawPlot(const fs::path& script, const Log& log)
{
    const GnuplotRun run = runGnuplot(script);
    if (!run.ok)
    {
        log.warning(run.message + " (the data are written; run it by hand)");
    }
}


void writeSteadyStateTable(const fs::path& file, const SteadyWindowDetector::Window& w,
                           const std::string& velocityUnits)
{
    DatTable t({{"start", "s"}, {"end", "s"}, {"samples", ""}, {"meanVelocity", velocityUnits},
                {"velocityStd", velocityUnits}, {"flowHeight", "m"}, {"agreesWithPrevious", ""},
                {"inWindow", ""}});
    t.addComment("granularProfiles: steady-state intervals (Arran et al. 2024 criterion)");
    t.addComment("steadyWindow " + number(w.start) + " " + number(w.end) + " [s]");
    for (std::size_t k = 0; k < w.intervals.size(); ++k)
    {
        const auto& iv = w.intervals[k];
        const bool in = iv.start >= w.start - 1e-12 && iv.end <= w.end + 1e-12;
        t.addRow({iv.start, iv.end, double(iv.samples), iv.meanVelocity, iv.velocityStd,
                  iv.flowHeight, iv.agreesWithPrevious ? 1.0 : 0.0, in ? 1.0 : 0.0});
    }
    t.write(file);
}

//- postProcessDict `baseTop auto`: the PIV error floor of the paper (§2.5, gf::pivErrorFloor)
constexpr double baseTopThreshold = 0.025;   // px/frame

std::vector<std::string> commonComments(const ProfileSettings& s, const std::string& what,
                                        const WindowedProfiles::Result& r,
                                        const std::string& windowFrom)
{
    return {
        "granularProfiles: " + what,
        "steadyWindow " + number(r.window.start) + " " + number(r.window.end) + " [s]",
        "steadyWindowFrom " + windowFrom,
        "frames " + std::to_string(r.frames),
        "binHeight " + number(s.binHeight) + " [m]",
        "baseTop " + number(s.baseTop) + " [m]"
            + (s.baseTopAuto ? " (auto: the top of PIV's static band, mean downslope displacement "
                               "below " + number(baseTopThreshold) + " px/frame)" : ""),
        "d43 " + number(s.d43) + " [m]",
        "z: bin centre in the chute frame (z = 0 the floor); zD43: bin centre above baseTop in d43"
    };
}

void addComments(DatTable& t, const std::vector<std::string>& comments)
{
    for (const std::string& c : comments) t.addComment(c);
}

//- The flow height (window mean of each frame's 99 % weight height above baseTop) and the
//  surface velocity (ProfileTables::surfaceVelocity, converted by toSI) header lines
void addSurfaceComments(DatTable& t, const Profile& p, double flowHeight, double toSI)
{
    t.addComment("flowHeight " + number(flowHeight) + " [m]");
    t.addComment("surfaceVelocity " + number(toSI*ProfileTables::surfaceVelocity(p, flowHeight))
                 + " [m/s]");
}

//- Bagnold fit of the vx profile over the dense bins (solid fraction at least half its
//  maximum, so the dilute top is left out), as a header line the DEM validation reads
std::string bagnoldComment(const DatTable& t)
{
    const auto z = t.column("zD43"), v = t.column("vx"), phi = t.column("solidFraction");
    double phiMax = 0;
    for (double p : phi) if (std::isfinite(p)) phiMax = std::max(phiMax, p);
    std::vector<double> zDense, vDense;
    for (std::size_t i = 0; i < z.size(); ++i)
    {
        if (phi[i] >= 0.5*phiMax)
        {
            zDense.push_back(z[i]);
            vDense.push_back(v[i]);
        }
    }
    try
    {
        const BagnoldFit fit = BagnoldFit::fit(zDense, vDense);
        return "bagnoldFit A " + number(fit.prefactor) + " [d43^-3/2 m/s] h "
             + number(fit.depth) + " [d43] R2 " + number(fit.r2) + " bins "
             + std::to_string(fit.points);
    }
    catch (const Error& e)
    {
        return "bagnoldFit none (" + e.message() + ")";
    }
}


//- The free surface across the chute (gf::CrossSlopeProfile): dem/crossSlope.dat over the whole
//  width, and in each view's folder the half next to its wall, by the distance from that wall
void writeCrossSlope(const CaseTree& tree, const ProfileSettings& s, const CrossSlopeProfile& cross,
                     const WindowedProfiles::Result& r, const std::string& windowFrom, const Log& log)
{
    const CrossSlopeProfile::Table all = cross.pooled(r.window.start, r.window.end);
    const double binWidth = cross.binWidth();
    const auto write = [&](const std::string& subset, const CrossSlopeProfile::Table& t,
                           const std::string& yName, const std::string& what)
    {
        DatTable table({{yName, "m"}, {yName + "D43", ""}, {"volume", "m^3"}, {"u", "m/s"}});
        addComments(table, commonComments(s, "DEM truth of the free surface across the chute, " + what,
                                          r, windowFrom));
        table.addComment("crossSlope binWidth " + number(binWidth) + " [m] surfaceLayer "
                         + number(s.surfaceLayer) + " [m]");
        table.addComment("u: volume-weighted mean downslope velocity of the flowing grains whose centre lies"
                         " within surfaceLayer below the frame's flow height; volume: their volume per frame");
        for (std::size_t k = 0; k < t.y.size(); ++k)
        {
            table.addRow({t.y[k], t.y[k]/s.d43, t.volume[k], t.u[k]});
        }
        const fs::path file = tree.postProcessing(utility, subset)/"crossSlope.dat";
        table.write(file);
        log.info("wrote " + tree.display(file) + " (" + std::to_string(t.y.size()) + " bins)");
    };
    write("dem", all, "y", "whole width (y from the wall yLow)");
    for (const std::string& view : s.viewNames())
    {
        const std::string wall = s.wallOf(view);
        write("dem" + view, CrossSlopeProfile::half(all, wall == "yLow"), "yWall",
              "the half next to view " + view + "'s wall " + wall + " (yWall: distance from it)");
    }
}


//- -transient: the maps of u and T over time of every slice
void writeTransientDem(const CaseTree& tree, const ProfileSettings& s, const std::vector<fs::path>& frames,
                       const std::vector<ProfileSettings::Slice>& slices, const std::vector<DemProfile>& dem,
                       const HeightBins& bins, Progress& progress, Log& log)
{
    const double centre = s.columnCentre.value_or(0.5*s.xLength);
    std::vector<TransientProfiles> maps;
    for (std::size_t k = 0; k < slices.size(); ++k)
    {
        maps.emplace_back(bins, centre, s.columnWidth, s.regionWidth);
    }
    for (const auto& path : frames)
    {
        const Frame f = readFrame(path);
        for (std::size_t k = 0; k < slices.size(); ++k) maps[k].addFrame(f.time, dem[k].samples(f));
        progress.advance();
    }
    progress.finish();
    for (std::size_t k = 0; k < slices.size(); ++k)
    {
        const fs::path dir = tree.postProcessing(utility, slices[k].name);
        atomicWriteText(dir/"transient.dat", ProfileTables::transientText
        (
            maps[k], s.d43, 1.0,
            {"granularProfiles: transient DEM, " + slices[k].description,
             "columnWidth " + number(s.columnWidth) + " [m] regionWidth "
             + number(s.regionWidth) + " [m] columnCentre " + number(centre) + " [m]",
             "binHeight " + number(s.binHeight) + " [m]", "d43 " + number(s.d43) + " [m]"}
        ));
        atomicWriteText(dir/"transient.gp", ProfileTables::transientPlot
        (
            "transient.dat", "transient.png", "DEM " + slices[k].name + ": u and T over time"
        ));
        drawPlot(dir/"transient.gp", log);
        log.info("wrote " + tree.display(dir/"transient.dat"));
    }
}

//- profiles.dat of every slice; the files and titles of the plot
std::pair<std::vector<std::string>, std::vector<std::string>> writeDemProfiles
(
    const CaseTree& tree, const ProfileSettings& s, const std::vector<ProfileSettings::Slice>& slices,
    const std::vector<DemProfile>& dem, const WindowedProfiles::Result& r, const std::string& from, Log& log
)
{
    std::vector<std::string> files, titles;
    for (std::size_t k = 0; k < slices.size(); ++k)
    {
        const Profile p = r.profiles[k].profile(dem[k].binVolume());
        DatTable t = ProfileTables::demTable(p, s.d43);
        addComments(t, commonComments(s, "DEM truth, " + slices[k].name + ": "
                                         + slices[k].description, r, from));
        t.addComment(bagnoldComment(t));
        addSurfaceComments(t, p, r.flowHeight[k], 1.0);
        if (t.rows() == 0)
        {
            log.warning(slices[k].name + ": no flowing particle in " + slices[k].description);
        }
        const fs::path dir = tree.postProcessing(utility, slices[k].name);
        t.write(dir/"profiles.dat");
        log.info("wrote " + tree.display(dir/"profiles.dat") + " (" + std::to_string(t.rows())
                 + " bins)");
        files.push_back("../" + slices[k].name + "/profiles.dat");
        titles.push_back(slices[k].name);
    }
    return {files, titles};
}


int runDem(const CaseTree& tree, const ProfileSettings& s, bool transient, Log& log)
{
    const auto frames = listFrames(tree.frames());
    if (frames.empty())
    {
        throw Error("no frames (frame_NNNNNN.gfr) to read (run demChuteFoam first)")
            .at(tree.display(tree.frames()));
    }
    const Frame first = readFrameHeader(frames.front());
    double zTop = first.box[5];
    if (!(zTop > s.baseTop))
    {
        const Frame f = readFrame(frames.front());
        zTop = s.baseTop;
        for (float z : f.z) zTop = std::max(zTop, 2.0*double(z));
    }
    const HeightBins bins = s.bins(zTop);
    std::vector<ProfileSettings::Slice> slices{s.wholeDomain()};
    for (const std::string& view : s.viewNames()) slices.push_back(s.viewSlice(view));
    std::vector<DemProfile> dem;
    for (const auto& slice : slices) dem.emplace_back(bins, slice.yMin, slice.yMax, s.xLength);

    log.info("DEM profiles of " + std::to_string(frames.size()) + " frames, "
             + std::to_string(bins.size()) + " bins of " + number(s.binHeight) + " m");
    Progress progress("granularProfiles dem", long(frames.size()), log.progressSink());

    if (transient)
    {
        writeTransientDem(tree, s, frames, slices, dem, bins, progress, log);
        return 0;
    }

    WindowedProfiles windowed(bins, int(slices.size()), s.steadyState, s.steadyWindow);
    CrossSlopeProfile cross(s.yLow, s.yHigh, s.crossSlopeBinWidth, s.surfaceLayer, s.baseTop);
    for (const auto& path : frames)
    {
        const Frame f = readFrame(path);
        std::vector<ProfileAccumulator> perSlice;
        std::vector<SteadyWindowDetector::Sample> steady;
        std::vector<double> flowHeights;
        std::vector<VelocitySample> wholeWidth;   // dem.front(): the whole domain
        for (const DemProfile& d : dem)
        {
            perSlice.push_back(d.accumulate(f));
            std::vector<VelocitySample> samples = d.samples(f);
            steady.push_back(SteadyWindowDetector::sampleOf(f.time, samples, s.baseTop));
            if (&d == &dem.front()) wholeWidth = std::move(samples);
            flowHeights.push_back(steady.back().flowHeight);
        }
        windowed.addFrame(f.time, perSlice, steady.front(), flowHeights);
        cross.addFrame(f.time, wholeWidth, flowHeights.front());
        progress.advance();
    }
    progress.finish();
    const WindowedProfiles::Result r = windowed.finish();
    const std::string from = !r.windowGiven ? "detected"
        : std::isfinite(s.steadyWindow->first) ? "postProcessDict" : "allFrames";
    log.info("steady window " + number(r.window.start) + " to " + number(r.window.end)
             + " s (" + from + "), " + std::to_string(r.frames) + " frames");

    const auto [files, titles] = writeDemProfiles(tree, s, slices, dem, r, from, log);
    writeCrossSlope(tree, s, cross, r, from, log);
    const fs::path dir = tree.postProcessing(utility, "dem");
    writeSteadyStateTable(dir/"steadyState.dat", r.window, "m/s");
    atomicWriteText(dir/"profiles.gp", ProfileTables::demPlot(files, titles, "profiles.png"));
    drawPlot(dir/"profiles.gp", log);
    return 0;
}


//- The window of the DEM profiles of the same slice, for like-for-like PIV of synthetic footage
std::optional<std::pair<double, double>> demWindow(const CaseTree& tree, const std::string& view)
{
    for (const std::string& subset : std::vector<std::string>{"dem" + view, "dem"})
    {
        const fs::path file = tree.root()/"postProcessing"/utility/subset/"profiles.dat";
        if (!fs::exists(file)) continue;
        std::istringstream in(DatTable::read(file).commentValue("steadyWindow"));
        double t0, t1;
        if (in >> t0 >> t1 && t1 > t0) return std::make_pair(t0, t1);
    }
    return std::nullopt;
}


//- This view's piv/<view>/pivSetup (the camera and PIV settings pivFoam wrote beside the
//  fields), read once; none for PIV of an older pivFoam
struct ViewSetup
{
    std::string file;                 //!< as displayed in messages
    std::optional<PivSetup> setup;
};

ViewSetup readViewSetup(const CaseTree& tree, const std::string& view)
{
    const fs::path path = tree.piv(view)/"pivSetup";
    ViewSetup v{tree.display(path), std::nullopt};
    if (fs::exists(path)) v.setup = PivSetup::read(v.file);
    return v;
}


//- k holds for the camera and PIV settings it was made with (issue 19, item 4): what differs
//  between constant/pivCalibration's setup and this view's pivSetup, each a warning
std::vector<std::string> calibrationMismatches(const ProfileSettings& s, const ViewSetup& viewSetup,
                                               const std::string& view, Log& log)
{
    if (!s.calibrationSetup || !viewSetup.setup)
    {
        log.warning("k = " + number(*s.temperatureFactor) + " of " + s.pivCalibrationFile + " is applied"
                    " unchecked: " + (s.calibrationSetup ? viewSetup.file + " does not exist"
                    : "the calibration has no setup (an older calibratePIV)") + ", so whether it was made"
                    " with this view's pixels per d43, pair interval and windows is unknown");
        return {};
    }
    const std::vector<std::string> m = s.calibrationSetup->mismatches
    (
        *viewSetup.setup, "the calibration", "view " + view
    );
    for (const std::string& line : m)
    {
        log.warning("k = " + number(*s.temperatureFactor) + " of " + s.pivCalibrationFile + " was made with"
                    " other settings than view " + view + "'s (" + line + "): Tcorrected is not this"
                    " footage's; calibrate with its settings (docs/granularProfiles.md)");
    }
    return m;
}


//- The bins where PIV cannot measure T (gf::PivSurfaceLayer), from this view's window
//  sequence and its free surface; none (with a warning) without one
std::optional<PivSurfaceLayer> surfaceLayer(const ViewSetup& viewSetup, double baseTop, double flowHeight,
                                            double pixelSize, Log& log)
{
    if (!viewSetup.setup || viewSetup.setup->windowSizes.empty())
    {
        log.warning(viewSetup.file + (viewSetup.setup ? " lists no windowSizes" : " does not exist (PIV of"
                    " an older pivFoam)") + ": the bins near the free surface where PIV cannot measure T"
                    " are not marked (no surfaceLayer column)");
        return std::nullopt;
    }
    return PivSurfaceLayer::of(baseTop, flowHeight, pixelSize, viewSetup.setup->windowSizes);
}


//- postProcessDict `baseTop auto`: the top of the view's static band (gf::pivBaseTop) plus half
//  the last window (the last pass's windows straddle the grains' top)
double autoBaseTop(const PivSeries& series, const ViewSetup& viewSetup, double pixelSize,
                   const std::string& view, Log& log)
{
    std::vector<fs::path> paths;
    for (const auto& item : series.items) paths.push_back(item.path);
    double half = 0.0;
    if (viewSetup.setup && !viewSetup.setup->windowSizes.empty())
    {
        half = 0.5*viewSetup.setup->windowSizes.back()*pixelSize;
    }
    else
    {
        log.warning("baseTop auto: " + viewSetup.file + " gives no windowSizes: the base is the static"
                    " band's top, up to half a window below the grains' top");
    }
    const double z = pivBaseTop(paths, baseTopThreshold, half).z;
    log.info("baseTop auto: " + number(z) + " m, the top of the static band of " + view
             + " (mean downslope displacement below " + number(baseTopThreshold) + " px/frame) and half"
             + " the last window (" + number(half) + " m) above it");
    return z;
}


//- -transient: the maps of u and T over time in a column of the PIV fields
void writeTransientPiv(const CaseTree& tree, const ProfileSettings& s, const std::string& view,
                       const PivSeries& series, const HeightBins& bins, const PivField& first,
                       double toSI, const fs::path& dir, Progress& progress, Log& log)
{
    const double centre = s.columnCentre.value_or(0.5*(first.x(0) + first.x(first.nx - 1)));
    TransientProfiles maps(bins, centre, s.columnWidth, s.regionWidth);
    for (const auto& item : series.items)
    {
        const PivField f = PivField::read(item.path);
        maps.addFrame(item.time, f.validSamples());
        progress.advance();
    }
    progress.finish();
    atomicWriteText(dir/"transient.dat", ProfileTables::transientText
    (
        maps, s.d43, toSI,
        {"granularProfiles: transient PIV, view " + view + " (valid vectors only)",
         "columnWidth " + number(s.columnWidth) + " [m] regionWidth " + number(s.regionWidth)
         + " [m] columnCentre " + number(centre) + " [m]",
         "binHeight " + number(s.binHeight) + " [m]", "d43 " + number(s.d43) + " [m]"},
        s.temperatureFactor
    ));
    atomicWriteText(dir/"transient.gp", ProfileTables::transientPlot
    (
        "transient.dat", "transient.png", "PIV " + view + ": u and T over time"
    ));
    drawPlot(dir/"transient.gp", log);
    log.info("wrote " + tree.display(dir/"transient.dat"));
}

//- profiles.dat of the steady window (with Tcorrected, the surface layer and the calibration's
//  checks), steadyState.dat and the plot
void writePivProfiles(const CaseTree& tree, const ProfileSettings& s, const std::string& view,
                      const ViewSetup& viewSetup, const WindowedProfiles::Result& r, const std::string& from,
                      double pixelSize, double frameRate, const fs::path& dir, Log& log)
{
    const double toSI = pixelSize*frameRate;
    const Profile p = r.profiles[0].profile();
    const std::optional<PivSurfaceLayer> layer = surfaceLayer(viewSetup, s.baseTop, r.flowHeight[0],
                                                              pixelSize, log);
    DatTable t = ProfileTables::pivTable(p, s.d43, toSI, s.temperatureFactor, layer);
    addComments(t, commonComments(s, "PIV, view " + view + " (valid vectors only, eqs 3-4)", r, from));
    t.addComment("pixelSize " + number(pixelSize) + " [m] frameRate " + number(frameRate) + " [Hz]");
    addSurfaceComments(t, p, r.flowHeight[0], toSI);
    if (layer) t.addComment(layer->comment());
    if (s.temperatureFactor)
    {
        t.addComment("temperatureFactor " + number(*s.temperatureFactor) + " from "
                     + s.pivCalibrationFile);
        for (const std::string& m : calibrationMismatches(s, viewSetup, view, log))
        {
            t.addComment("temperatureFactorMismatch " + m);
        }
    }
    t.write(dir/"profiles.dat");
    writeSteadyStateTable(dir/"steadyState.dat", r.window, "px/frame");
    const fs::path demFile = tree.root()/"postProcessing"/utility/("dem" + view)/"profiles.dat";
    atomicWriteText(dir/"profiles.gp", ProfileTables::pivPlot
    (
        "profiles.dat", fs::exists(demFile) ? "../dem" + view + "/profiles.dat" : "",
        s.temperatureFactor.has_value(), "profiles.png", view
    ));
    drawPlot(dir/"profiles.gp", log);
    log.info("wrote " + tree.display(dir/"profiles.dat") + " (" + std::to_string(t.rows()) + " bins)");
}


int runPiv(const CaseTree& tree, ProfileSettings s, const std::string& view, bool transient,
           bool detect, Log& log)
{
    const double frameRate = s.frameRate(view);
    const double pixelSize = s.pixelSize(view);
    const double toSI = pixelSize*frameRate;
    const PivSeries series = PivSeries::list(tree, view, frameRate);
    PivField first = PivField::read(series.items.front().path);
    const ViewSetup viewSetup = readViewSetup(tree, view);
    if (s.baseTopAuto) s.baseTop = autoBaseTop(series, viewSetup, pixelSize, view, log);
    const double zTop = first.z(first.nz - 1);
    if (!(zTop >= s.baseTop))
    {
        throw Error("the PIV grid (z up to " + number(zTop) + " m) lies below baseTop "
                    + number(s.baseTop) + " m").at(tree.display(series.items.front().path));
    }
    const HeightBins bins = s.bins(zTop);
    const std::string subset = "piv" + view;
    log.info("PIV profiles of " + view + ": " + std::to_string(series.items.size()) + " fields, "
             + std::to_string(bins.size()) + " bins; " + number(pixelSize) + " m/px at "
             + number(frameRate) + " Hz" + (series.timesFromFile ? "" : " (no times.dat: t = index/frameRate)"));
    Progress progress("granularProfiles " + subset, long(series.items.size()), log.progressSink());
    const fs::path dir = tree.postProcessing(utility, subset);

    if (transient)
    {
        writeTransientPiv(tree, s, view, series, bins, first, toSI, dir, progress, log);
        return 0;
    }

    std::string from = s.steadyWindow && !std::isfinite(s.steadyWindow->first)
        ? "allFrames" : "postProcessDict";
    if (!s.steadyWindow && !detect && s.hasGeometry)
    {
        if (const auto w = demWindow(tree, view))
        {
            s.steadyWindow = w;
            from = "dem";
        }
    }
    if (!s.steadyWindow) from = "detected";

    WindowedProfiles windowed(bins, 1, s.steadyState, s.steadyWindow);
    long valid = 0;
    for (const auto& item : series.items)
    {
        const PivField f = PivField::read(item.path);
        const auto samples = f.validSamples();
        valid += long(samples.size());
        ProfileAccumulator acc(bins);
        acc.addFrame();
        for (const auto& sample : samples) acc.add(sample);
        windowed.addFrame(item.time, {acc},
                          SteadyWindowDetector::sampleOf(item.time, samples, s.baseTop));
        progress.advance();
    }
    progress.finish();
    if (valid == 0)
    {
        throw Error("no valid vector (flag 0) in any PIV field of view " + view)
            .at(tree.display(tree.piv(view)));
    }
    const WindowedProfiles::Result r = windowed.finish();
    log.info("steady window " + number(r.window.start) + " to " + number(r.window.end)
             + " s (" + from + "), " + std::to_string(r.frames) + " fields");

    writePivProfiles(tree, s, view, viewSetup, r, from, pixelSize, frameRate, dir, log);
    return 0;
}

} // namespace


GranularProfilesCase::GranularProfilesCase(CaseTree tree, ProfileSettings settings, Log& log)
:
    tree_(std::move(tree)),
    settings_(std::move(settings)),
    log_(log)
{}


int GranularProfilesCase::dem(bool transient)
{
    return runDem(tree_, settings_, transient, log_);
}


int GranularProfilesCase::piv(const std::string& view, bool transient, bool detectWindow)
{
    return runPiv(tree_, settings_, view, transient, detectWindow, log_);
}

} // namespace gf
