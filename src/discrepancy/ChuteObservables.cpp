/*---------------------------------------------------------------------------*\
Description
    gf::ChuteObservables (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/ChuteObservables.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

//- First number of a "# key value [units]" comment, NaN when absent
double commentNumber(const DatTable& table, const std::string& key)
{
    const std::string text = table.commentValue(key);
    if (text.empty())
    {
        return std::nan("");
    }
    std::istringstream in(text);
    double value = std::nan("");
    in >> value;
    return value;
}

} // namespace


ChuteObservables ChuteObservables::fromTable
(
    const DatTable& table,
    const std::string& velocityColumn,
    const std::string& temperatureColumn
)
{
    ChuteObservables o;
    o.z = table.column("z");
    // granularProfiles tables: heights above the top of their own rough base, so that
    // cases with another particle draw (another baseTop) are compared bin by bin
    const double d43 = commentNumber(table, "d43");
    if (table.hasColumn("zD43") && std::isfinite(d43))
    {
        o.z = table.column("zD43");
        for (double& z : o.z) z *= d43;
    }
    o.u = table.column(velocityColumn);
    o.T = table.column(temperatureColumn);
    if (table.hasColumn("phi")) o.phi = table.column("phi");
    o.holdup = commentNumber(table, "holdup");
    o.flowHeight = commentNumber(table, "flowHeight");
    o.surfaceVelocity = commentNumber(table, "surfaceVelocity");
    if (!std::isnan(o.flowHeight) && !std::isnan(o.surfaceVelocity)) return o;

    int top = -1;
    for (std::size_t k = 0; k < o.z.size(); ++k)
    {
        if (std::isfinite(o.u[k])) top = int(k);
    }
    if (top < 0)
    {
        throw Error("profile table has no bin with a velocity");
    }
    const double binHeight = o.z.size() > 1 ? o.z[1] - o.z[0] : 2.0*o.z[0];
    double height = o.z[top] + 0.5*binHeight;
    if (table.hasColumn("samples"))
    {
        height = occupancyHeight(o.z, table.column("samples"), binHeight);
    }
    if (std::isnan(o.flowHeight)) o.flowHeight = height;
    if (std::isnan(o.surfaceVelocity))
    {
        o.surfaceVelocity = table.hasColumn("samples")
            ? valueAt(o.z, o.u, o.flowHeight - 0.5*binHeight) : o.u[top];
    }
    return o;
}


double ChuteObservables::occupancyHeight
(
    const std::vector<double>& z, const std::vector<double>& samples, double binHeight
)
{
    // the bulk level: the median of the lower half of the bins with samples
    std::vector<double> lower;
    std::size_t last = 0;
    for (std::size_t k = 0; k < z.size(); ++k)
    {
        if (samples[k] > 0.0) last = k;
    }
    for (std::size_t k = 0; k <= last/2; ++k) lower.push_back(samples[k]);
    std::nth_element(lower.begin(), lower.begin() + lower.size()/2, lower.end());
    const double half = 0.5*lower[lower.size()/2];
    if (!(half > 0.0))
    {
        throw Error("profile table has no samples to find the flow height from");
    }
    // the highest crossing of half the bulk level, between bin centres
    for (std::size_t k = last + 1; k-- > 1;)
    {
        if (samples[k - 1] >= half && samples[k] < half)
        {
            return z[k - 1] + (samples[k - 1] - half)/(samples[k - 1] - samples[k])*(z[k] - z[k - 1]);
        }
    }
    return z[last] + 0.5*binHeight;
}


double ChuteObservables::valueAt(const std::vector<double>& z, const std::vector<double>& f, double zq)
{
    std::size_t lo = z.size(), hi = z.size();
    for (std::size_t k = 0; k < z.size(); ++k)
    {
        if (!std::isfinite(f[k])) continue;
        if (z[k] <= zq) lo = k;
        else if (hi == z.size()) hi = k;
    }
    if (lo == z.size() && hi == z.size()) return std::nan("");
    if (lo == z.size()) return f[hi];
    if (hi == z.size()) return f[lo];
    const double w = (zq - z[lo])/(z[hi] - z[lo]);
    return (1.0 - w)*f[lo] + w*f[hi];
}


namespace
{
//- views may end at different bins (a table stops at its last bin with data): the longest
//  sets the bins
std::size_t longestView(const std::vector<ChuteObservables>& views)
{
    if (views.empty())
    {
        throw Error("no profiles to average");
    }
    std::size_t longest = 0;
    for (std::size_t v = 1; v < views.size(); ++v)
    {
        if (views[v].z.size() > views[longest].z.size()) longest = v;
    }
    return longest;
}
} // namespace


void ChuteObservables::requireSameBins(const std::vector<ChuteObservables>& views)
{
    const std::vector<double>& z = views[longestView(views)].z;
    const double binHeight = z.size() > 1 ? z[1] - z[0] : z.size() == 1 ? 2.0*z[0] : 0.0;   // none: a trace
    for (const ChuteObservables& view : views)
    {
        for (std::size_t k = 0; k < view.z.size(); ++k)
        {
            if (std::abs(view.z[k] - z[k]) > 0.01*binHeight)
            {
                throw Error("profiles of different views have different bins (bin "
                            + std::to_string(k) + " at z = " + std::to_string(view.z[k]) + " and "
                            + std::to_string(z[k]) + " m)");
            }
        }
    }
}


ChuteObservables ChuteObservables::mean(const std::vector<ChuteObservables>& views)
{
    requireSameBins(views);
    // a bin missing from a view that ends lower has no data (NaN) in the mean
    ChuteObservables m;
    m.z = views[longestView(views)].z;
    const std::size_t bins = m.z.size();
    m.u.assign(bins, 0.0);
    m.T.assign(bins, 0.0);
    const bool phi = std::all_of(views.begin(), views.end(),
                                 [](const ChuteObservables& v) { return !v.phi.empty(); });
    if (phi) m.phi.assign(bins, 0.0);
    m.holdup = 0.0;
    const double n = double(views.size());
    for (const ChuteObservables& view : views)
    {
        for (std::size_t k = 0; k < bins; ++k)
        {
            m.u[k] += (k < view.z.size() ? view.u[k] : std::nan(""))/n;
            m.T[k] += (k < view.z.size() ? view.T[k] : std::nan(""))/n;
            if (phi) m.phi[k] += (k < view.phi.size() ? view.phi[k] : std::nan(""))/n;
        }
        m.holdup += view.holdup/n;   // NaN unless every view has it
        m.flowHeight += view.flowHeight/n;
        m.surfaceVelocity += view.surfaceVelocity/n;
    }
    m.traceTime = views.front().traceTime;
    m.erosionDepth.assign(m.traceTime.size(), 0.0);
    for (const ChuteObservables& view : views)
    {
        if (view.traceTime != m.traceTime)
        {
            throw Error("boundary traces of different views have different times");
        }
        for (std::size_t i = 0; i < m.traceTime.size(); ++i) m.erosionDepth[i] += view.erosionDepth[i]/n;
    }
    // the cross-slope profile: only when every view has it, on the same bins
    if (std::all_of(views.begin(), views.end(), [](const ChuteObservables& v) { return !v.crossY.empty(); }))
    {
        m.crossY = views.front().crossY;
        m.crossU.assign(m.crossY.size(), 0.0);
        const double width = m.crossY.size() > 1 ? m.crossY[1] - m.crossY[0] : 2.0*m.crossY[0];
        for (const ChuteObservables& view : views)
        {
            if (view.crossY.size() != m.crossY.size()
             || std::abs(view.crossY.back() - m.crossY.back()) > 0.01*width)
            {
                throw Error("cross-slope profiles (crossSlope.dat) of different views have different bins");
            }
            for (std::size_t k = 0; k < m.crossY.size(); ++k) m.crossU[k] += view.crossU[k]/n;
        }
    }
    return m;
}


ChuteObservables ChuteObservables::fromFile
(
    const std::filesystem::path& path, const std::string& velocityColumn, const std::string& temperatureColumn
)
{
    ChuteObservables o = fromTable(DatTable::read(path), velocityColumn, temperatureColumn);
    const std::filesystem::path cross = path.parent_path() / "crossSlope.dat";
    if (std::filesystem::exists(cross))
    {
        const DatTable t = DatTable::read(cross);
        if (!t.hasColumn("yWall") || !t.hasColumn("u"))
        {
            throw Error("a cross-slope profile needs the columns yWall [m] and u [m/s]").at(cross.string());
        }
        o.crossY = t.column("yWall");
        o.crossU = t.column("u");
    }
    return o;
}

} // namespace gf
