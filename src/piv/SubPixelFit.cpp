/*---------------------------------------------------------------------------*\
Description
    gf::SubPixelFit (see SubPixelFit.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/SubPixelFit.hpp"

#include "caseDict/Error.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace gf
{

namespace
{

double centroid3(double minus, double centre, double plus)
{
    const double sum = minus + centre + plus;
    if (!(sum > 0.0)) return 0.0;
    return (plus - minus) / sum;
}

//- 3-point Gaussian; false when a logarithm is undefined or there is no maximum.
//  offset = (ln m - ln p) / (2 ln m - 4 ln c + 2 ln p), written with two
//  logarithms of ratios instead of three of values
bool gauss3(double minus, double centre, double plus, double& offset)
{
    if (!(minus > 0.0 && centre > 0.0 && plus > 0.0)) return false;
    const double curvature = (minus / centre) * (plus / centre);   // < 1 at a maximum
    if (!(curvature < 1.0)) return false;
    offset = std::log(minus / plus) / (2.0 * std::log(curvature));
    return std::abs(offset) < 1.0;
}

} // namespace

SubPixelResult SubPixelFit::fit(const float* plane, int P, const CorrelationPeak& peak) const
{
    SubPixelResult r;
    const int x = peak.ix, y = peak.iy;
    auto at = [&](int i, int j) { return static_cast<double>(plane[(y + j) * P + (x + i)]); };

    // Values relative to the plane minimum, so that they are >= 0; only taken
    // when the raw neighbours are not all positive (keeps the fit unbiased).
    double values[3][3];
    bool allPositive = true;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
        {
            values[j + 1][i + 1] = at(i, j);
            allPositive = allPositive && at(i, j) > 0.0;
        }
    const bool crossPositive =
        values[1][0] > 0 && values[1][1] > 0 && values[1][2] > 0
     && values[0][1] > 0 && values[2][1] > 0;
    const bool needShift = (method_ == Method::gauss2D) ? !allPositive : !crossPositive;
    if (needShift)
    {
        for (auto& row : values)
            for (double& v : row) v -= peak.minValue;   // the minimum itself: ln 0, fallback
    }

    auto centroidFit = [&]()
    {
        r.dx = centroid3(values[1][0], values[1][1], values[1][2]);
        r.dy = centroid3(values[0][1], values[1][1], values[2][1]);
    };

    switch (method_)
    {
        case Method::centroid:
            centroidFit();
            break;

        case Method::gauss2x3:
        {
            double ox = 0.0, oy = 0.0;
            if
            (
                gauss3(values[1][0], values[1][1], values[1][2], ox)
             && gauss3(values[0][1], values[1][1], values[2][1], oy)
            )
            {
                r.dx = ox;
                r.dy = oy;
            }
            else
            {
                r.fallback = true;
                centroidFit();
            }
            break;
        }

        case Method::gauss2D:
        {
            bool ok = true;
            Eigen::Matrix<double, 9, 6> A;
            Eigen::Matrix<double, 9, 1> rhs;
            int k = 0;
            for (int j = -1; j <= 1; ++j)
                for (int i = -1; i <= 1; ++i, ++k)
                {
                    const double v = values[j + 1][i + 1];
                    if (!(v > 0.0)) { ok = false; continue; }
                    A.row(k) << 1.0, i, j, double(i * i), double(j * j), double(i * j);
                    rhs(k) = std::log(v);
                }
            if (ok)
            {
                const Eigen::Matrix<double, 6, 1> c = A.colPivHouseholderQr().solve(rhs);
                // gradient zero: [2d f; f 2e] [x y]' = -[b c]'
                const double a11 = 2.0 * c(3), a12 = c(5), a22 = 2.0 * c(4);
                const double det = a11 * a22 - a12 * a12;
                if (a11 < 0.0 && det > 0.0)
                {
                    const double ox = (-c(1) * a22 + c(2) * a12) / det;
                    const double oy = (-c(2) * a11 + c(1) * a12) / det;
                    if (std::abs(ox) < 1.0 && std::abs(oy) < 1.0)
                    {
                        r.dx = ox;
                        r.dy = oy;
                        break;
                    }
                }
            }
            r.fallback = true;
            centroidFit();
            break;
        }
    }
    return r;
}

SubPixelFit::Method SubPixelFit::methodFromName(const std::string& name)
{
    if (name == "gauss2x3") return Method::gauss2x3;
    if (name == "gauss2D") return Method::gauss2D;
    if (name == "centroid") return Method::centroid;
    throw Error("unknown sub-pixel method '" + name + "'; valid: centroid gauss2D gauss2x3");
}

std::vector<std::string> SubPixelFit::methodNames()
{
    return {"centroid", "gauss2D", "gauss2x3"};
}

} // namespace gf
