/*---------------------------------------------------------------------------*\
Description
    The bulkingModels stage (BulkingModels.hpp).
\*---------------------------------------------------------------------------*/
#include "bulking/BulkingModels.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/Format.hpp"
#include "caseTree/ViewGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace gf
{

namespace
{

constexpr double defaultSmoothingTime = 0.05;   // s: a few frames of 1800 Hz footage, below the flow's time scales

} // namespace


Dictionary BulkingModels::bulkingDict(const CaseTree& tree)
{
    if (!tree.has("system/postProcessDict")) return Dictionary();
    return tree.readDict("system/postProcessDict").subOrEmptyDict("bulking");
}


double BulkingModels::flowD43(const CaseTree& geometry, Dictionary& bulking)
{
    // bulking/d43, postProcessDict d43, else the case's (gf::ViewGeometry: dem/chuteGeometry,
    // cameraProperties), as trackBoundary resolves it
    const Dictionary post = geometry.has("system/postProcessDict")
                          ? geometry.readDict("system/postProcessDict") : Dictionary();
    const double d43 = ViewGeometry::resolveD43(geometry, "", {&bulking, &post}).first;
    if (d43 > 0.0) bulking.setD43(d43);
    return d43;
}


std::vector<std::string> BulkingModels::keywords()
{
    // the coefficients of the built-in laws, in bulking or in <law>Coeffs
    std::vector<std::string> coefficients{"fit", "entrainmentDistance", "lambda", "vs", "fermi",
        "debulkingRate", "rho", "rhoS", "rhoMax", "rho0", "rhoAir"};
    for (const char* d : {"rho", "rhoS", "rhoMax", "rho0", "rhoAir"})
    {
        coefficients.push_back(std::string("densities/") + d);
    }
    std::vector<std::string> k{"models", "smoothingTime", "d43"};
    for (const std::string& c : coefficients) k.push_back(c);
    for (const std::string& law : ErosionLaw::names())
    {
        for (const std::string& c : coefficients) k.push_back(law + "Coeffs/" + c);
    }
    return k;
}


BulkingModels::BulkingModels(const CaseTree& tree, const fs::path& zonesFile)
:
    tree_(tree)
{
    bulking_ = bulkingDict(tree);
    bulking_.checkKeywords(keywords());
    d43_ = flowD43(tree, bulking_);

    models_ = bulking_.found("models") ? bulking_.lookup<std::vector<std::string>>("models")
                                       : ErosionLaw::names();
    if (models_.empty()) throw bulking_.error("bulking: 'models' names no erosion law", "models");
    for (const std::string& name : models_)
    {
        const std::vector<std::string> valid = ErosionLaw::names();
        if (std::find(valid.begin(), valid.end(), name) == valid.end())
        {
            try { ErosionLaw::New(name, bulking_, d43_); }
            catch (Error& e)
            {
                Error located = bulking_.error(e.message(), "models");
                throw located;
            }
        }
    }

    // 0: no smoothing; ten thousand seconds is longer than any record
    const double smoothing = bulking_.requireRange("smoothingTime",
        bulking_.lookupOrDefault<double>("smoothingTime", "s", defaultSmoothingTime), 0, 1e4, true, "s");
    const fs::path zones = zonesFile.empty() ? tree.postProcessingPath("trackBoundary") / "zones.dat" : zonesFile;
    if (!fs::exists(zones))
    {
        throw Error("no " + tree.display(zones) + " (run trackBoundary first)");
    }
    try
    {
        series_ = FlowSeries::fromZones(DatTable::read(zones), smoothing);
    }
    catch (Error& e)
    {
        throw e.at(zones.string());
    }
}


std::vector<BulkingModels::Result> BulkingModels::run() const
{
    std::vector<Result> results;
    const double target = series_.maxObservedErosion();
    for (const std::string& name : models_)
    {
        const std::string coeffsName = name + "Coeffs";
        const Dictionary coeffs = bulking_.isDict(coeffsName) ? bulking_.subDict(coeffsName) : bulking_;
        Result r;
        r.name = name;
        r.law = ErosionLaw::New(name, coeffs, d43_);
        const std::vector<std::string> parameters = r.law->parameterNames();
        std::string fit = parameters.front();
        if (bulking_.isDict(coeffsName))
        {
            std::vector<std::string> choices = parameters;
            choices.push_back("none");
            fit = coeffs.lookupChoiceOrDefault("fit", choices, fit);
        }
        r.debulking = DebulkingTerm::read(bulking_, coeffs);
        if (fit != "none") r.calibration = calibrateToMaxDepth(*r.law, series_, fit, target, r.debulking);
        r.prediction = predictBedLevel(*r.law, series_, r.debulking);
        r.errors = predictionErrors(r.prediction, series_);
        results.push_back(std::move(r));
    }

    // bedLevel.dat
    std::vector<DatColumn> columns{{"time", "s"}, {"observedBedLevel", "m"}, {"observedErosionDepth", "m"}};
    for (const Result& r : results) columns.push_back({r.name + "BedLevel", "m"});
    DatTable bed(columns);
    std::ostringstream comment;
    comment << std::setprecision(9) << "initialBedLevel " << series_.initialBedLevel << " [m]";
    bed.addComment(comment.str());
    bed.addComment("bed level = initialBedLevel - erosion depth; predictions integrate each law's"
                   " erosion rate driven by trackBoundary's flowVelocity and flowThickness");
    for (const Result& r : results)
    {
        if (r.debulking.absent()) continue;
        std::ostringstream line;
        line << std::setprecision(9) << r.name << " debulkingRate " << r.debulking.rate() << " [1/s]";
        bed.addComment(line.str());
    }
    for (std::size_t i = 0; i < series_.size(); ++i)
    {
        const double observed = series_.observedErosion.empty() ? std::nan("") : series_.observedErosion[i];
        std::vector<double> row{series_.time[i], series_.initialBedLevel - observed, observed};
        for (const Result& r : results) row.push_back(r.prediction.bedLevel[i]);
        bed.addRow(row);
    }
    const fs::path out = outputDir();
    bed.write(out / "bedLevel.dat");

    // errors.dat: one line per law (words and numbers, so written by hand)
    std::ostringstream errors;
    errors << std::setprecision(7)
           << "# bulkingModels: erosion laws calibrated to the observed maximum erosion depth "
           << target << " [m]\n"
           << "# law parameter value units fitted converged predictedMaxDepth [m] rmsError [m] maxDepthError [m]\n";
    for (const Result& r : results)
    {
        const std::string p = r.calibration ? r.calibration->parameter : r.law->parameterNames().front();
        errors << r.name << ' ' << p << ' ' << r.law->parameter(p) << ' ' << r.law->parameterUnits(p) << ' '
               << (r.calibration ? 1 : 0) << ' ' << (r.calibration && r.calibration->converged ? 1 : 0) << ' '
               << r.prediction.maxErosionDepth << ' ' << r.errors.rms << ' ' << r.errors.maxDepthError << '\n';
    }
    atomicWriteText(out / "errors.dat", errors.str());
    atomicWriteText(out / "bulkingModels.gp", bulkingPlotScript(models_, series_.initialBedLevel));
    return results;
}


std::string bulkingPlotScript(const std::vector<std::string>& laws, double initialBedLevel)
{
    static const char* colours[] = {"#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"};
    std::ostringstream s;
    s << std::setprecision(9)
      << "# bulkingModels: observed flow-substrate boundary against the erosion laws (paper Fig 10).\n"
      << "# Run in this folder: gnuplot bulkingModels.gp\n"
      << "bed = " << initialBedLevel*1e3 << "   # initial bed level [mm]\n"
      << "set terminal pngcairo size 1000,500 enhanced font ',11'\n"
      << "set output 'bulkingModels.png'\n"
      << "set xlabel 'time [s]'\n"
      << "set ylabel 'bed level above the flume base [mm]'\n"
      << "set key outside right top\n"
      << "set grid\n"
      << "plot 'bedLevel.dat' using 1:($2*1e3) with lines lc rgb 'blue' lw 2.5 title 'observed'";
    for (std::size_t k = 0; k < laws.size(); ++k)
    {
        s << ", \\\n     'bedLevel.dat' using 1:($" << 4 + k << "*1e3) with lines dt 3 lw 2.5 lc rgb '"
          << colours[k % 6] << "' title '" << laws[k] << "'";
    }
    s << ", \\\n     bed with lines dt 2 lc rgb 'black' title 'initial bed level'\n";
    return s.str();
}

} // namespace gf
