/*---------------------------------------------------------------------------*\
Description
    gf::CorrelationPeak: the highest and second-highest peak of a correlation
    plane. A peak on the outermost row or column of the plane cannot be fitted
    with its neighbours and is reported `onBorder` (the chain rejects it).
    The second peak is the highest value farther than `exclusionRadius` cells
    (Chebyshev distance) from the first. The peak ratio is computed on the
    plane shifted so that its minimum is zero (as PIVlab does).

Usage
    gf::CorrelationPeak p = gf::CorrelationPeak::find(plane, P);
    if (!p.onBorder) ratio = p.peakRatio();
\*---------------------------------------------------------------------------*/
#pragma once

namespace gf
{

struct CorrelationPeak
{
    int ix = 0, iy = 0;            //!< cell of the highest value
    double value = 0.0;            //!< plane value there
    double secondValue = 0.0;      //!< highest value outside the exclusion zone
    double minValue = 0.0;         //!< lowest value of the plane
    bool onBorder = false;

    //- (first - min)/(second - min); large when the second peak vanishes
    double peakRatio() const;

    static CorrelationPeak find(const float* plane, int planeSize, int exclusionRadius = 2);
};

} // namespace gf
