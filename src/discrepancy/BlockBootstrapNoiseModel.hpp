/*---------------------------------------------------------------------------*\
Description
    gf::BlockBootstrapNoiseModel: the noise of a time-averaged profile from
    its K time windows (e.g. 0.25 s windows of the steady state). Windows
    close in time are correlated, so blocks of `blockLength` consecutive
    windows are resampled with replacement (circular moving blocks, Künsch
    1989) and the spread of the resampled means gives σ of the mean; ρ along
    depth is the lag-1 correlation of the resampled deviations. The
    measurement is the mean over the windows.

Usage
    gf::BlockBootstrapNoiseModel noise(layout, windows, 2, 200, seed);
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/NoiseModel.hpp"

#include <vector>

namespace gf
{

class BlockBootstrapNoiseModel : public NoiseModel
{
public:
    BlockBootstrapNoiseModel
    (
        const ObservableLayout& layout, const std::vector<ChuteObservables>& windows,
        int blockLength = 2, int resamples = 200, unsigned seed = 1,
        NoiseSettings settings = NoiseSettings()
    );

    std::string type() const override { return "blockBootstrap"; }
    NoiseCovariance estimate() const override;
    NoiseCovariance simulate(std::mt19937_64& rng, Eigen::VectorXd& noiseOfMean) const override;

    const Eigen::VectorXd& mean() const { return mean_; }

private:
    NoiseCovariance fromWindows(const std::vector<Eigen::VectorXd>& windows, unsigned seed) const;

    std::vector<Eigen::VectorXd> windows_;
    Eigen::VectorXd mean_;
    int blockLength_, resamples_;
    unsigned seed_;
};

} // namespace gf
