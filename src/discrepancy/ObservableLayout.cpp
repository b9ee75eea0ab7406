/*---------------------------------------------------------------------------*\
Description
    gf::ObservableLayout (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/ObservableLayout.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

namespace
{

double interpolate(const std::vector<double>& z, const std::vector<double>& f, double zq)
{
    // skip non-finite entries: interpolate between the nearest finite neighbours
    std::vector<double> zs, fs;
    for (std::size_t i = 0; i < z.size(); ++i)
    {
        if (std::isfinite(f[i])) { zs.push_back(z[i]); fs.push_back(f[i]); }
    }
    if (zs.empty())
    {
        throw Error("a model profile has no finite value");
    }
    if (zq <= zs.front()) return fs.front();
    if (zq >= zs.back()) return fs.back();
    const std::size_t i = std::upper_bound(zs.begin(), zs.end(), zq) - zs.begin();
    const double w = (zq - zs[i - 1])/(zs[i] - zs[i - 1]);
    return (1.0 - w)*fs[i - 1] + w*fs[i];
}

//- Linear interpolation in a finite, increasing point profile
double pointValue(const std::vector<double>& z, const std::vector<double>& f, double zq)
{
    if (zq <= z.front()) return f.front();
    if (zq >= z.back()) return f.back();
    const std::size_t i = std::upper_bound(z.begin(), z.end(), zq) - z.begin();
    const double w = (zq - z[i - 1])/(z[i] - z[i - 1]);
    return (1.0 - w)*f[i - 1] + w*f[i];
}

//- Mean of the point profile f over [a, b] cut at the top of the profile
double binMean(const std::vector<double>& z, const std::vector<double>& f, double a, double b)
{
    const double top = z.back();
    if (a >= top) return f.back();
    b = std::min(b, top);
    a = std::max(a, z.front());
    constexpr int samples = 32;
    double sum = 0.0;
    for (int k = 0; k < samples; ++k) sum += pointValue(z, f, a + (k + 0.5)*(b - a)/samples);
    return sum/samples;
}

} // namespace


const std::vector<std::string>& ObservableLayout::validObservables()
{
    static const std::vector<std::string> names =
        {"boundaryTrace", "crossSlope", "flowHeight", "holdup", "solidFraction", "surfaceVelocity", "temperature",
         "velocity"};
    return names;
}


ObservableLayout::ObservableLayout
(
    const std::vector<std::string>& observables, std::vector<double> binZ, std::vector<double> traceTime,
    std::vector<double> crossY
)
:
    binZ_(std::move(binZ)), traceTime_(std::move(traceTime)), crossY_(std::move(crossY))
{
    if (observables.empty())
    {
        throw Error("no observables to compare");
    }
    for (const std::string& name : observables)
    {
        const auto& valid = validObservables();
        if (std::find(valid.begin(), valid.end(), name) == valid.end())
        {
            std::string list;
            for (const std::string& v : valid) list += (list.empty() ? "" : " ") + v;
            throw Error("unknown observable '" + name + "'; valid observables: " + list);
        }
        if (has(name))
        {
            throw Error("observable '" + name + "' is listed twice");
        }
        ObservableBlock b;
        b.name = name;
        b.observable = name;
        b.begin = size_;
        b.profile = name == "velocity" || name == "temperature" || name == "solidFraction"
                 || name == "boundaryTrace" || name == "crossSlope";
        b.size = name == "boundaryTrace" ? traceTime_.size() : name == "crossSlope" ? crossY_.size()
               : b.profile ? binZ_.size() : 1;
        if (name == "crossSlope" && b.size < 2)
        {
            throw Error("profile 'crossSlope' (the surface velocity across the chute, crossSlope.dat"
                        " beside each view's profiles) needs at least 2 bins from the wall with data, has "
                        + std::to_string(b.size));
        }
        if (b.profile && name != "crossSlope" && b.size < 4)
        {
            throw Error("profile '" + name + "' needs at least 4 " + (name == "boundaryTrace"
                        ? "times" : "bins") + " with data, has " + std::to_string(b.size));
        }
        size_ += b.size;
        blocks_.push_back(b);
    }
}


ObservableLayout ObservableLayout::forMeasured
(
    const std::vector<std::string>& observables, const ChuteObservables& measured,
    double surfaceMargin
)
{
    std::vector<double> z;
    for (std::size_t k = 0; k < measured.z.size(); ++k)
    {
        if (std::isfinite(measured.u[k]) && std::isfinite(measured.T[k])
         && measured.z[k] <= measured.flowHeight - surfaceMargin)
        {
            z.push_back(measured.z[k]);
        }
    }
    std::vector<double> times;
    for (std::size_t i = 0; i < measured.traceTime.size(); ++i)
    {
        if (std::isfinite(measured.erosionDepth[i])) times.push_back(measured.traceTime[i]);
    }
    std::vector<double> crossY;
    for (std::size_t i = 0; i < measured.crossY.size(); ++i)
    {
        if (std::isfinite(measured.crossU[i])) crossY.push_back(measured.crossY[i]);
    }
    return ObservableLayout(observables, z, times, crossY);
}


bool ObservableLayout::has(const std::string& name) const
{
    return std::any_of(blocks_.begin(), blocks_.end(),
                       [&](const ObservableBlock& b) { return b.name == name; });
}


const ObservableBlock& ObservableLayout::block(const std::string& name) const
{
    for (const ObservableBlock& b : blocks_)
    {
        if (b.name == name) return b;
    }
    throw Error("observable '" + name + "' is not compared");
}


ObservableLayout ObservableLayout::combine
(
    const std::vector<std::string>& names, const std::vector<ObservableLayout>& parts
)
{
    if (parts.empty() || names.size() != parts.size())
    {
        throw Error("combine: one name per experiment layout");
    }
    if (parts.size() == 1 && names[0].empty()) return parts[0];
    ObservableLayout all = parts[0];
    all.blocks_.clear();
    all.size_ = 0;
    for (std::size_t i = 0; i < parts.size(); ++i)
    {
        if (!parts[i].parts_.empty())
        {
            throw Error("combine: experiment '" + names[i] + "' is itself combined");
        }
        if (i > 0 && (names[i].empty() || names[i].find('/') != std::string::npos
                      || std::find(names.begin(), names.begin() + long(i), names[i]) != names.begin() + long(i)))
        {
            throw Error("experiment name '" + names[i] + "': a word, distinct from the others");
        }
        for (ObservableBlock b : parts[i].blocks_)
        {
            b.name = names[i].empty() ? b.observable : names[i] + "/" + b.observable;
            b.experiment = i;
            b.begin += all.size_;
            all.blocks_.push_back(b);
        }
        all.size_ += parts[i].size_;
    }
    all.parts_ = parts;
    all.names_ = names;
    return all;
}


ObservableLayout ObservableLayout::subset(const std::vector<std::string>& blockNames) const
{
    for (const std::string& n : blockNames) block(n);   // throws for a name not compared
    if (parts_.empty()) return ObservableLayout(blockNames, binZ_, traceTime_, crossY_);
    std::vector<std::string> names;
    std::vector<ObservableLayout> parts;
    for (std::size_t i = 0; i < parts_.size(); ++i)
    {
        std::vector<std::string> observables;
        for (const ObservableBlock& b : blocks_)
        {
            if (b.experiment == i && std::find(blockNames.begin(), blockNames.end(), b.name) != blockNames.end())
            {
                observables.push_back(b.observable);
            }
        }
        if (observables.empty()) continue;
        names.push_back(names_[i]);
        parts.push_back(ObservableLayout(observables, parts_[i].binZ_, parts_[i].traceTime_,
                                         parts_[i].crossY_));
    }
    if (parts.empty()) throw Error("subset: no block");
    return combine(names, parts);
}


Eigen::VectorXd ObservableLayout::stack(const std::vector<ChuteObservables>& o) const
{
    if (o.size() != experiments())
    {
        throw Error("observables of " + std::to_string(o.size()) + " experiments for a layout of "
                    + std::to_string(experiments()));
    }
    if (parts_.empty()) return stack(o[0]);
    Eigen::VectorXd v(size_);
    Eigen::Index at = 0;
    for (std::size_t i = 0; i < parts_.size(); ++i)
    {
        v.segment(at, Eigen::Index(parts_[i].size_)) = parts_[i].stack(o[i]);
        at += Eigen::Index(parts_[i].size_);
    }
    return v;
}


ChuteObservables ObservableLayout::unstack(const Eigen::VectorXd& v) const
{
    if (!parts_.empty())
    {
        throw Error("unstack: a combined layout holds several experiments; unstack each");
    }
    ChuteObservables o;
    o.z = binZ_;
    o.u.assign(o.z.size(), 0.0);
    o.T.assign(o.z.size(), 0.0);
    for (const ObservableBlock& b : blocks_)
    {
        if (b.name == "boundaryTrace")
        {
            o.traceTime = traceTime_;
            o.erosionDepth.assign(b.size, 0.0);
        }
        if (b.name == "crossSlope")
        {
            o.crossY = crossY_;
            o.crossU.assign(b.size, 0.0);
        }
        for (std::size_t k = 0; k < b.size; ++k)
        {
            const double x = v(Eigen::Index(b.begin + k));
            if (b.name == "velocity") o.u[k] = x;
            else if (b.name == "temperature") o.T[k] = x;
            else if (b.name == "flowHeight") o.flowHeight = x;
            else if (b.name == "surfaceVelocity") o.surfaceVelocity = x;
            else if (b.name == "holdup") o.holdup = x;
            else if (b.name == "solidFraction")
            {
                if (o.phi.empty()) o.phi.assign(o.z.size(), 0.0);
                o.phi[k] = x;
            }
            else if (b.name == "boundaryTrace") o.erosionDepth[k] = x;
            else if (b.name == "crossSlope") o.crossU[k] = x;
        }
    }
    return o;
}

Eigen::VectorXd ObservableLayout::stack(const ChuteObservables& o) const
{
    if (!parts_.empty())
    {
        throw Error("a layout of " + std::to_string(parts_.size()) + " experiments needs the"
                    " observables of each");
    }
    Eigen::VectorXd v(size_);
    for (const ObservableBlock& b : blocks_)
    {
        if (b.name == "flowHeight") v(b.begin) = o.flowHeight;
        else if (b.name == "holdup")
        {
            if (!std::isfinite(o.holdup))
            {
                throw Error("observable 'holdup': not given (a `# holdup H [m]` comment of the"
                            " profiles table, or a model that computes it)");
            }
            v(b.begin) = o.holdup;
        }
        else if (b.name == "surfaceVelocity") v(b.begin) = o.surfaceVelocity;
        else if (b.name == "boundaryTrace")
        {
            if (o.traceTime.empty())
            {
                throw Error("observable 'boundaryTrace': no boundary trace (erosion depth) given");
            }
            for (std::size_t k = 0; k < b.size; ++k)
            {
                v(b.begin + k) = interpolate(o.traceTime, o.erosionDepth, traceTime_[k]);
            }
        }
        else if (b.name == "crossSlope")
        {
            if (o.crossY.empty())
            {
                throw Error("observable 'crossSlope': no surface velocity across the chute (crossSlope.dat"
                            " beside the profiles table: granularProfiles -source dem writes it; a"
                            " continuum model has none)");
            }
            for (std::size_t k = 0; k < b.size; ++k)
            {
                v(b.begin + k) = interpolate(o.crossY, o.crossU, crossY_[k]);
            }
        }
        else
        {
            const bool phi = b.name == "solidFraction";
            if (phi && o.phi.empty() && o.pointPhi.empty())
            {
                throw Error("observable 'solidFraction': no solid fraction given (a `phi` column"
                            " of the profiles table, or a model that computes it)");
            }
            const bool points = !o.pointZ.empty() && (!phi || !o.pointPhi.empty());
            const std::vector<double>& f = b.name == "velocity" ? (points ? o.pointU : o.u)
                                         : phi ? (points ? o.pointPhi : o.phi)
                                         : (points ? o.pointT : o.T);
            const double binHeight = binZ_.size() > 1 ? binZ_[1] - binZ_[0] : 2.0*binZ_[0];
            for (std::size_t k = 0; k < b.size; ++k)
            {
                v(b.begin + k) = points
                    ? binMean(o.pointZ, f, binZ_[k] - 0.5*binHeight, binZ_[k] + 0.5*binHeight)
                    : interpolate(o.z, f, binZ_[k]);
            }
        }
    }
    if (!v.allFinite())
    {
        throw Error("observables contain a non-finite value");
    }
    return v;
}

} // namespace gf
