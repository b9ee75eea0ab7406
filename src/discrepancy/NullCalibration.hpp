/*---------------------------------------------------------------------------*\
Description
    gf::NullCalibration: the distributions of the detection and naming
    statistics when nothing is missing, including the uncertainty of the
    noise estimate. Each sample draws the noise of the measurement and the
    noise estimate it would have produced (NoiseModel::simulate), whitens the
    noise, the baseline sensitivities, the structure basis and the candidate
    signatures with that estimate, and computes gf::GapStatistics. Each
    statistic's samples are matched by c ν F(ν, ν₂), ν its nominal degrees
    of freedom (1 for a candidate's Δχ²), c and ν₂ from their mean and
    variance: the heavier tail of a χ² whitened by an estimated noise, whose
    survival function gives the p-values. With an exactly known noise this
    reduces to the plain χ² tests.

    `rows` restricts the noise to the fitted entries (held-out observables
    left out; empty: all); J, S and G are then given on those rows. With a
    `layout` of the fitted rows, the per-block χ² and structure statistics
    (gf::blockGaps) are calibrated too, for the confirmation of a fit.

Usage
    gf::NullCalibration null(noise, Jraw, Sraw, Graw, 300, seed);
    double p = null.omnibus.survival(stats.omnibus);
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/ChiSquared.hpp"
#include "discrepancy/NoiseModel.hpp"

#include <vector>

namespace gf
{

class NullCalibration
{
public:
    NullCalibration
    (
        const NoiseModel& noise, const Eigen::MatrixXd& Jraw, const Eigen::MatrixXd& Sraw,
        const Eigen::MatrixXd& Graw, int samples, unsigned seed,
        const std::vector<Eigen::Index>& rows = {}, const ObservableLayout* layout = nullptr,
        int structureDegree = 3
    );

    ScaledChiSquared omnibus, structure;
    std::vector<ScaledChiSquared> blockOmnibus, blockStructure;   //!< per block of `layout`
    double structuredGapMean = 0.0;     //!< E[structured gap] under the null
    std::vector<ScaledChiSquared> candidates;
};

//- W Σ^{-1/2}: the Cholesky factor's inverse applied to the columns of A
Eigen::MatrixXd whiten(const Eigen::MatrixXd& covariance, const Eigen::MatrixXd& A);

} // namespace gf
