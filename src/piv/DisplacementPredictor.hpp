/*---------------------------------------------------------------------------*\
Description
    gf::DisplacementPredictor: the displacement of a finished pass as a
    continuous field, for the next pass. Vectors without data (masked) are
    first filled from their neighbours (only for the predictor; the output
    keeps them masked), then the grid is interpolated bilinearly between
    window centres and held constant beyond the outermost centres.

Usage
    gf::DisplacementPredictor pred(field);
    double u, v; pred.at(x, y, u, v);
    gf::PivImage du, dv; pred.toPixels(width, height, du, dv);
    pred.forEachPixelRow(width, height, [&](int y, const float* du, const float* dv) { ... });
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/PivImage.hpp"
#include "piv/VectorField.hpp"

#include <functional>

namespace gf
{

class DisplacementPredictor
{
public:
    //- A zero predictor
    DisplacementPredictor() = default;
    explicit DisplacementPredictor(const VectorField& field);

    bool zero() const { return u_.empty(); }
    void at(double x, double y, double& u, double& v) const;
    //- Displacement at the centre of every pixel
    void toPixels(int width, int height, PivImage& du, PivImage& dv) const;

    //- The same values as toPixels, one image row at a time (rows threaded
    //  with OpenMP), without storing the two images
    using RowFunction = std::function<void(int y, const float* du, const float* dv)>;
    void forEachPixelRow(int width, int height, const RowFunction& f) const;

private:
    WindowGrid grid_;
    std::vector<double> u_, v_;
};

} // namespace gf
