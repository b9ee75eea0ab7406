/*---------------------------------------------------------------------------*\
Description
    gf::BlockBootstrapNoiseModel (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/BlockBootstrapNoiseModel.hpp"

#include "caseDict/Error.hpp"

namespace gf
{

BlockBootstrapNoiseModel::BlockBootstrapNoiseModel
(
    const ObservableLayout& layout, const std::vector<ChuteObservables>& windows,
    int blockLength, int resamples, unsigned seed, NoiseSettings settings
)
:
    NoiseModel(layout, settings), blockLength_(blockLength), resamples_(resamples), seed_(seed)
{
    if (windows.size() < 4)
    {
        throw Error("block bootstrap needs at least 4 time windows, got "
                    + std::to_string(windows.size()));
    }
    if (blockLength < 1 || blockLength > int(windows.size())/2)
    {
        throw Error("block length must be between 1 and half the number of windows");
    }
    mean_ = Eigen::VectorXd::Zero(Eigen::Index(layout_.size()));
    for (const ChuteObservables& w : windows)
    {
        windows_.push_back(layout_.stack(w));
        mean_ += windows_.back();
    }
    mean_ /= double(windows_.size());
}


NoiseCovariance BlockBootstrapNoiseModel::fromWindows
(
    const std::vector<Eigen::VectorXd>& windows, unsigned seed
) const
{
    const int K = int(windows.size());
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(windows.front().size());
    for (const Eigen::VectorXd& w : windows) mean += w;
    mean /= double(K);

    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> start(0, K - 1);
    const int blocks = (K + blockLength_ - 1)/blockLength_;
    std::vector<Eigen::VectorXd> deviations;
    Eigen::VectorXd variance = Eigen::VectorXd::Zero(mean.size());
    for (int r = 0; r < resamples_; ++r)
    {
        Eigen::VectorXd m = Eigen::VectorXd::Zero(mean.size());
        int count = 0;
        for (int b = 0; b < blocks; ++b)
        {
            const int s = start(rng);
            for (int j = 0; j < blockLength_ && count < K; ++j, ++count)
            {
                m += windows[(s + j) % K];
            }
        }
        m /= double(count);
        deviations.push_back(m - mean);
        variance += deviations.back().array().square().matrix();
    }
    variance /= double(resamples_ - 1);
    return pooled(variance, deviations, mean_, double(windows.size()));
}


NoiseCovariance BlockBootstrapNoiseModel::estimate() const
{
    return fromWindows(windows_, seed_);
}


NoiseCovariance BlockBootstrapNoiseModel::simulate(std::mt19937_64& rng, Eigen::VectorXd& noiseOfMean) const
{
    static thread_local std::normal_distribution<double> normal;
    const NoiseCovariance truth = estimate();
    const Eigen::LLT<Eigen::MatrixXd> llt(truth.matrix);
    if (llt.info() != Eigen::Success)
    {
        throw Error("bootstrap noise covariance is not positive definite");
    }
    const Eigen::MatrixXd L = llt.matrixL();
    // independent windows with K times the variance of the mean (L is the gap's
    // noise, 1 + m times the mean's); the model adds m times the mean's
    const double K = double(windows_.size());
    const double m = settings_.modelNoise;
    const Eigen::Index n = Eigen::Index(layout_.size());
    std::vector<Eigen::VectorXd> windows;
    noiseOfMean = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd z(n);
    for (std::size_t w = 0; w < windows_.size(); ++w)
    {
        for (Eigen::Index i = 0; i < n; ++i) z(i) = normal(rng);
        windows.push_back(std::sqrt(K/(1.0 + m))*(L*z));
        noiseOfMean += windows.back()/K;
    }
    if (m > 0.0)
    {
        for (Eigen::Index i = 0; i < n; ++i) z(i) = normal(rng);
        noiseOfMean += std::sqrt(m/(1.0 + m))*(L*z);
    }
    return fromWindows(windows, unsigned(rng()));
}

} // namespace gf
