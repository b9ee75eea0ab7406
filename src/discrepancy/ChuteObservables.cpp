/*---------------------------------------------------------------------------*\
Description
    gf::ChuteObservables (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/ChuteObservables.hpp"

#include "caseDict/Error.hpp"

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
    o.u = table.column(velocityColumn);
    o.T = table.column(temperatureColumn);
    o.flowHeight = commentNumber(table, "flowHeight");
    o.surfaceVelocity = commentNumber(table, "surfaceVelocity");

    if (std::isnan(o.flowHeight) || std::isnan(o.surfaceVelocity))
    {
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
        if (std::isnan(o.flowHeight)) o.flowHeight = o.z[top] + 0.5*binHeight;
        if (std::isnan(o.surfaceVelocity)) o.surfaceVelocity = o.u[top];
    }
    return o;
}

} // namespace gf
