/*---------------------------------------------------------------------------*\
Description
    gf::ReplicateNoiseModel (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/ReplicateNoiseModel.hpp"

#include "caseDict/Error.hpp"

namespace gf
{

ReplicateNoiseModel::ReplicateNoiseModel
(
    const ObservableLayout& layout, const ChuteObservables& a, const ChuteObservables& b,
    NoiseSettings settings
)
:
    NoiseModel(layout, settings)
{
    const Eigen::VectorXd va = layout_.stack(a), vb = layout_.stack(b);
    mean_ = 0.5*(va + vb);
    difference_ = va - vb;
    // the raw estimate's σ (without the model's share) sets the bias curve of its ρ
    calibrateCorrelationBias(estimate().sigma/std::sqrt(1.0 + settings_.modelNoise), mean_);
    const Eigen::LLT<Eigen::MatrixXd> llt(estimate().matrix);
    if (llt.info() != Eigen::Success)
    {
        throw Error("replicate noise covariance is not positive definite");
    }
    choleskyL_ = llt.matrixL();
}


NoiseCovariance ReplicateNoiseModel::fromDifference(const Eigen::VectorXd& difference) const
{
    return pooled(difference.array().square().matrix()/4.0, {difference}, mean_, 1.0);
}


NoiseCovariance ReplicateNoiseModel::estimate() const
{
    return fromDifference(difference_);
}


NoiseCovariance ReplicateNoiseModel::simulate(std::mt19937_64& rng, Eigen::VectorXd& noiseOfMean) const
{
    static thread_local std::normal_distribution<double> normal;
    const Eigen::Index n = Eigen::Index(layout_.size());
    Eigen::VectorXd za(n), zb(n), zm = Eigen::VectorXd::Zero(n);
    for (Eigen::Index i = 0; i < n; ++i) { za(i) = normal(rng); zb(i) = normal(rng); }
    if (settings_.modelNoise > 0.0)
    {
        for (Eigen::Index i = 0; i < n; ++i) zm(i) = normal(rng);
    }
    // choleskyL_ holds the gap's noise, (1 + m) times the mean's; each view has
    // twice the variance of the mean; the model adds m times the mean's
    const double m = settings_.modelNoise;
    const Eigen::VectorXd ea = std::sqrt(2.0/(1.0 + m))*(choleskyL_*za);
    const Eigen::VectorXd eb = std::sqrt(2.0/(1.0 + m))*(choleskyL_*zb);
    noiseOfMean = 0.5*(ea + eb) + std::sqrt(m/(1.0 + m))*(choleskyL_*zm);
    return fromDifference(ea - eb);
}

} // namespace gf
