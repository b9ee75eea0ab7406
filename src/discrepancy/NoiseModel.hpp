/*---------------------------------------------------------------------------*\
Description
    gf::NoiseModel: the measurement noise of the compared observables,
    estimated from the data themselves, and gf::NoiseCovariance, its result.

    The covariance is block diagonal (observables independent of each
    other). Within a profile the noise is correlated along depth as an AR(1)
    process, Σ_jk = σ_j σ_k ρ^|j-k|, with ρ estimated per profile; scalars
    have a variance only. One difference of two views gives ρ of an 18-bin
    profile to ±0.13 only, and low: 0.47 on average at ρ 0.6, as a lag-1
    estimate from few bins standardised by its own σ is. So each profile's
    estimate is first mapped to the ρ whose estimates, simulated with the
    same σ and estimator, average it (NoiseModel::calibrateCorrelationBias);
    the profiles then share one ρ, their pooled value, unless they differ
    beyond that sampling spread (Cochran's Q at 1 %); only then is each
    shrunk towards it by as much as it differs beyond sampling
    (random-effects pooling, DerSimonian & Laird 1986): profiles measured
    alike share one ρ, profiles whose ρ clearly differ keep their own. A
    profile's σ is pooled over the 2 halfWindow + 1 bins nearest each bin
    and never below a floor (a fraction of its RMS), so that an
    accidentally small replicate difference cannot give
    a bin infinite weight. A scalar has only a few samples (one difference
    for two views), so its variance is shrunk towards the stated resolution
    r (relative to the value): σ² = (v + ν_0 r²)/(1 + ν_0), the conjugate
    (scaled inverse-χ²) estimate with ν_0 = resolutionWeight pseudo-samples.

    A model with sampling noise of its own (the DEM chain: each run is a
    finite sample of a chaotic flow) adds its variance to the gap's:
    Σ_gap = (1 + m) Σ, m = modelNoise, the model's variance as a multiple of
    the measured mean's (about 1 when model and data are measured alike).

    simulate() supports the calibration of the tests: it draws the noise of
    the mean from the estimated covariance, together with the covariance the
    same estimator would have produced from that draw's raw data. Null
    distributions so include the uncertainty of the noise estimate itself.

    gf::ExperimentsNoiseModel joins the noise models of several experiments
    (ObservableLayout::combine): independent measurements, so Σ is block
    diagonal over the experiments, each estimated from its own data.

Usage
    gf::NoiseCovariance cov = noise.estimate();
    Eigen::VectorXd e;
    gf::NoiseCovariance again = noise.simulate(rng, e);
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/ObservableLayout.hpp"

#include <Eigen/Dense>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace gf
{

struct NoiseSettings
{
    int halfWindow = 3;                 //!< bins each side pooled for a profile σ
    double profileFloor = 0.01;         //!< σ >= this × RMS of the profile
    std::map<std::string, double> scalarResolution =  //!< r: relative σ of the mean
        {{"flowHeight", 0.005}, {"surfaceVelocity", 0.005}, {"holdup", 0.005}};
    double resolutionWeight = 4.0;      //!< ν_0
    double maxCorrelation = 0.9;
    //- ρ of the profiles pooled: one ρ unless Cochran's Q rejects it, then each shrunk
    //  towards the pooled value by how much it differs beyond sampling (shrunkCorrelations)
    bool poolCorrelation = true;
    //- Draws per ρ of the simulation that maps a profile's lag-1 estimate to the ρ whose
    //  estimates average it (ReplicateNoiseModel; 0: the raw estimate)
    int correlationBiasDraws = 200;
    double modelNoise = 0.0;            //!< m: model variance / measured-mean variance
};

//- A profile's lag-1 correlation along depth and the number of lag pairs it is from
struct ProfileCorrelation
{
    std::string name;
    double rho = 0.0;
    double pairs = 0.0;
};

//- The pairs-weighted mean for every profile, unless Cochran's Q of their deviations
//  (sampling variance (1 - ρ²)/pairs) rejects one ρ at 1 %; then each shrunk towards
//  the mean by the share of its deviation that sampling cannot explain:
//  DerSimonian-Laird's between-profile variance τ², ρ_b' = ρ̄ + τ²/(τ² + v_b) (ρ_b - ρ̄)
std::vector<ProfileCorrelation> shrunkCorrelations(const std::vector<ProfileCorrelation>& raw);

struct NoiseCovariance
{
    Eigen::VectorXd sigma;                       //!< per entry, of the measured mean
    std::map<std::string, double> correlation;   //!< ρ per profile block
    Eigen::MatrixXd matrix;                      //!< Σ

    //- Σ from sigma and correlation
    static NoiseCovariance build
    (
        const ObservableLayout& layout, const Eigen::VectorXd& sigma,
        const std::map<std::string, double>& correlation
    );
};

class NoiseModel
{
public:
    explicit NoiseModel(const ObservableLayout& layout, NoiseSettings settings)
    : layout_(layout), settings_(settings) {}
    virtual ~NoiseModel() = default;

    virtual std::string type() const = 0;
    virtual NoiseCovariance estimate() const = 0;
    virtual NoiseCovariance simulate(std::mt19937_64& rng, Eigen::VectorXd& noiseOfMean) const = 0;

    const ObservableLayout& layout() const { return layout_; }
    const NoiseSettings& settings() const { return settings_; }

protected:
    //- For each profile, the mean lag-1 estimate (rawCorrelation of one difference of two
    //  views with σ `sigmaOfMean`) at true ρ = 0, 0.05, … 0.95, from
    //  `correlationBiasDraws` draws with common random numbers (a monotone curve);
    //  pooled() then maps an estimate through its inverse
    void calibrateCorrelationBias(const Eigen::VectorXd& sigmaOfMean, const Eigen::VectorXd& magnitude);

    //- σ of a profile block's entries: the spread pooled over the 2 halfWindow + 1 bins
    //  nearest each (shifted inwards at the ends), floored
    void profileSigma
    (
        const ObservableBlock& b, const Eigen::VectorXd& variance, const Eigen::VectorXd& magnitude,
        Eigen::VectorXd& sigma
    ) const;

    //- The lag-1 correlation of a block's deviations standardised by sigma
    static double rawCorrelation
    (
        const ObservableBlock& b, const std::vector<Eigen::VectorXd>& deviations,
        const Eigen::VectorXd& sigma
    );

    //- The ρ whose simulated estimates average `estimate` (the estimate itself without a curve)
    double unbiasedCorrelation(const std::string& block, double estimate) const;

    //- σ and ρ from per-entry squared deviations `spread2` (variance estimates of
    //  the mean, unpooled) and standardisable deviations `deviations` (for ρ),
    //  which hold `samples` independent draws of the noise (1 for the difference
    //  of two views); `magnitude` sets the floors
    NoiseCovariance pooled
    (
        const Eigen::VectorXd& variance, const std::vector<Eigen::VectorXd>& deviations,
        const Eigen::VectorXd& magnitude, double samples
    ) const;

    ObservableLayout layout_;
    NoiseSettings settings_;
    //- Per profile: the mean estimate at each true ρ of the grid (calibrateCorrelationBias)
    std::map<std::string, std::vector<double>> correlationBias_;
};


class ExperimentsNoiseModel : public NoiseModel
{
public:
    //- `layout` combines the layouts of `parts` in order
    ExperimentsNoiseModel(const ObservableLayout& layout, std::vector<std::unique_ptr<NoiseModel>> parts);

    std::string type() const override { return parts_.front()->type(); }
    NoiseCovariance estimate() const override;
    NoiseCovariance simulate(std::mt19937_64& rng, Eigen::VectorXd& noiseOfMean) const override;

private:
    //- One covariance of this layout from one per experiment
    NoiseCovariance join(const std::vector<NoiseCovariance>& covariances) const;

    std::vector<std::unique_ptr<NoiseModel>> parts_;
};

} // namespace gf
