/*---------------------------------------------------------------------------*\
Description
    gf::GapStatistics: the statistics of a whitened gap r = W (y - m), with
    W = L^{-1} and Σ = L Lᵀ the noise covariance, given

        J  the whitened sensitivities to the baseline parameters that may be
           re-tuned (their directions are projected out of everything),
        S  the whitened structure basis: Legendre polynomials P_0..P_deg of
           the normalised depth on each profile, a unit vector per scalar,
        G  the whitened signatures of the candidate effects (per unit size).

    With P the projector orthogonal to J and r⊥ = P r:
        omnibus     = |r⊥|²                    (χ² with n - rank J dof under noise)
        structure   = |Q_Sᵀ r⊥|²,  Q_S = orth(P S)   (smooth part along depth)
        Δχ²_c       = (g̃_c·r⊥)²/|g̃_c|²,  g̃_c = P g_c,  fitted size a_c = g̃_c·r⊥/|g̃_c|²
        structured  = |Q_{S,G}ᵀ r⊥|²  (the gap in smooth modes or any signature:
                       the denominator of a candidate's explained share)

Usage
    gf::GapStatistics s = gf::GapStatistics::compute(r, J, S, G);
    double share = s.deltaChi2[c]/s.structuredGap;
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/ObservableLayout.hpp"

#include <Eigen/Dense>

#include <vector>

namespace gf
{

struct GapStatistics
{
    double omnibus = 0.0;
    int omnibusDof = 0;
    double structure = 0.0;
    int structureDof = 0;
    double structuredGap = 0.0;
    std::vector<double> deltaChi2, size, signatureNorm;   //!< per candidate
    Eigen::MatrixXd projectedSignatures;                  //!< g̃_c as columns
    Eigen::VectorXd projectedResidual;                    //!< r⊥

    static GapStatistics compute
    (
        const Eigen::VectorXd& r, const Eigen::MatrixXd& J,
        const Eigen::MatrixXd& S, const Eigen::MatrixXd& G
    );
};

//- Per block of a layout, of a projected residual r⊥ (orthogonal to J): the block's
//  share |r⊥_b|² and its smooth part, |Q_bᵀ r⊥|² with Q_b = orth(P S_b) cut to the
//  block, S_b the block's structure columns (Legendre P_0..P_degree of a profile,
//  the unit vector of a scalar) taken in the whitened space; calibrated by
//  gf::NullCalibration with the same function
struct BlockGaps
{
    std::vector<double> omnibus, structure;
    std::vector<int> omnibusDof, structureDof;   //!< entries, smooth modes kept
};
BlockGaps blockGaps(const Eigen::VectorXd& projectedResidual, const Eigen::MatrixXd& J,
                    const ObservableLayout& layout, int degree);

//- Orthonormal basis of the column space of A (columns below `relativeTolerance`
//  of the largest singular value dropped)
Eigen::MatrixXd orthonormalBasis(const Eigen::MatrixXd& A, double relativeTolerance = 1e-9);

//- The raw (unwhitened) structure basis: Legendre P_0..P_degree of the bin index
//  mapped to [-1, 1] on each profile, a unit vector per scalar observable
Eigen::MatrixXd structureBasis(const ObservableLayout& layout, int degree);

} // namespace gf
