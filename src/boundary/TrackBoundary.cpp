/*---------------------------------------------------------------------------*\
Description
    The trackBoundary stage (TrackBoundary.hpp).
\*---------------------------------------------------------------------------*/
#include "boundary/TrackBoundary.hpp"

#include "boundary/DemColumn.hpp"
#include "boundary/PivColumn.hpp"
#include "boundary/ZoneClassifier.hpp"
#include "caseDict/Error.hpp"
#include "caseTree/ViewGeometry.hpp"
#include "caseTree/VtkWriter.hpp"
#include "frames/FrameFile.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace gf
{

namespace
{

constexpr double defaultColumnWidth = 23.0;   // d43, the paper's spatio-temporal column (§3.3.2)
constexpr double defaultBinHeight = 0.5;      // d43, as fine as the last PIV window
constexpr double largestDisplacement = 1000.0;   // px/frame, beyond any PIV window
constexpr int mostPoints = 10000;               // points of a profile, beyond any image height
constexpr double longestChute = 100.0;          // m, the lengths' bound when d43 is unknown
constexpr long minProfilePoints = 4;          // what ZoneClassifier needs
constexpr double frontFactor = 30.0;          // velocity maximum (x threshold) of the front

std::vector<fs::path> filesWithExtension(const fs::path& dir, const std::string& extension)
{
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
    {
        if (e.is_regular_file() && e.path().extension() == extension) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace


TrackBoundary::TrackBoundary(const CaseTree& tree, const TrackBoundaryOptions& options)
:
    tree_(tree)
{
    Dictionary postProcess;
    if (tree.has("system/postProcessDict")) postProcess = tree.readDict("system/postProcessDict");
    Dictionary boundary = postProcess.subOrEmptyDict("boundary");
    boundary.checkKeywords({"source", "view", "threshold", "persistence", "minBufferPoints",
                            "weightBySigma", "columnWidth", "columnCentre", "binHeight",
                            "initialBedLevel", "d43"});

    source_ = !options.source.empty() ? options.source
            : boundary.lookupChoiceOrDefault("source", {"dem", "piv"}, "piv");
    if (source_ != "piv" && source_ != "dem")
    {
        throw Error("unknown source '" + source_ + "'; valid sources: dem piv");
    }
    view_ = !options.view.empty() ? options.view : boundary.lookupOrDefault<std::string>("view", "SV1");

    if (tree.has("dem/chuteGeometry"))
    {
        const Dictionary geometry = Dictionary::read((tree.dem() / "chuteGeometry").string());
        // an erodible-bed run measures the settled bed top before the gate opens
        if (geometry.found("bedTop")) demBedTop_ = geometry.lookup<double>("bedTop", "m");
        if (geometry.found("windowCentre")) windowCentre_ = geometry.lookup<double>("windowCentre", "m");
    }
    // d43 for [d43] values: boundary/d43, postProcessDict d43, else the case's (gf::ViewGeometry:
    // the DEM's sampled flow d43, the view's viewInfo, cameraProperties)
    const ViewGeometry geometry = ViewGeometry::resolve(tree, view_, {&boundary, &postProcess});
    d43_ = geometry.d43;
    if (d43_ > 0.0) boundary.setD43(d43_);

    readSettings(boundary, options);

    // px/frame -> m/s: the view's pixel size and frame rate, as pivFoam and granularProfiles
    velocityScale_ = geometry.velocityScale();

    listInputs();
    std::sort(inputs_.begin(), inputs_.end(), [](const Input& a, const Input& b) { return a.time < b.time; });
}


void TrackBoundary::readSettings(const Dictionary& boundary, const TrackBoundaryOptions& options)
{
    // each entry within its documented range at its line (docs/dictionaries.md); the lengths
    // between nothing and ten thousand grains (a column that wide is the whole of any chute),
    // or, with no d43 known, up to a length no laboratory chute reaches
    thresholdPx_ = boundary.requireRange("threshold",
        boundary.lookupOrDefault<double>("threshold", "px/frame", pivErrorFloor), 0, largestDisplacement,
        false, "px/frame");
    persistence_ = boundary.lookupOrDefault<int>("persistence", 2);
    boundary.requireRange("persistence", persistence_, 1, mostPoints, true);
    minBufferPoints_ = boundary.lookupOrDefault<int>("minBufferPoints", 3);
    boundary.requireRange("minBufferPoints", minBufferPoints_, 2, mostPoints, true);
    weightBySigma_ = boundary.lookupOrDefault<bool>("weightBySigma", false);
    ZoneClassifier(thresholdPx_, persistence_, minBufferPoints_);   // validates the settings

    const double longest = d43_ > 0.0 ? 1e4*d43_ : longestChute;
    auto lengthInD43 = [&](const std::string& key, double deflt)
    {
        if (boundary.found(key))
        {
            return boundary.requireRange(key, boundary.lookup<double>(key, "m"), 0, longest, false, "m");
        }
        if (!(d43_ > 0.0))
        {
            throw boundary.error("boundary: " + key + " defaults to " + std::to_string(int(deflt))
                                 + " d43, but d43 is unknown: no dem/chuteGeometry and no 'd43' entry", key);
        }
        return deflt*d43_;
    };
    columnWidth_ = lengthInD43("columnWidth", defaultColumnWidth);
    if (options.columnCentre) columnCentre_ = options.columnCentre;
    else if (boundary.found("columnCentre"))
    {
        columnCentre_ = boundary.requireRange("columnCentre", boundary.lookup<double>("columnCentre", "m"),
                                              -longest, longest, true, "m");
    }
    if (boundary.found("initialBedLevel"))
    {
        initialBedLevel_ = boundary.requireRange("initialBedLevel",
            boundary.lookup<double>("initialBedLevel", "m"), -longest, longest, true, "m");
    }
    if (source_ == "dem") binHeight_ = lengthInD43("binHeight", defaultBinHeight);

}


void TrackBoundary::listInputs()
{
    const CaseTree& tree = tree_;
    // The frames and their times
    if (source_ == "piv")
    {
        const fs::path dir = tree.piv(view_);
        if (!fs::is_directory(dir)) throw Error("no PIV folder " + tree.display(dir));
        if (fs::exists(dir / "piv.pvd"))
        {
            for (const auto& [time, file] : readPvd(dir / "piv.pvd")) inputs_.push_back({time, dir / file});
        }
        else
        {
            const fs::path timesFile = tree.images(view_) / "times.dat";
            if (!fs::exists(timesFile))
            {
                throw Error("neither " + tree.display(dir / "piv.pvd") + " nor "
                            + tree.display(timesFile) + " gives the times of the PIV fields");
            }
            const DatTable times = DatTable::read(timesFile);
            std::map<long, double> timeOf;
            const std::vector<double> index = times.column("index"), time = times.column("time");
            for (std::size_t i = 0; i < index.size(); ++i) timeOf[std::lround(index[i])] = time[i];
            for (const fs::path& f : filesWithExtension(dir, ".vti"))
            {
                const long i = std::stol(f.stem().string());
                if (!timeOf.count(i)) throw Error("no time for image " + std::to_string(i)).at(timesFile.string());
                inputs_.push_back({timeOf[i], f});
            }
        }
    }
    else
    {
        for (const fs::path& f : listFrames(tree.frames())) inputs_.push_back({readFrameHeader(f).time, f});
    }
    if (inputs_.empty())
    {
        const fs::path dir = source_ == "piv" ? tree.piv(view_) : tree.frames();
        throw Error("no " + source_ + " frames in " + tree.display(dir)
                    + (source_ == "piv" ? " (run pivFoam first)" : " (run demChuteFoam first)"));
    }
}


BoundaryTracker TrackBoundary::run(const std::function<void()>& tick, std::vector<fs::path>* skipped) const
{
    const ZoneClassifier classify(threshold(), persistence_, minBufferPoints_);
    const PivColumn pivColumn(columnWidth_, columnCentre_, velocityScale_);
    // DEM frames span the whole chute: by default the column sits in the camera window
    const DemColumn demColumn(columnWidth_, columnCentre_ ? columnCentre_ : windowCentre_,
                              source_ == "dem" ? binHeight_ : 1.0);

    std::vector<std::pair<double, ZoneProfile>> frames;
    std::ostringstream map;
    map << std::setprecision(7)
        << "# trackBoundary: velocity and granular temperature of the column, one block per frame\n"
        << "# source " << source_ << (source_ == "piv" ? " view " + view_ : "") << "\n"
        << "# time [s]   z [m]   u [m/s]   T [m^2/s^2]\n";
    for (const Input& in : inputs_)
    {
        const VelocityProfile p = source_ == "piv" ? pivColumn.sample(in.path)
                                                   : demColumn.sample(readFrame(in.path));
        VelocityProfile fitted = p;
        if (!weightBySigma_) fitted.sigma.clear();
        const auto validPoints = std::count_if(p.u.begin(), p.u.end(), [](double u) { return std::isfinite(u); });
        if (validPoints < minProfilePoints)
        {
            // A frame whose column holds (almost) no data cannot end a long series
            if (skipped) skipped->push_back(in.path);
            if (tick) tick();
            continue;
        }
        try
        {
            frames.emplace_back(in.time, classify(fitted));
        }
        catch (Error& e)
        {
            throw e.at(in.path.string());
        }
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            map << in.time << ' ' << p.z[i] << ' ';
            if (std::isfinite(p.u[i])) map << p.u[i]; else map << "nan";
            map << ' ';
            if (i < p.T.size() && std::isfinite(p.T[i])) map << p.T[i]; else map << "nan";
            map << '\n';
        }
        map << '\n';
        if (tick) tick();
    }

    if (frames.empty())
    {
        throw Error("no frame has a column profile of at least "
                    + std::to_string(minProfilePoints) + " heights with data");
    }
    // The erosion datum: given; else the median substrate top of the frames before the
    // front (the leading frames whose velocity maximum stays below frontFactor x the
    // threshold: a resting bed, or one whose top creeps); else, when the first frame
    // already carries the front, the bed top demChuteFoam measured (dem/chuteGeometry
    // bedTop), or the boundary under that first flow
    std::vector<double> beforeFront;
    for (const auto& [time, zones] : frames)
    {
        if (zones.hasFlow && zones.maxVelocity >= frontFactor*threshold()) break;
        beforeFront.push_back(zones.substrateTop);
    }
    double bed = frames.front().second.substrateTop;
    if (initialBedLevel_) bed = *initialBedLevel_;
    else if (!beforeFront.empty())
    {
        std::sort(beforeFront.begin(), beforeFront.end());
        const std::size_t n = beforeFront.size();
        bed = n % 2 ? beforeFront[n/2] : 0.5*(beforeFront[n/2 - 1] + beforeFront[n/2]);
    }
    else if (demBedTop_) bed = *demBedTop_;
    framesBeforeFront_ = beforeFront.size();
    BoundaryTracker tracker(bed);
    for (const auto& [time, zones] : frames) tracker.add(time, zones);

    const fs::path out = outputDir();
    DatTable zones = tracker.table();
    std::ostringstream settings;
    settings << "source " << source_ << (source_ == "piv" ? " view " + view_ : "")
             << " threshold " << thresholdPx_ << " [px/frame] columnWidth " << columnWidth_ << " [m]";
    zones.addComment(settings.str());
    if (demBedTop_)
    {
        std::ostringstream dem;
        dem << std::setprecision(9) << "demBedTop " << *demBedTop_
            << " [m] (dem/chuteGeometry: the settled bed top before the gate opened)";
        zones.addComment(dem.str());
    }
    zones.write(out / "zones.dat");
    atomicWriteText(out / "velocityMap.dat", map.str());
    atomicWriteText(out / "trackBoundary.gp", trackBoundaryPlotScript(bed, threshold()));
    return tracker;
}


std::string trackBoundaryPlotScript(double initialBedLevel, double velocityFloor)
{
    std::ostringstream s;
    s << std::setprecision(9)
      << "# trackBoundary maps (paper Fig 9 c, d, g, h). Run in this folder: gnuplot trackBoundary.gp\n"
      << "# Colour: velocity / granular temperature of the column, log scale.\n"
      << "# Lines: substrate top (blue), buffer top (yellow), initial bed level (dashed).\n"
      << "bed = " << initialBedLevel*1e3 << "   # initial bed level [mm]\n"
      << "uFloor = " << 0.1*velocityFloor << "   # [m/s] colour floor: a tenth of the threshold\n"
      << "TFloor = " << 1e-3*velocityFloor*velocityFloor << "   # [m^2/s^2] colour floor\n"
      << "set terminal pngcairo size 1200,500 enhanced font ',11'\n"
      << "set view map\n"
      << "set pm3d map corners2color c1\n"
      << "set logscale cb\n"
      << "set format cb '%.0e'\n"
      << "set palette defined (0 '#000004', 1 '#3b0f70', 2 '#8c2981', 3 '#de4968', 4 '#fe9f6d', 5 '#fcfdbf')\n"
      << "set xlabel 'time [s]'\n"
      << "set ylabel 'height above the flume base [mm]'\n"
      << "set key outside top center horizontal\n"
      << "set object 1 rectangle from graph 0,0 to graph 1,1 behind fillcolor rgb 'grey70' fillstyle solid noborder\n"
      << "floored(v, f) = (v == v ? (v > f ? v : f) : 1/0)   # NaN (no data) stays blank\n"
      << "lines = \"'zones.dat' using 1:($2*1e3):(0) with lines lc rgb 'blue' lw 2 title 'substrate top', "
         "'zones.dat' using 1:($3*1e3):(0) with lines lc rgb 'yellow' lw 2 title 'buffer top', "
         "'zones.dat' using 1:(bed):(0) with lines lc rgb 'white' dt 2 lw 2 title 'initial bed level'\"\n"
      << "set output 'velocityMap.png'\n"
      << "set cblabel 'u [m/s]'\n"
      << "splot 'velocityMap.dat' using 1:($2*1e3):(floored($3, uFloor)) with pm3d notitle, @lines\n"
      << "set output 'temperatureMap.png'\n"
      << "set cblabel 'T [m^2/s^2]'\n"
      << "splot 'velocityMap.dat' using 1:($2*1e3):(floored($4, TFloor)) with pm3d notitle, @lines\n";
    return s.str();
}

} // namespace gf
