#include "profiles/ProfileTables.hpp"

#include "caseDict/Error.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace gf
{

namespace
{

const std::vector<DatColumn> demColumns
{
    {"z", "m"}, {"zD43", ""}, {"samples", ""}, {"vx", "m/s"}, {"vy", "m/s"}, {"vz", "m/s"},
    {"varX", "m^2/s^2"}, {"varY", "m^2/s^2"}, {"varZ", "m^2/s^2"},
    {"T2D", "m^2/s^2"}, {"T3D", "m^2/s^2"}, {"solidFraction", ""}
};

std::vector<DatColumn> pivColumns(bool corrected)
{
    std::vector<DatColumn> c
    {
        {"z", "m"}, {"zD43", ""}, {"samples", ""}, {"u", "m/s"}, {"w", "m/s"},
        {"varU", "m^2/s^2"}, {"varW", "m^2/s^2"}, {"T", "m^2/s^2"},
        {"uPx", "px/frame"}, {"wPx", "px/frame"}, {"varUPx", "px^2/frame^2"},
        {"varWPx", "px^2/frame^2"}, {"TPx", "px^2/frame^2"}
    };
    if (corrected) c.push_back({"Tcorrected", "m^2/s^2"});
    return c;
}

int indexIn(const std::vector<DatColumn>& columns, const std::string& name)
{
    for (std::size_t k = 0; k < columns.size(); ++k)
    {
        if (columns[k].name == name) return int(k) + 1;
    }
    throw Error("no column '" + name + "' in a granularProfiles table");
}

std::string quoted(const std::string& s)
{
    return "'" + s + "'";
}

const char* const plotHeader =
    "# gnuplot script written by granularProfiles; restyle freely and rerun: gnuplot %s\n"
    "set terminal pngcairo size %s font 'Sans,10'\n"
    "set output '%s'\n"
    "set datafile missing 'nan'\n"
    "set grid\n"
    "set key top left\n";

std::string header(const std::string& script, const std::string& size, const std::string& png)
{
    char buffer[1024];
    std::snprintf(buffer, sizeof buffer, plotHeader, script.c_str(), size.c_str(), png.c_str());
    return buffer;
}

} // namespace


int ProfileTables::lastFilledBin(const Profile& p)
{
    for (int i = int(p.size()) - 1; i >= 0; --i)
    {
        if (p.samples[i] > 0) return i;
    }
    return -1;
}


double ProfileTables::surfaceVelocity(const Profile& p, double flowHeight)
{
    if (!std::isfinite(flowHeight)) return NAN;
    const double deepest = flowHeight - surfaceBins*p.bins.binHeight();
    double sum = 0, weight = 0;
    for (int i = 0; i < int(p.size()); ++i)
    {
        const double centre = p.bins.centreAboveBase(i);
        if (centre >= deepest && centre < flowHeight && p.weight[i] > 0 && std::isfinite(p.meanX[i]))
        {
            sum += p.weight[i]*p.meanX[i];
            weight += p.weight[i];
        }
    }
    return weight > 0 ? sum/weight : NAN;
}


int ProfileTables::column(const DatTable& t, const std::string& name)
{
    return indexIn(t.columns(), name);
}


DatTable ProfileTables::demTable(const Profile& p, double d43)
{
    DatTable t(demColumns);
    for (int i = 0; i <= lastFilledBin(p); ++i)
    {
        t.addRow({p.bins.centre(i), p.bins.centreAboveBase(i)/d43, p.samples[i],
                  p.meanX[i], p.meanY[i], p.meanZ[i], p.varX[i], p.varY[i], p.varZ[i],
                  p.T2D[i], p.T3D[i], p.solidFraction[i]});
    }
    return t;
}


DatTable ProfileTables::pivTable
(
    const Profile& p, double d43, double toSI, const std::optional<double>& k,
    const std::optional<PivSurfaceLayer>& layer
)
{
    std::vector<DatColumn> columns = pivColumns(k.has_value());
    if (layer) columns.push_back({"surfaceLayer", ""});
    DatTable t(columns);
    const double toSI2 = toSI*toSI;
    for (int i = 0; i <= lastFilledBin(p); ++i)
    {
        std::vector<double> row
        {
            p.bins.centre(i), p.bins.centreAboveBase(i)/d43, p.samples[i],
            p.meanX[i]*toSI, p.meanZ[i]*toSI, p.varX[i]*toSI2, p.varZ[i]*toSI2, p.T2D[i]*toSI2,
            p.meanX[i], p.meanZ[i], p.varX[i], p.varZ[i], p.T2D[i]
        };
        const bool surface = layer && layer->contains(p.bins.centre(i), p.meanX[i]);
        if (k) row.push_back(surface ? NAN : *k*p.T2D[i]*toSI2);
        if (layer) row.push_back(surface ? 1.0 : 0.0);
        t.addRow(row);
    }
    return t;
}


std::string ProfileTables::transientText
(
    const TransientProfiles& maps, double d43, double toSI,
    const std::vector<std::string>& comments, const std::optional<double>& k
)
{
    std::ostringstream out;
    for (const std::string& c : comments) out << "# " << c << "\n";
    out << "# t [s] z [m] zD43 [] u [m/s] w [m/s] T [m^2/s^2] columnSamples [] regionSamples []"
        << (k ? " Tcorrected [m^2/s^2]" : "") << "\n";
    out << std::setprecision(8);
    const HeightBins& bins = maps.bins();
    auto put = [&out](double v) { if (std::isnan(v)) out << " nan"; else out << ' ' << v; };
    for (std::size_t f = 0; f < maps.times().size(); ++f)
    {
        for (int i = 0; i < bins.size(); ++i)
        {
            out << maps.times()[f];
            put(bins.centre(i));
            put(bins.centreAboveBase(i)/d43);
            put(maps.meanX()[f][i]*toSI);
            put(maps.meanZ()[f][i]*toSI);
            put(maps.temperature()[f][i]*toSI*toSI);
            put(maps.columnSamples()[f][i]);
            put(maps.regionSamples()[f][i]);
            if (k) put(*k*maps.temperature()[f][i]*toSI*toSI);
            out << "\n";
        }
        out << "\n";
    }
    return out.str();
}


std::string ProfileTables::demPlot
(
    const std::vector<std::string>& files, const std::vector<std::string>& titles,
    const std::string& png
)
{
    std::ostringstream s;
    s << header("profiles.gp", "1600,450", png);
    s << "set multiplot layout 1,4 title 'DEM truth (eqs 1-2): whole domain and near-wall slices'\n"
         "set ylabel 'height above base [d43]'\n";
    const int z = indexIn(demColumns, "zD43");
    struct Panel { const char* column; const char* label; };
    const Panel panels[] =
    {
        {"vx", "mean v_x [m/s]"}, {"T2D", "T_{2D} [m^2/s^2]"}, {"T3D", "T_{3D} [m^2/s^2]"},
        {"varZ", "var v_z [m^2/s^2]"}
    };
    for (const Panel& panel : panels)
    {
        // small numbers have long tick labels: slant them so they do not run together
        s << (panel.column == std::string("vx") ? "set xtics norotate\n"
                                                : "set xtics rotate by 30 right\n");
        s << "set xlabel '" << panel.label << "'\nplot ";
        for (std::size_t k = 0; k < files.size(); ++k)
        {
            s << (k ? ", \\\n     " : "") << quoted(files[k]) << " using "
              << indexIn(demColumns, panel.column) << ":" << z << " with linespoints dt "
              << (k + 1) << " pt 7 ps 0.5 title " << quoted(titles[k]);
        }
        s << "\n";
    }
    s << "unset multiplot\n";
    return s.str();
}


std::string ProfileTables::pivPlot
(
    const std::string& pivFile, const std::string& demFile, bool corrected,
    const std::string& png, const std::string& view
)
{
    const auto piv = pivColumns(corrected);
    const int z = indexIn(piv, "zD43");
    const int zDem = indexIn(demColumns, "zD43");
    std::ostringstream s;
    s << header("profiles.gp", "1300,450", png);
    s << "set multiplot layout 1,3 title 'PIV " << view << " (eqs 3-4)"
      << (demFile.empty() ? "" : " and DEM truth of the same slice") << "'\n"
         "set ylabel 'height above base [d43]'\n";
    auto demLine = [&](const char* column)
    {
        if (demFile.empty()) return std::string();
        std::ostringstream l;
        l << ", \\\n     " << quoted(demFile) << " using " << indexIn(demColumns, column) << ":"
          << zDem << " with lines lw 2 title 'DEM " << column << "', \\\n     "
          << quoted(demFile) << " using (1.2*$" << indexIn(demColumns, column) << "):" << zDem
          << " with lines dt 2 lc rgb 'red' title '+20 %', \\\n     " << quoted(demFile)
          << " using (0.8*$" << indexIn(demColumns, column) << "):" << zDem
          << " with lines dt 2 lc rgb 'red' notitle";
        return l.str();
    };
    s << "set xlabel 'mean velocity [m/s]'\nplot " << quoted(pivFile) << " using "
      << indexIn(piv, "u") << ":" << z << " with points pt 7 title 'PIV u'" << demLine("vx") << "\n";
    s << "set xtics rotate by 30 right\n";
    s << "set xlabel 'T [m^2/s^2]'\nplot " << quoted(pivFile) << " using " << indexIn(piv, "T")
      << ":" << z << " with points pt 7 title 'T_{PIV}'";
    if (corrected)
    {
        s << ", \\\n     " << quoted(pivFile) << " using " << indexIn(piv, "Tcorrected") << ":" << z
          << " with points pt 6 title 'k T_{PIV}'";
    }
    s << demLine("T2D") << "\n";
    s << "set xlabel 'variance [m^2/s^2]'\nplot " << quoted(pivFile) << " using "
      << indexIn(piv, "varU") << ":" << z << " with points pt 7 title 'var u', \\\n     "
      << quoted(pivFile) << " using " << indexIn(piv, "varW") << ":" << z
      << " with points pt 5 title 'var w'" << demLine("varX") << "\n";
    s << "unset multiplot\n";
    return s.str();
}


std::string ProfileTables::transientPlot
(
    const std::string& file, const std::string& png, const std::string& title
)
{
    std::ostringstream s;
    s << header("transient.gp", "1300,500", png);
    // an image needs every point of its grid: a bin without grains (nan) must stay a point (the
    // ternary makes it 1/0, a blank pixel), not be skipped as missing ("Unexpected line of data
    // in matrix" where the flow's top bins come and go, as in every DEM record)
    s << "unset datafile missing\n";
    s << "set multiplot layout 1,2 title '" << title << "'\n"
         "set xlabel 'time [s]'\nset ylabel 'height above base [d43]'\n"
         "set logscale cb\nset palette rgb 33,13,10\n"
         "set cblabel 'u [m/s]'\n"
         "plot " << quoted(file) << " using 1:3:($4 > 0 ? $4 : 1/0) with image notitle\n"
         "set cblabel 'T [m^2/s^2]'\n"
         "plot " << quoted(file) << " using 1:3:($6 > 0 ? $6 : 1/0) with image notitle\n"
         "unset multiplot\n";
    return s.str();
}

} // namespace gf
