#include "granular/ParticleSizeDistribution.hpp"

#include "caseDict/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace gf
{

namespace
{

constexpr double fractionSumTolerance = 1e-3;
constexpr double pi = 3.14159265358979323846;

// The paper's sands (§2.3): flow d43 875.4 µm, d32 814.7 µm; substrate d43 1063.5 µm, d32 983.0 µm
constexpr double paperFlowD43 = 875.4e-6, paperFlowD32 = 814.7e-6;
constexpr double paperBaseD43 = 1063.5e-6, paperBaseD32 = 983.0e-6;

// Volume fraction of a number-log-normal between two edges: integrate d^3 N(ln d) in ln d.
std::vector<double> logNormalVolumeFractions
(
    const std::vector<double>& edges, double mu, double sigma
)
{
    std::vector<double> f(edges.size() - 1, 0.0);
    constexpr int substeps = 64;
    for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    {
        const double a = std::log(edges[i]), b = std::log(edges[i + 1]);
        const double h = (b - a)/substeps;
        for (int s = 0; s < substeps; ++s)
        {
            const double x = a + (s + 0.5)*h;
            const double z = (x - mu)/sigma;
            f[i] += std::exp(-0.5*z*z + 3.0*x)*h;
        }
    }
    const double total = std::accumulate(f.begin(), f.end(), 0.0);
    for (double& v : f)
    {
        v /= total;
    }
    return f;
}

std::vector<double> logNormalEdges(double mu, double sigma, double truncation, int bins)
{
    std::vector<double> edges(bins + 1);
    for (int i = 0; i <= bins; ++i)
    {
        edges[i] = std::exp(mu + sigma*truncation*(2.0*i/bins - 1.0));
    }
    return edges;
}

} // namespace

ParticleSizeDistribution::ParticleSizeDistribution
(
    std::vector<double> edges, std::vector<double> volumeFractions
)
:
    edges_(std::move(edges)),
    volumeFractions_(std::move(volumeFractions))
{
    if (edges_.size() < 2 || volumeFractions_.size() != edges_.size() - 1)
    {
        throw Error("a size histogram needs n+1 diameter edges for n volume fractions (got "
                    + std::to_string(edges_.size()) + " edges, "
                    + std::to_string(volumeFractions_.size()) + " fractions)");
    }
    for (std::size_t i = 0; i < edges_.size(); ++i)
    {
        if (!(edges_[i] > 0) || (i > 0 && !(edges_[i] > edges_[i - 1])))
        {
            throw Error("size histogram diameters must be positive and increasing");
        }
    }
    double sum = 0;
    for (double f : volumeFractions_)
    {
        if (!(f >= 0))
        {
            throw Error("size histogram volume fractions must be >= 0");
        }
        sum += f;
    }
    if (std::abs(sum - 1.0) > fractionSumTolerance)
    {
        std::ostringstream msg;
        msg << "the size histogram's volume fractions sum to " << sum << ", not 1";
        throw Error(msg.str());
    }
    const std::vector<double> n = numberFractions();
    cumulativeNumber_.resize(n.size());
    std::partial_sum(n.begin(), n.end(), cumulativeNumber_.begin());
    cumulativeNumber_.back() = 1.0;
}

ParticleSizeDistribution ParticleSizeDistribution::logNormal
(
    double d43, double d32, double truncationSigma, int bins
)
{
    if (!(d43 > 0) || !(d32 > 0) || !(d43 >= d32))
    {
        throw Error("log-normal size distribution needs d43 >= d32 > 0");
    }
    if (!(truncationSigma > 0) || bins < 1)
    {
        throw Error("log-normal size distribution needs truncation > 0 and bins >= 1");
    }
    // Untruncated: d43/d32 = exp(σ²), d32 = d50 exp(2.5σ²). Truncation moves both a little,
    // so correct μ and σ until the histogram has the requested moments.
    double s2 = std::log(d43/d32);
    double mu = std::log(d32) - 2.5*s2;
    if (s2 < 1e-12)
    {
        return ParticleSizeDistribution({d43*(1 - 1e-9), d43*(1 + 1e-9)}, {1.0});
    }
    for (int iter = 0; iter < 50; ++iter)
    {
        const double sigma = std::sqrt(s2);
        std::vector<double> edges = logNormalEdges(mu, sigma, truncationSigma, bins);
        ParticleSizeDistribution p(edges, logNormalVolumeFractions(edges, mu, sigma));
        const double ratioError = std::log(d43/d32) - std::log(p.d43()/p.d32());
        const double sizeError = std::log(d32/p.d32());
        if (std::abs(ratioError) < 1e-10 && std::abs(sizeError) < 1e-10)
        {
            return p;
        }
        s2 = std::max(1e-8, s2 + ratioError);
        mu += sizeError;
    }
    const double sigma = std::sqrt(s2);
    std::vector<double> edges = logNormalEdges(mu, sigma, truncationSigma, bins);
    return ParticleSizeDistribution(edges, logNormalVolumeFractions(edges, mu, sigma));
}

ParticleSizeDistribution ParticleSizeDistribution::paperFlowSand()
{
    return logNormal(paperFlowD43, paperFlowD32);
}

ParticleSizeDistribution ParticleSizeDistribution::paperBaseSand()
{
    return logNormal(paperBaseD43, paperBaseD32);
}

ParticleSizeDistribution ParticleSizeDistribution::fromDict(const Dictionary& dict)
{
    const std::string type = dict.lookupChoice("type", {"histogram", "logNormal"});
    try
    {
        if (type == "logNormal")
        {
            // grains from 1 um to 1 m (a size in [m] meant in [mm] is caught here)
            const double d32 = dict.requireRange("d32", dict.lookup<double>("d32", "m"), 1e-6, 1,
                                                 true, "m");
            const double d43 = dict.requireRange("d43", dict.lookup<double>("d43", "m"), d32, 1,
                                                 true, "m");
            // beyond 10 sigma the tail holds nothing a sample of 1e9 grains would draw; a
            // bin count beyond 1e4 only costs memory
            const double truncation = dict.requireRange("truncation",
                dict.lookupOrDefault<double>("truncation", 3.0), 0, 10);
            const int bins = dict.lookupOrDefault<int>("bins", 24);
            dict.requireRange("bins", bins, 1, 10000, true);
            return logNormal(d43, d32, truncation, bins);
        }
        const auto edges = dict.lookup<std::vector<double>>("diameters", "m");
        const auto fractions = dict.lookup<std::vector<double>>("volumeFractions");
        for (std::size_t i = 0; i < edges.size(); ++i)
        {
            if (!(edges[i] >= 1e-6 && edges[i] <= 1) || (i > 0 && !(edges[i] > edges[i - 1])))
            {
                std::ostringstream msg;
                msg << "'diameters': edge " << i + 1 << " = " << edges[i] << " m: the edges must "
                    "increase, within [1e-06, 1] m";
                throw dict.error(msg.str(), "diameters");
            }
        }
        return ParticleSizeDistribution(edges, fractions);
    }
    catch (const Error& e)
    {
        if (!e.file().empty())
        {
            throw;
        }
        const std::string key = type == "logNormal" ? "d43" : "volumeFractions";
        throw dict.error(key + ": " + e.message(), key);
    }
}

double ParticleSizeDistribution::binMoment(std::size_t i, int k) const
{
    const double a = edges_[i], b = edges_[i + 1];
    const double lr = std::log(b/a);
    if (lr < 1e-12)
    {
        return std::pow(a, k);
    }
    return (std::pow(b, k) - std::pow(a, k))/(k*lr);
}

std::vector<double> ParticleSizeDistribution::numberFractions() const
{
    std::vector<double> n(volumeFractions_.size());
    for (std::size_t i = 0; i < n.size(); ++i)
    {
        n[i] = volumeFractions_[i]/binMoment(i, 3);
    }
    const double total = std::accumulate(n.begin(), n.end(), 0.0);
    for (double& v : n)
    {
        v /= total;
    }
    return n;
}

double ParticleSizeDistribution::moment(int k) const
{
    const std::vector<double> n = numberFractions();
    double m = 0;
    for (std::size_t i = 0; i < n.size(); ++i)
    {
        m += n[i]*binMoment(i, k);
    }
    return m;
}

double ParticleSizeDistribution::d43() const
{
    return moment(4)/moment(3);
}

double ParticleSizeDistribution::d32() const
{
    return moment(3)/moment(2);
}

double ParticleSizeDistribution::meanVolume() const
{
    return pi/6.0*moment(3);
}

double ParticleSizeDistribution::sample(std::mt19937_64& rng) const
{
    // Uniform variates from raw 64-bit draws: the sequence is the same on every platform
    auto uniform = [&rng]() { return (rng() >> 11)*(1.0/9007199254740992.0); };
    const double u = uniform();
    const std::size_t i = std::min<std::size_t>
    (
        std::upper_bound(cumulativeNumber_.begin(), cumulativeNumber_.end(), u)
      - cumulativeNumber_.begin(),
        cumulativeNumber_.size() - 1
    );
    const double a = edges_[i], b = edges_[i + 1];
    return a*std::pow(b/a, uniform());
}

std::vector<double> ParticleSizeDistribution::sample(std::size_t n, std::mt19937_64& rng) const
{
    std::vector<double> d(n);
    for (double& v : d)
    {
        v = sample(rng);
    }
    return d;
}

double ParticleSizeDistribution::sampleD43(const std::vector<double>& d)
{
    double m3 = 0, m4 = 0;
    for (double v : d)
    {
        m3 += v*v*v;
        m4 += v*v*v*v;
    }
    return m3 > 0 ? m4/m3 : 0.0;
}

double ParticleSizeDistribution::sampleD32(const std::vector<double>& d)
{
    double m2 = 0, m3 = 0;
    for (double v : d)
    {
        m2 += v*v;
        m3 += v*v*v;
    }
    return m2 > 0 ? m3/m2 : 0.0;
}

} // namespace gf
