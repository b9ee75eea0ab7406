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
    const Eigen::MatrixXd& Graw, int samples, unsigned seed
)
{
    std::mt19937_64 rng(seed);
    std::vector<double> omni, struc;
    std::vector<std::vector<double>> cand(std::size_t(Graw.cols()));
    const Eigen::Index n = Jraw.rows();
    for (int s = 0; s < samples; ++s)
    {
        Eigen::VectorXd e;
        const NoiseCovariance estimate = noise.simulate(rng, e);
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
        struc.push_back(g.structure);
        structuredGapMean += g.structuredGap/samples;
        for (std::size_t c = 0; c < cand.size(); ++c) cand[c].push_back(g.deltaChi2[c]);
    }
    omnibus = ScaledChiSquared::match(omni);
    structure = ScaledChiSquared::match(struc);
    for (const auto& c : cand) candidates.push_back(ScaledChiSquared::match(c));
}

} // namespace gf
