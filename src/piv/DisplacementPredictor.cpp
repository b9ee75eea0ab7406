/*---------------------------------------------------------------------------*\
Description
    gf::DisplacementPredictor (see DisplacementPredictor.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/DisplacementPredictor.hpp"

#include <algorithm>
#include <cmath>

namespace gf
{

DisplacementPredictor::DisplacementPredictor(const VectorField& f)
:
    grid_(f.grid), u_(f.u), v_(f.v)
{
    const int nx = f.nx(), ny = f.ny();
    std::vector<char> known(f.size());
    std::size_t nKnown = 0;
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        known[k] = f.flag[k] != VectorFlag::masked && f.flag[k] != VectorFlag::rejected
                && std::isfinite(u_[k]) && std::isfinite(v_[k]);
        nKnown += known[k];
    }
    if (nKnown == 0)
    {
        std::fill(u_.begin(), u_.end(), 0.0);
        std::fill(v_.begin(), v_.end(), 0.0);
        return;
    }
    while (nKnown < f.size())
    {
        std::vector<std::size_t> layer;
        std::vector<std::pair<double, double>> values;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                const std::size_t k = f.index(i, j);
                if (known[k]) continue;
                double su = 0, sv = 0;
                int n = 0;
                for (int b = std::max(0, j - 1); b <= std::min(ny - 1, j + 1); ++b)
                    for (int a = std::max(0, i - 1); a <= std::min(nx - 1, i + 1); ++a)
                    {
                        const std::size_t q = f.index(a, b);
                        if (known[q]) { su += u_[q]; sv += v_[q]; ++n; }
                    }
                if (n) { layer.push_back(k); values.emplace_back(su / n, sv / n); }
            }
        for (std::size_t m = 0; m < layer.size(); ++m)
        {
            u_[layer[m]] = values[m].first;
            v_[layer[m]] = values[m].second;
            known[layer[m]] = 1;
        }
        nKnown += layer.size();
    }
}

void DisplacementPredictor::at(double x, double y, double& u, double& v) const
{
    if (zero()) { u = v = 0.0; return; }
    const double gx = std::clamp((x - grid_.centreX(0)) / grid_.step, 0.0, double(grid_.nx - 1));
    const double gy = std::clamp((y - grid_.centreY(0)) / grid_.step, 0.0, double(grid_.ny - 1));
    const int i0 = std::min(static_cast<int>(gx), std::max(0, grid_.nx - 2));
    const int j0 = std::min(static_cast<int>(gy), std::max(0, grid_.ny - 2));
    const int i1 = std::min(i0 + 1, grid_.nx - 1), j1 = std::min(j0 + 1, grid_.ny - 1);
    const double fx = gx - i0, fy = gy - j0;
    auto idx = [&](int i, int j) { return static_cast<std::size_t>(j) * grid_.nx + i; };
    auto lerp2 = [&](const std::vector<double>& q)
    {
        return (1 - fy) * ((1 - fx) * q[idx(i0, j0)] + fx * q[idx(i1, j0)])
             + fy * ((1 - fx) * q[idx(i0, j1)] + fx * q[idx(i1, j1)]);
    };
    u = lerp2(u_);
    v = lerp2(v_);
}

void DisplacementPredictor::toPixels(int width, int height, PivImage& du, PivImage& dv) const
{
    // reuse the images of an earlier pass (no new pages to fault in)
    if (du.width() != width || du.height() != height) du = PivImage(width, height);
    if (dv.width() != width || dv.height() != height) dv = PivImage(width, height);
    forEachPixelRow(width, height, [&](int y, const float* ru, const float* rv)
    {
        std::copy(ru, ru + width, du.row(y));
        std::copy(rv, rv + width, dv.row(y));
    });
}

void DisplacementPredictor::forEachPixelRow(int width, int height, const RowFunction& f) const
{
    if (zero())
    {
        const std::vector<float> zeros(static_cast<std::size_t>(width), 0.0f);
        for (int y = 0; y < height; ++y) f(y, zeros.data(), zeros.data());
        return;
    }
    // Column weights are the same for every row: compute them once.
    std::vector<int> i0s(width), i1s(width);
    std::vector<double> fxs(width);
    for (int x = 0; x < width; ++x)
    {
        const double gx = std::clamp((x - grid_.centreX(0)) / grid_.step, 0.0, double(grid_.nx - 1));
        const int i0 = std::min(static_cast<int>(gx), std::max(0, grid_.nx - 2));
        i0s[x] = i0;
        i1s[x] = std::min(i0 + 1, grid_.nx - 1);
        fxs[x] = gx - i0;
    }
    #pragma omp parallel
    {
        std::vector<float> ru(static_cast<std::size_t>(width)), rv(ru.size());
        std::vector<double> bu(static_cast<std::size_t>(grid_.nx)), bv(bu.size());
        #pragma omp for schedule(static)
        for (int y = 0; y < height; ++y)
        {
            const double gy = std::clamp((y - grid_.centreY(0)) / grid_.step, 0.0, double(grid_.ny - 1));
            const int j0 = std::min(static_cast<int>(gy), std::max(0, grid_.ny - 2));
            const int j1 = std::min(j0 + 1, grid_.ny - 1);
            const double fy = gy - j0;
            const double* u0 = u_.data() + static_cast<std::size_t>(j0) * grid_.nx;
            const double* u1 = u_.data() + static_cast<std::size_t>(j1) * grid_.nx;
            const double* v0 = v_.data() + static_cast<std::size_t>(j0) * grid_.nx;
            const double* v1 = v_.data() + static_cast<std::size_t>(j1) * grid_.nx;
            // the two grid rows blended for this pixel row, then along x
            for (int i = 0; i < grid_.nx; ++i)
            {
                bu[i] = (1 - fy) * u0[i] + fy * u1[i];
                bv[i] = (1 - fy) * v0[i] + fy * v1[i];
            }
            for (int x = 0; x < width; ++x)
            {
                const int i0 = i0s[x], i1 = i1s[x];
                const double fx = fxs[x];
                ru[x] = static_cast<float>((1 - fx) * bu[i0] + fx * bu[i1]);
                rv[x] = static_cast<float>((1 - fx) * bv[i0] + fx * bv[i1]);
            }
            f(y, ru.data(), rv.data());
        }
    }
}

} // namespace gf
