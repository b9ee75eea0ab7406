/*---------------------------------------------------------------------------*\
Description
    gf::ReplicateNoiseModel: the noise of the mean of two replicate views of
    the same flow (SV1 and SV2: the two side walls, different grains), from
    their difference d = a - b. For independent views of equal noise σ_v the
    mean has variance σ_v²/2 and E[d²] = 2σ_v², so var(mean) = d²/4, pooled
    over the 2 halfWindow + 1 bins nearest each bin along a profile (the
    noise varies slowly with depth; the window shifted inwards at the ends);
    ρ is the lag-1 correlation of d, mapped through its bias curve. Scalars
    have one d each: their σ is |d|/2, bounded below by the scalar floor
    (the stated resolution).

Usage
    gf::ReplicateNoiseModel noise(layout, sv1, sv2);
    gf::ChuteObservables measured = noise.mean();
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/NoiseModel.hpp"

namespace gf
{

class ReplicateNoiseModel : public NoiseModel
{
public:
    ReplicateNoiseModel
    (
        const ObservableLayout& layout, const ChuteObservables& a, const ChuteObservables& b,
        NoiseSettings settings = NoiseSettings()
    );

    std::string type() const override { return "replicates"; }
    NoiseCovariance estimate() const override;
    NoiseCovariance simulate(std::mt19937_64& rng, Eigen::VectorXd& noiseOfMean) const override;

    //- The stacked mean (a + b)/2: the "measured" observables
    const Eigen::VectorXd& mean() const { return mean_; }

    //- The estimate from one difference of two views (as estimate() from the data's)
    NoiseCovariance fromDifference(const Eigen::VectorXd& difference) const;

private:
    Eigen::VectorXd mean_, difference_;
    Eigen::MatrixXd choleskyL_;   //!< of the estimated covariance, for simulate()
};

} // namespace gf
