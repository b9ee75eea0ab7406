/*---------------------------------------------------------------------------*\
Description
    gf::NullCalibration (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/NullCalibration.hpp"

#include "caseDict/Error.hpp"
#include "discrepancy/GapStatistics.hpp"

namespace gf
{

Eigen::MatrixXd whiten(const Eigen::MatrixXd& covariance, const Eigen::MatrixXd& A)
{
    const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
    if (llt.info() != Eigen::Success)
    {
        throw Error("noise covariance is not positive definite");
    }
    if (A.cols() == 0) return A;
    return llt.matrixL().solve(A);
}


NullCalibration::NullCalibration
(
    const NoiseModel& noise, const Eigen::MatrixXd& Jraw, const Eigen::MatrixXd& Sraw,
    const Eigen::MatrixXd& Graw, int samples, unsigned seed,
    const std::vector<Eigen::Index>& rows, const ObservableLayout* layout, int structureDegree
)
{
    std::mt19937_64 rng(seed);
    std::vector<double> omni, struc;
    std::vector<std::vector<double>> cand(std::size_t(Graw.cols()));
    const std::size_t nBlocks = layout ? layout->blocks().size() : 0;
    std::vector<std::vector<double>> bOmni(nBlocks), bStruc(nBlocks);
    int omnibusDof = 0, structureDof = 0;
    std::vector<int> bOmniDof(nBlocks), bStrucDof(nBlocks);
    const Eigen::Index n = Jraw.rows();
    for (int s = 0; s < samples; ++s)
    {
        Eigen::VectorXd e;
        NoiseCovariance estimate = noise.simulate(rng, e);
        if (!rows.empty())
        {
            e = Eigen::VectorXd(e(rows));
            estimate.matrix = Eigen::MatrixXd(estimate.matrix(rows, rows));
        }
        Eigen::MatrixXd all(n, 1 + Jraw.cols() + Sraw.cols() + Graw.cols());
        all << e, Jraw, Sraw, Graw;
        const Eigen::MatrixXd w = whiten(estimate.matrix, all);   // never without columns
        const GapStatistics g = GapStatistics::compute
        (
            w.col(0), w.middleCols(1, Jraw.cols()),
            w.middleCols(1 + Jraw.cols(), Sraw.cols()),
            w.rightCols(Graw.cols())
        );
        omni.push_back(g.omnibus);
        omnibusDof = g.omnibusDof;
        structureDof = g.structureDof;
        struc.push_back(g.structure);
        structuredGapMean += g.structuredGap/samples;
        for (std::size_t c = 0; c < cand.size(); ++c) cand[c].push_back(g.deltaChi2[c]);
        if (layout)
        {
            const BlockGaps b = blockGaps(g.projectedResidual, w.middleCols(1, Jraw.cols()),
                                          *layout, structureDegree);
            for (std::size_t k = 0; k < nBlocks; ++k)
            {
                bOmni[k].push_back(b.omnibus[k]);
                bStruc[k].push_back(b.structure[k]);
                bOmniDof[k] = b.omnibusDof[k];
                bStrucDof[k] = b.structureDof[k];
            }
        }
    }
    for (std::size_t k = 0; k < nBlocks; ++k)
    {
        blockOmnibus.push_back(ScaledChiSquared::matchWithEstimatedNoise(bOmni[k], bOmniDof[k]));
        blockStructure.push_back(ScaledChiSquared::matchWithEstimatedNoise(bStruc[k], bStrucDof[k]));
    }
    // the detection tests: a χ² whitened by an estimated noise has a heavier tail than
    // the scaled χ² of its first two moments
    omnibus = ScaledChiSquared::matchWithEstimatedNoise(omni, omnibusDof);
    structure = ScaledChiSquared::matchWithEstimatedNoise(struc, structureDof);
    // a candidate's Δχ² is one degree of freedom whitened by the estimated noise: its
    // tail is that of c F(1, ν₂), heavier than the scaled χ² of the same two moments
    // (whose α/K point held up to 4.5 times its share of further draws at 300 samples)
    for (const auto& c : cand) candidates.push_back(ScaledChiSquared::matchWithEstimatedNoise(c, 1.0));
}

} // namespace gf
