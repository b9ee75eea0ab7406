/*---------------------------------------------------------------------------*\
Description
    gf::ContinuumModel (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/ContinuumModel.hpp"

#include "caseDict/Error.hpp"

namespace gf
{

ContinuumModel::ContinuumModel(MuIProperties baseline, MuINumerics numerics)
:
    baseline_(baseline), solver_(numerics)
{}


std::string ContinuumModel::keyword(const std::string& key)
{
    const std::string prefix = "constant/muIProperties/";
    if (key.rfind(prefix, 0) == 0) return key.substr(prefix.size());
    if (key.find('/') == std::string::npos) return key;
    throw Error("parameter '" + key + "' is not an entry of constant/muIProperties,"
                " the only dictionary of a muIChuteFoam model");
}


double ContinuumModel::baseline(const std::string& key) const
{
    return baseline_.get(keyword(key));
}


ChuteObservables ContinuumModel::observables(const MuIChuteSolution& s)
{
    ChuteObservables o;
    o.z = s.binZ;
    o.u = s.binU;
    o.T = s.binT;
    o.flowHeight = s.flowHeight;
    o.surfaceVelocity = s.surfaceVelocity;
    o.pointZ = s.z;
    o.pointU = s.u;
    o.pointT = s.T;
    o.pointPhi = s.solidFraction;
    o.holdup = s.holdup;
    return o;
}


ChuteObservables ContinuumModel::evaluate(const ParameterValues& values)
{
    MuIProperties p = baseline_;
    for (const auto& [key, value] : values) p.set(keyword(key), value);
    return observables(solver_.solve(p));
}

} // namespace gf
