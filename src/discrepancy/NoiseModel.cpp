/*---------------------------------------------------------------------------*\
Description
    gf::NoiseModel and gf::NoiseCovariance (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/NoiseModel.hpp"

#include "caseDict/Error.hpp"
#include "discrepancy/ChiSquared.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

NoiseCovariance NoiseCovariance::build
(
    const ObservableLayout& layout, const Eigen::VectorXd& sigma,
    const std::map<std::string, double>& correlation
)
{
    NoiseCovariance c;
    c.sigma = sigma;
    c.correlation = correlation;
    const Eigen::Index n = Eigen::Index(layout.size());
    c.matrix = Eigen::MatrixXd::Zero(n, n);
    for (const ObservableBlock& b : layout.blocks())
    {
        const auto it = correlation.find(b.name);
        const double rho = it == correlation.end() ? 0.0 : it->second;
        std::vector<double> power(b.size, 1.0);                 // ρ^lag
        for (std::size_t lag = 1; lag < b.size; ++lag) power[lag] = power[lag - 1]*rho;
        for (std::size_t j = 0; j < b.size; ++j)
        {
            for (std::size_t k = 0; k < b.size; ++k)
            {
                const Eigen::Index J = Eigen::Index(b.begin + j), K = Eigen::Index(b.begin + k);
                c.matrix(J, K) = sigma(J)*sigma(K)*power[j > k ? j - k : k - j];
            }
        }
    }
    return c;
}


void NoiseModel::profileSigma
(
    const ObservableBlock& b, const Eigen::VectorXd& variance, const Eigen::VectorXd& magnitude,
    Eigen::VectorXd& sigma
) const
{
    const Eigen::Index begin = Eigen::Index(b.begin), size = Eigen::Index(b.size);
    const int w = settings_.halfWindow;
    const double rms = magnitude.segment(begin, size).norm()/std::sqrt(double(size));
    const double floor = settings_.profileFloor*rms;
    // the 2w + 1 bins nearest k: a window shifted inwards at the ends of the profile, so
    // that an end bin's σ is pooled over as many bins as any other's
    const Eigen::Index width = std::min<Eigen::Index>(size, 2*w + 1);
    for (Eigen::Index k = 0; k < size; ++k)
    {
        const Eigen::Index lo = std::clamp<Eigen::Index>(k - w, 0, size - width);
        const double mean = variance.segment(begin + lo, width).mean();
        sigma(begin + k) = std::max(std::sqrt(mean), floor);
    }
}


double NoiseModel::rawCorrelation
(
    const ObservableBlock& b, const std::vector<Eigen::VectorXd>& deviations, const Eigen::VectorXd& sigma
)
{
    const Eigen::Index begin = Eigen::Index(b.begin), size = Eigen::Index(b.size);
    // lag-1 correlation of the standardised deviations, pooled over samples
    double lag0 = 0.0, lag1 = 0.0;
    for (const Eigen::VectorXd& d : deviations)
    {
        for (Eigen::Index k = 0; k < size; ++k)
        {
            const double zk = d(begin + k)/sigma(begin + k);
            lag0 += zk*zk;
            if (k + 1 < size) lag1 += zk*d(begin + k + 1)/sigma(begin + k + 1);
        }
    }
    return lag0 > 0.0 && size > 1 ? lag1/lag0*double(size)/double(size - 1) : 0.0;
}


namespace
{
    constexpr double heterogeneityLevel = 0.01;
    constexpr double biasGridStep = 0.05;
    constexpr int biasGridPoints = 20;      // ρ = 0, 0.05, … 0.95
}


void NoiseModel::calibrateCorrelationBias(const Eigen::VectorXd& sigmaOfMean, const Eigen::VectorXd& magnitude)
{
    correlationBias_.clear();
    const int draws = settings_.correlationBiasDraws;
    if (draws <= 0) return;
    std::mt19937_64 rng(20261225u);
    std::normal_distribution<double> normal;
    for (const ObservableBlock& b : layout_.blocks())
    {
        if (!b.profile || b.size < 3) continue;
        const Eigen::Index begin = Eigen::Index(b.begin), size = Eigen::Index(b.size);
        std::vector<double> mean(biasGridPoints, 0.0);
        std::vector<Eigen::VectorXd> one(1, Eigen::VectorXd::Zero(magnitude.size()));   // d
        Eigen::VectorXd& d = one.front();
        Eigen::VectorXd variance = d, sigma = d, z(size);
        for (int m = 0; m < draws; ++m)
        {
            for (Eigen::Index k = 0; k < size; ++k) z(k) = normal(rng);
            for (int g = 0; g < biasGridPoints; ++g)
            {
                // one difference of two views: twice the mean's σ, AR(1) along depth
                const double rho = g*biasGridStep, c = std::sqrt(1.0 - rho*rho);
                double e = z(0);
                for (Eigen::Index k = 0; k < size; ++k)
                {
                    if (k > 0) e = rho*e + c*z(k);
                    d(begin + k) = 2.0*sigmaOfMean(begin + k)*e;
                    variance(begin + k) = 0.25*d(begin + k)*d(begin + k);
                }
                profileSigma(b, variance, magnitude, sigma);
                mean[std::size_t(g)] += rawCorrelation(b, one, sigma)/draws;
            }
        }
        // common random numbers make the curve nearly monotone; make it so
        for (std::size_t g = 1; g < mean.size(); ++g) mean[g] = std::max(mean[g], mean[g - 1] + 1e-6);
        correlationBias_[b.name] = mean;
    }
}


double NoiseModel::unbiasedCorrelation(const std::string& block, double estimate) const
{
    const auto it = correlationBias_.find(block);
    if (it == correlationBias_.end()) return estimate;
    const std::vector<double>& mean = it->second;
    // below the curve's start or beyond its end: shifted by the nearest point's bias
    if (estimate <= mean.front()) return estimate - mean.front();
    if (estimate >= mean.back()) return estimate - mean.back() + (biasGridPoints - 1)*biasGridStep;
    const std::size_t g = std::size_t(std::upper_bound(mean.begin(), mean.end(), estimate) - mean.begin());
    const double t = (estimate - mean[g - 1])/(mean[g] - mean[g - 1]);
    return (double(g - 1) + t)*biasGridStep;
}


NoiseCovariance NoiseModel::pooled
(
    const Eigen::VectorXd& variance, const std::vector<Eigen::VectorXd>& deviations,
    const Eigen::VectorXd& magnitude, double samples
) const
{
    Eigen::VectorXd sigma(variance.size());
    std::vector<ProfileCorrelation> raw;
    for (const ObservableBlock& b : layout_.blocks())
    {
        const Eigen::Index begin = Eigen::Index(b.begin), size = Eigen::Index(b.size);
        if (!b.profile)
        {
            const auto it = settings_.scalarResolution.find(b.name);
            const double r = (it == settings_.scalarResolution.end() ? 0.0 : it->second)
                            *std::abs(magnitude(begin));
            const double nu = r > 0.0 ? settings_.resolutionWeight : 0.0;
            sigma(begin) = std::sqrt((variance(begin) + nu*r*r)/(1.0 + nu));
            if (!(sigma(begin) > 0.0))
            {
                throw Error("observable '" + b.name + "' has zero noise: its views agree exactly and its"
                            " value is " + std::to_string(magnitude(begin)) + ", so a relative"
                            " resolution gives none (is it measured? does the flow move?)");
            }
            continue;
        }
        profileSigma(b, variance, magnitude, sigma);
        const double rho = unbiasedCorrelation(b.name, rawCorrelation(b, deviations, sigma));
        raw.push_back({b.name, rho, samples*double(std::max<Eigen::Index>(size - 1, 1))});
    }
    std::map<std::string, double> correlation;
    for (const ProfileCorrelation& p : settings_.poolCorrelation ? shrunkCorrelations(raw) : raw)
    {
        correlation[p.name] = std::clamp(p.rho, 0.0, settings_.maxCorrelation);
    }
    return NoiseCovariance::build(layout_, std::sqrt(1.0 + settings_.modelNoise)*sigma, correlation);
}


std::vector<ProfileCorrelation> shrunkCorrelations(const std::vector<ProfileCorrelation>& raw)
{
    if (raw.size() < 2) return raw;
    // sampling variance of a lag-1 estimate from n pairs: (1 - ρ²)/n (ρ the pooled one)
    double sumN = 0.0, sumNRho = 0.0;
    for (const ProfileCorrelation& p : raw) { sumN += p.pairs; sumNRho += p.pairs*p.rho; }
    const double pooled = sumNRho/sumN;
    const double spread = std::max(1.0 - pooled*pooled, 1e-3);
    double q = 0.0, sumW = 0.0, sumW2 = 0.0;
    for (const ProfileCorrelation& p : raw)
    {
        const double weight = p.pairs/spread;
        q += weight*(p.rho - pooled)*(p.rho - pooled);
        sumW += weight;
        sumW2 += weight*weight;
    }
    // between-profile variance of the true ρ beyond sampling (DerSimonian-Laird), only when
    // the estimates differ beyond sampling (Cochran's Q at 1 %): from three profiles τ² is
    // noisy, and a profile left with its own low ρ by chance (0.08 where the truth is 0.6)
    // whitens its smooth noise as if it were rough
    const bool differ = chiSquaredSurvival(q, double(raw.size() - 1)) < heterogeneityLevel;
    const double between = differ ? std::max(0.0, (q - double(raw.size() - 1))/(sumW - sumW2/sumW)) : 0.0;
    std::vector<ProfileCorrelation> shrunk = raw;
    for (ProfileCorrelation& p : shrunk)
    {
        const double sampling = spread/p.pairs;
        p.rho = pooled + between/(between + sampling)*(p.rho - pooled);
    }
    return shrunk;
}



ExperimentsNoiseModel::ExperimentsNoiseModel
(
    const ObservableLayout& layout, std::vector<std::unique_ptr<NoiseModel>> parts
)
:
    NoiseModel(layout, parts.empty() ? NoiseSettings() : parts.front()->settings()),
    parts_(std::move(parts))
{
    if (parts_.size() != layout.experiments())
    {
        throw Error("the noise of " + std::to_string(parts_.size()) + " experiments for a layout of "
                    + std::to_string(layout.experiments()));
    }
    for (std::size_t i = 0; i < parts_.size(); ++i)
    {
        if (parts_[i]->layout().size() != layout.experiment(i).size())
        {
            throw Error("the noise model of experiment " + std::to_string(i) + " is on another layout");
        }
    }
}


NoiseCovariance ExperimentsNoiseModel::join(const std::vector<NoiseCovariance>& covariances) const
{
    Eigen::VectorXd sigma(Eigen::Index(layout_.size()));
    std::map<std::string, double> correlation;
    Eigen::Index at = 0;
    for (std::size_t i = 0; i < covariances.size(); ++i)
    {
        sigma.segment(at, covariances[i].sigma.size()) = covariances[i].sigma;
        at += covariances[i].sigma.size();
        const std::string prefix = layout_.experimentName(i).empty() ? "" : layout_.experimentName(i) + "/";
        for (const auto& [name, rho] : covariances[i].correlation) correlation[prefix + name] = rho;
    }
    return NoiseCovariance::build(layout_, sigma, correlation);
}


NoiseCovariance ExperimentsNoiseModel::estimate() const
{
    std::vector<NoiseCovariance> c;
    for (const auto& p : parts_) c.push_back(p->estimate());
    return join(c);
}


NoiseCovariance ExperimentsNoiseModel::simulate(std::mt19937_64& rng, Eigen::VectorXd& noiseOfMean) const
{
    std::vector<NoiseCovariance> c;
    noiseOfMean.resize(Eigen::Index(layout_.size()));
    Eigen::Index at = 0;
    for (const auto& p : parts_)
    {
        Eigen::VectorXd e;
        c.push_back(p->simulate(rng, e));
        noiseOfMean.segment(at, e.size()) = e;
        at += e.size();
    }
    return join(c);
}

} // namespace gf
