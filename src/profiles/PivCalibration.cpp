#include "profiles/PivCalibration.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/Application.hpp"
#include "caseTree/PivSetup.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace gf
{

namespace
{

double binHeightOf(const DatTable& t, const fs::path& file)
{
    std::istringstream in(t.commentValue("binHeight"));
    double h;
    if (!(in >> h) || !(h > 0))
    {
        throw Error("no '# binHeight h [m]' line: not a granularProfiles table").at(file.string());
    }
    return h;
}

std::string number(double v, int precision = 6)
{
    std::ostringstream s;
    s << std::setprecision(precision) << v;
    return s.str();
}

} // namespace


void PivCalibration::addCase(const fs::path& caseDir)
{
    const fs::path root = caseDir/"postProcessing"/"granularProfiles";
    if (!fs::is_directory(root))
    {
        throw Error("no granularProfiles output (run granularProfiles -source dem and -source piv)")
            .at(root.lexically_normal().string());
    }
    const int index = int(cases.size());
    cases.push_back(caseDir.lexically_normal().string());
    std::vector<std::string> views;
    for (const auto& e : fs::directory_iterator(root))
    {
        const std::string name = e.path().filename().string();
        if (e.is_directory() && name.rfind("piv", 0) == 0 && name.size() > 3
         && fs::exists(e.path()/"profiles.dat"))
        {
            views.push_back(name.substr(3));
        }
    }
    std::sort(views.begin(), views.end());
    if (views.empty())
    {
        throw Error("no PIV profiles (pivSV1/profiles.dat ...): run granularProfiles -source piv")
            .at(root.lexically_normal().string());
    }
    for (const std::string& view : views)
    {
        const fs::path dem = root/("dem" + view)/"profiles.dat";
        if (!fs::exists(dem))
        {
            throw Error("no DEM profiles of the slice view " + view + " sees: run "
                        "granularProfiles -source dem").at(dem.lexically_normal().string());
        }
        addTables(index, view, dem, root/("piv" + view)/"profiles.dat");
        const fs::path setup = caseDir/"piv"/view/"pivSetup";
        if (fs::exists(setup))
        {
            setups.push_back({cases.back() + " " + view, PivSetup::read(setup.lexically_normal().string())});
        }
    }
}


std::vector<std::string> PivCalibration::setupMismatches() const
{
    std::vector<std::string> out;
    for (std::size_t k = 1; k < setups.size(); ++k)
    {
        for (const std::string& m : setups[k].second.mismatches(setups.front().second, setups[k].first,
                                                                 setups.front().first))
        {
            out.push_back(m);
        }
    }
    return out;
}


int PivCalibration::addTables
(
    int caseIndex, const std::string& view, const fs::path& demFile, const fs::path& pivFile
)
{
    const DatTable dem = DatTable::read(demFile);
    const DatTable piv = DatTable::read(pivFile);
    const double hDem = binHeightOf(dem, demFile), hPiv = binHeightOf(piv, pivFile);
    const std::string demName = demFile.lexically_normal().string();
    const std::string pivName = pivFile.lexically_normal().string();
    if (std::abs(hDem - hPiv) > 1e-6*hDem)
    {
        throw Error("mismatched bin heights: " + number(hDem) + " m in " + demName + " but "
                    + number(hPiv) + " m in " + pivName + " (rerun both with the same binHeight)")
            .at(pivName);
    }
    const auto zDem = dem.column("z"), zPiv = piv.column("z");
    const auto zD43 = piv.column("zD43");
    const auto vDem = dem.column("vx"), tDem = dem.column("T2D");
    const auto solid = dem.column("solidFraction");
    const auto vPiv = piv.column("u"), tPiv = piv.column("T");
    const bool variances = dem.hasColumn("varX") && piv.hasColumn("varU");
    const auto varDem = variances ? dem.column("varX") : std::vector<double>();
    const auto varPiv = variances ? piv.column("varU") : std::vector<double>();
    const auto surface = piv.hasColumn("surfaceLayer") ? piv.column("surfaceLayer")
                                                       : std::vector<double>(zPiv.size(), 0.0);
    int added = 0;
    for (std::size_t i = 0; i < zPiv.size(); ++i)
    {
        // the DEM bin with the same centre; bins that do not line up are an error
        const double offset = (zPiv[i] - (zDem.empty() ? 0.0 : zDem.front()))/hDem;
        const long j = std::lround(offset);
        if (std::abs(offset - j) > 1e-3)
        {
            throw Error("mismatched bin heights: PIV bin at z = " + number(zPiv[i]) + " m of "
                        + pivName + " does not line up with the bins of " + demName
                        + " (different baseTop?)").at(pivName);
        }
        if (j < 0 || j >= long(zDem.size()))
        {
            ++skippedBins;
            continue;
        }
        Pair p{caseIndex, view, zD43[i], vDem[j], vPiv[i], tDem[j], tPiv[i]};
        if (variances)
        {
            p.demVariance = varDem[j];
            p.pivVariance = varPiv[i];
        }
        const bool finite = std::isfinite(p.demVelocity) && std::isfinite(p.pivVelocity)
                         && std::isfinite(p.demTemperature) && std::isfinite(p.pivTemperature);
        if (!finite || !(solid[j] >= minSolidFraction))
        {
            ++skippedBins;
            continue;
        }
        if (surface[i] > 0.5 && !keepSurfaceLayer)
        {
            ++surfaceBins;
            continue;
        }
        pairs.push_back(p);
        ++added;
    }
    return added;
}


void PivCalibration::fit()
{
    if (pairs.size() < 2)
    {
        throw Error("only " + std::to_string(pairs.size()) + " usable (DEM, PIV) bin pairs: "
                    "too few to calibrate (" + std::to_string(skippedBins) + " skipped)");
    }
    std::vector<double> uPiv, uDem, tPiv, tDem, varPiv, varDem;
    int withVariance = 0;
    for (const Pair& p : pairs)
    {
        uPiv.push_back(p.pivVelocity);
        uDem.push_back(p.demVelocity);
        tPiv.push_back(p.pivTemperature);
        tDem.push_back(p.demTemperature);
        varPiv.push_back(p.pivVariance);
        varDem.push_back(p.demVariance);
        if (std::isfinite(p.pivVariance) && std::isfinite(p.demVariance)) ++withVariance;
    }
    velocity = OriginFit::fit(uPiv, uDem);
    OriginFit::bootstrap(uPiv, uDem, velocity, resamples, seed);
    temperature = OriginFit::fit(tPiv, tDem);
    OriginFit::bootstrap(tPiv, tDem, temperature, resamples, seed);
    variance = OriginFit();
    variance.slope = NAN;
    if (withVariance >= 2)
    {
        variance = OriginFit::fit(varPiv, varDem);
        OriginFit::bootstrap(varPiv, varDem, variance, resamples, seed);
    }
}


std::string PivCalibration::dictionaryText() const
{
    std::ostringstream s;
    s << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
         "  " << versionString() << "\n"
         "\\*---------------------------------------------------------------------------*/\n"
         "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n"
         "    object      pivCalibration;\n}\n"
         "// Written by calibratePIV: fits through the origin over every height bin of\n"
         "// every view of the cases below (paper §3.2.2; the paper's own values are\n"
         "// velocity 0.994, R2 0.999; k 1.344, R2 0.992, 96.2 % within 20 %, 79.75 % within 10 %).\n"
         "// R2 is the uncentred R2 of a fit through the origin: 1 - SSres/sum(y^2).\n\n";
    s << "temperatureFactor   " << number(temperature.slope) << ";   // k in T_DEM2D = k T_PIV\n";
    s << "temperatureInterval (" << number(temperature.ciLow) << " " << number(temperature.ciHigh)
      << ");   // bootstrap 95 % (" << resamples << " resamples)\n";
    s << "temperatureR2       " << number(temperature.r2) << ";\n";
    s << "temperatureR2Centred " << number(temperature.r2Centred) << ";\n";
    s << "temperatureWithin10 " << number(100*temperature.within10, 4) << ";   // % of points\n";
    s << "temperatureWithin20 " << number(100*temperature.within20, 4) << ";\n";
    if (std::isfinite(variance.slope))
    {
        s << "varianceFactor      " << number(variance.slope)
          << ";   // c in varX_DEM = c varU_PIV (downslope velocity variance)\n";
        s << "varianceInterval    (" << number(variance.ciLow) << " " << number(variance.ciHigh)
          << ");\n";
        s << "varianceR2          " << number(variance.r2) << ";\n";
    }
    s << "velocityFactor      " << number(velocity.slope) << ";   // a in v_DEM = a v_PIV\n";
    s << "velocityInterval    (" << number(velocity.ciLow) << " " << number(velocity.ciHigh) << ");\n";
    s << "velocityR2          " << number(velocity.r2) << ";\n";
    s << "velocityWithin10    " << number(100*velocity.within10, 4) << ";\n";
    s << "velocityWithin20    " << number(100*velocity.within20, 4) << ";\n";
    s << "points              " << pairs.size() << ";\n";
    s << "skippedBins         " << skippedBins << ";\n";
    s << "minSolidFraction    " << minSolidFraction << ";\n";
    s << "surfaceBins         " << surfaceBins << ";   // PIV's surface layer, "
      << (keepSurfaceLayer ? "kept (-keepSurfaceLayer)" : "left out") << "\n";
    s << "surfaceLayer        " << (keepSurfaceLayer ? "kept" : "leftOut") << ";\n";
    s << "cases               (";
    for (std::size_t k = 0; k < cases.size(); ++k) s << (k ? " " : "") << '"' << cases[k] << '"';
    s << ");\n";
    if (!setups.empty())
    {
        // what k holds for: granularProfiles compares a view's piv/<view>/pivSetup with it
        s << "\n// The camera and PIV settings of the calibration (piv/<view>/pivSetup of "
          << setups.front().first << ")\n";
        for (const std::string& m : setupMismatches()) s << "// differs: " << m << "\n";
        s << "setup\n{\n" << setups.front().second.entriesText(4) << "}\n";
    }
    return s.str();
}


DatTable PivCalibration::pairTable() const
{
    DatTable t({{"case", ""}, {"view", ""}, {"zD43", ""}, {"velocityPIV", "m/s"},
                {"velocityDEM", "m/s"}, {"TPIV", "m^2/s^2"}, {"TDEM2D", "m^2/s^2"},
                {"TPIVcorrected", "m^2/s^2"}, {"varUPIV", "m^2/s^2"}, {"varXDEM", "m^2/s^2"}});
    t.addComment("calibratePIV: (DEM, PIV) pairs, one per height bin, view and case");
    for (std::size_t k = 0; k < cases.size(); ++k)
    {
        t.addComment("case" + std::to_string(k) + " " + cases[k]);
    }
    t.addComment("view: the number of SVn");
    t.addComment("velocityFactor " + number(velocity.slope) + " R2 " + number(velocity.r2));
    t.addComment("temperatureFactor " + number(temperature.slope) + " R2 " + number(temperature.r2));
    for (const Pair& p : pairs)
    {
        double viewNumber = NAN;
        if (p.view.size() > 2 && p.view.rfind("SV", 0) == 0)
        {
            viewNumber = std::atof(p.view.c_str() + 2);
        }
        t.addRow({double(p.caseIndex), viewNumber, p.zD43, p.pivVelocity, p.demVelocity,
                  p.pivTemperature, p.demTemperature, temperature.slope*p.pivTemperature,
                  p.pivVariance, p.demVariance});
    }
    return t;
}


std::string PivCalibration::plotScript(const std::string& file, const std::string& png) const
{
    const std::string a = number(velocity.slope), k = number(temperature.slope);
    // axes from the origin, equal on both sides, as the paper's Fig 7
    double vMax = 0, tMax = 0;
    for (const Pair& p : pairs)
    {
        vMax = std::max({vMax, p.demVelocity, p.pivVelocity});
        tMax = std::max({tMax, p.demTemperature, p.pivTemperature,
                         temperature.slope*p.pivTemperature});
    }
    const std::string vRange = "[0:" + number(1.05*vMax) + "]";
    const std::string tRange = "[0:" + number(1.05*tMax) + "]";
    std::ostringstream s;
    s << "# gnuplot script written by calibratePIV; restyle freely and rerun: gnuplot calibration.gp\n"
         "set terminal pngcairo size 1500,480 font 'Sans,10'\n"
         "set output '" << png << "'\n"
         "set datafile missing 'nan'\nset grid\nset key top left\nset size square\n"
         "set multiplot layout 1,3 title 'DEM truth against PIV of the synthetic footage (Fig 7 style)'\n"
         "set xrange " << vRange << "\nset yrange " << vRange << "\n"
         "set xlabel 'velocity_{PIV} [m/s]'\nset ylabel 'velocity_{DEM} [m/s]'\n"
         "plot '" << file << "' using 4:5 with points pt 7 ps 0.6 title 'bins', \\\n"
         "     " << a << "*x with lines lw 2 title 'v_{DEM} = " << a << " v_{PIV}, R^2 = "
      << number(velocity.r2, 4) << "'\n"
         "set xrange " << tRange << "\nset yrange " << tRange << "\n"
         "set xlabel 'T_{PIV} [m^2/s^2]'\nset ylabel 'T_{DEM,2D} [m^2/s^2]'\n"
         "plot '" << file << "' using 6:7 with points pt 7 ps 0.6 title 'bins', \\\n"
         "     " << k << "*x with lines lw 2 title 'T_{DEM} = " << k << " T_{PIV}, R^2 = "
      << number(temperature.r2, 4) << "', \\\n"
         "     x with lines dt 3 lc rgb 'black' title '1:1'\n"
         "set xlabel 'k T_{PIV} [m^2/s^2]'\nset ylabel 'T_{DEM,2D} [m^2/s^2]'\n"
         "plot '" << file << "' using 8:7 with points pt 7 ps 0.6 title 'corrected', \\\n"
         "     x with lines lw 2 title '1:1', 1.1*x with lines dt 2 lc rgb 'gray' title '10 %', \\\n"
         "     0.9*x with lines dt 2 lc rgb 'gray' notitle, 1.2*x with lines dt 2 lc rgb 'red' title '20 %', \\\n"
         "     0.8*x with lines dt 2 lc rgb 'red' notitle\n"
         "unset multiplot\n";
    return s.str();
}

} // namespace gf
