/*---------------------------------------------------------------------------*\
Description
    gf::GapStatistics (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/GapStatistics.hpp"

namespace gf
{

Eigen::MatrixXd orthonormalBasis(const Eigen::MatrixXd& A, double relativeTolerance)
{
    if (A.cols() == 0)
    {
        return Eigen::MatrixXd(A.rows(), 0);
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU);
    const Eigen::VectorXd& s = svd.singularValues();
    Eigen::Index rank = 0;
    while (rank < s.size() && s(rank) > relativeTolerance*s(0) && s(rank) > 0.0) ++rank;
    return svd.matrixU().leftCols(rank);
}


Eigen::MatrixXd structureBasis(const ObservableLayout& layout, int degree)
{
    int columns = 0;
    for (const ObservableBlock& b : layout.blocks()) columns += b.profile ? degree + 1 : 1;
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(Eigen::Index(layout.size()), columns);
    int c = 0;
    for (const ObservableBlock& b : layout.blocks())
    {
        if (!b.profile)
        {
            S(Eigen::Index(b.begin), c++) = 1.0;
            continue;
        }
        for (std::size_t k = 0; k < b.size; ++k)
        {
            const double x = b.size > 1 ? -1.0 + 2.0*double(k)/double(b.size - 1) : 0.0;
            // Legendre recurrence (n+1) P_{n+1} = (2n+1) x P_n - n P_{n-1}
            double previous = 1.0, current = x;
            for (int n = 0; n <= degree; ++n)
            {
                double value;
                if (n == 0) value = 1.0;
                else if (n == 1) value = x;
                else
                {
                    const double next = ((2.0*(n - 1) + 1.0)*x*current - (n - 1)*previous)/n;
                    previous = current;
                    current = next;
                    value = next;
                }
                S(Eigen::Index(b.begin + k), c + n) = value;
            }
        }
        c += degree + 1;
    }
    return S;
}


BlockGaps blockGaps(const Eigen::VectorXd& rp, const Eigen::MatrixXd& J,
                    const ObservableLayout& layout, int degree)
{
    BlockGaps g;
    const Eigen::MatrixXd QJ = orthonormalBasis(J);
    const Eigen::MatrixXd S = structureBasis(layout, degree);
    Eigen::Index column = 0;
    for (const ObservableBlock& b : layout.blocks())
    {
        const Eigen::Index begin = Eigen::Index(b.begin), size = Eigen::Index(b.size);
        const Eigen::Index columns = b.profile ? degree + 1 : 1;
        g.omnibus.push_back(rp.segment(begin, size).squaredNorm());
        // the block's smooth modes, restricted to the block after projection
        Eigen::MatrixXd Sb = S.middleCols(column, columns);
        Sb -= QJ*(QJ.transpose()*Sb);
        Eigen::MatrixXd local = Eigen::MatrixXd::Zero(rp.size(), columns);
        local.middleRows(begin, size) = Sb.middleRows(begin, size);
        const Eigen::MatrixXd Q = orthonormalBasis(local);
        g.structure.push_back((Q.transpose()*rp).squaredNorm());
        g.omnibusDof.push_back(int(b.size));
        g.structureDof.push_back(int(Q.cols()));
        column += columns;
    }
    return g;
}


GapStatistics GapStatistics::compute
(
    const Eigen::VectorXd& r, const Eigen::MatrixXd& J,
    const Eigen::MatrixXd& S, const Eigen::MatrixXd& G
)
{
    GapStatistics s;
    const Eigen::MatrixXd QJ = orthonormalBasis(J);
    auto perp = [&QJ](const Eigen::MatrixXd& A) -> Eigen::MatrixXd
    {
        return A - QJ*(QJ.transpose()*A);
    };

    s.projectedResidual = perp(r);
    const Eigen::VectorXd& rp = s.projectedResidual;
    s.omnibus = rp.squaredNorm();
    s.omnibusDof = int(r.size() - QJ.cols());

    const Eigen::MatrixXd QS = orthonormalBasis(perp(S));
    s.structure = (QS.transpose()*rp).squaredNorm();
    s.structureDof = int(QS.cols());

    s.projectedSignatures = perp(G);
    for (Eigen::Index c = 0; c < G.cols(); ++c)
    {
        const Eigen::VectorXd g = s.projectedSignatures.col(c);
        const double g2 = g.squaredNorm();
        s.signatureNorm.push_back(std::sqrt(g2));
        if (g2 <= 0.0)
        {
            s.deltaChi2.push_back(0.0);
            s.size.push_back(0.0);
            continue;
        }
        const double gr = g.dot(rp);
        s.deltaChi2.push_back(gr*gr/g2);
        s.size.push_back(gr/g2);
    }

    Eigen::MatrixXd SG(r.size(), QS.cols() + G.cols());
    SG << QS, s.projectedSignatures;
    const Eigen::MatrixXd QSG = orthonormalBasis(SG);
    s.structuredGap = (QSG.transpose()*rp).squaredNorm();
    return s;
}

} // namespace gf
