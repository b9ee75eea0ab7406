/*---------------------------------------------------------------------------*\
Description
    gf::NoiseModel and gf::NoiseCovariance (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/NoiseModel.hpp"

#include "caseDict/Error.hpp"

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
        for (std::size_t j = 0; j < b.size; ++j)
        {
            for (std::size_t k = 0; k < b.size; ++k)
            {
                const Eigen::Index J = Eigen::Index(b.begin + j), K = Eigen::Index(b.begin + k);
                c.matrix(J, K) = sigma(J)*sigma(K)
                    *std::pow(rho, double(j > k ? j - k : k - j));
            }
        }
    }
    return c;
}


NoiseCovariance NoiseModel::pooled
(
    const Eigen::VectorXd& variance, const std::vector<Eigen::VectorXd>& deviations,
    const Eigen::VectorXd& magnitude
) const
{
    Eigen::VectorXd sigma(variance.size());
    std::map<std::string, double> correlation;
    const int w = settings_.halfWindow;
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
                throw Error("observable '" + b.name + "' has zero noise: give it a resolution");
            }
            continue;
        }
        const double rms = magnitude.segment(begin, size).norm()/std::sqrt(double(size));
        const double floor = settings_.profileFloor*rms;
        for (Eigen::Index k = 0; k < size; ++k)
        {
            const Eigen::Index lo = std::max<Eigen::Index>(0, k - w);
            const Eigen::Index hi = std::min<Eigen::Index>(size - 1, k + w);
            const double mean = variance.segment(begin + lo, hi - lo + 1).mean();
            sigma(begin + k) = std::max(std::sqrt(mean), floor);
        }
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
        const double rho = lag0 > 0.0 ? lag1/lag0*double(size)/double(size - 1) : 0.0;
        correlation[b.name] = std::clamp(rho, 0.0, settings_.maxCorrelation);
    }
    return NoiseCovariance::build(layout_, std::sqrt(1.0 + settings_.modelNoise)*sigma, correlation);
}

} // namespace gf
