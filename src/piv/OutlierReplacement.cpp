/*---------------------------------------------------------------------------*\
Description
    gf::OutlierReplacement (see OutlierReplacement.hpp).
\*---------------------------------------------------------------------------*/
#include "piv/OutlierReplacement.hpp"

#include <limits>

namespace gf
{

std::size_t OutlierReplacement::apply(VectorField& f) const
{
    const int nx = f.nx(), ny = f.ny();
    // known: 1 = valid or already replaced (usable as a source)
    std::vector<char> known(f.size(), 0);
    std::vector<std::size_t> holes;
    for (std::size_t k = 0; k < f.size(); ++k)
    {
        if (f.flag[k] == VectorFlag::valid || f.flag[k] == VectorFlag::replaced) known[k] = 1;
        if (f.flag[k] == VectorFlag::rejected) holes.push_back(k);
    }
    if (holes.empty()) return 0;

    std::vector<std::size_t> filled;
    std::vector<std::pair<double, double>> values;
    bool progress = true;
    std::vector<std::size_t> remaining = holes;
    while (progress && !remaining.empty())
    {
        progress = false;
        std::vector<std::size_t> next, layer;
        values.clear();
        for (std::size_t k : remaining)
        {
            const int i = static_cast<int>(k % nx), j = static_cast<int>(k / nx);
            double su = 0, sv = 0;
            int n = 0;
            for (int b = j - 1; b <= j + 1; ++b)
                for (int a = i - 1; a <= i + 1; ++a)
                {
                    if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
                    const std::size_t q = f.index(a, b);
                    if (!known[q]) continue;
                    su += f.u[q]; sv += f.v[q]; ++n;
                }
            if (n > 0)
            {
                layer.push_back(k);
                values.emplace_back(su / n, sv / n);
            }
            else
            {
                next.push_back(k);
            }
        }
        for (std::size_t m = 0; m < layer.size(); ++m)
        {
            const std::size_t k = layer[m];
            f.u[k] = values[m].first;
            f.v[k] = values[m].second;
            f.flag[k] = VectorFlag::replaced;
            known[k] = 1;
            filled.push_back(k);
            progress = true;
        }
        remaining.swap(next);
    }

    // Laplace relaxation of the filled vectors only
    for (int sweep = 0; sweep < sweeps_; ++sweep)
    {
        for (std::size_t k : filled)
        {
            const int i = static_cast<int>(k % nx), j = static_cast<int>(k / nx);
            double su = 0, sv = 0;
            int n = 0;
            const int di[4] = {-1, 1, 0, 0}, dj[4] = {0, 0, -1, 1};
            for (int d = 0; d < 4; ++d)
            {
                const int a = i + di[d], b = j + dj[d];
                if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
                const std::size_t q = f.index(a, b);
                if (!known[q]) continue;
                su += f.u[q]; sv += f.v[q]; ++n;
            }
            if (n > 0) { f.u[k] = su / n; f.v[k] = sv / n; }
        }
    }

    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k : remaining)
    {
        f.u[k] = nan;
        f.v[k] = nan;
        f.flag[k] = VectorFlag::masked;
    }
    return filled.size();
}

} // namespace gf
