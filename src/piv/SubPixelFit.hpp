/*---------------------------------------------------------------------------*\
Description
    gf::SubPixelFit: the sub-pixel position of a correlation peak.

    Methods (run-time selection by keyword):
        gauss2x3    two independent 3-point Gaussian fits, along x and along y
                    (Willert & Gharib 1991; PIVlab's default)
        gauss2D     least-squares 2D Gaussian on the 3x3 neighbourhood
                    (ln R = a + b x + c y + d x^2 + e y^2 + f x y;
                    Nobach & Honkanen 2005)
        centroid    3-point centroid

    The Gaussian fits need positive values: if a logarithm is undefined (a
    value <= 0 once the plane minimum is taken away) or the fit has no
    maximum, the centroid is used instead and `fallback` is set.

Usage
    gf::SubPixelFit fit(gf::SubPixelFit::Method::gauss2x3);
    gf::SubPixelResult r = fit.fit(plane, P, peak);
    double dx = peak.ix - P/2 + r.dx;
\*---------------------------------------------------------------------------*/
#pragma once

#include "piv/CorrelationPeak.hpp"

#include <string>
#include <vector>

namespace gf
{

struct SubPixelResult
{
    double dx = 0.0, dy = 0.0;    //!< offset from the peak cell, in (-1, 1)
    bool fallback = false;        //!< the centroid was used
};

class SubPixelFit
{
public:
    enum class Method { gauss2x3, gauss2D, centroid };

    explicit SubPixelFit(Method method = Method::gauss2x3) : method_(method) {}

    Method method() const { return method_; }

    //- The peak must not be on the border of the plane
    SubPixelResult fit(const float* plane, int planeSize, const CorrelationPeak& peak) const;

    static Method methodFromName(const std::string& name);
    static std::vector<std::string> methodNames();   //!< sorted

private:
    Method method_;
};

} // namespace gf
