/*---------------------------------------------------------------------------*\
Description
    Frame-by-frame profiles for flows that never become steady (paper §2.5,
    §3.3.2, Fig 9): instead of a time average, each frame gives

    - mean vx, vz per height bin over a column `columnWidth` wide (23 d43 in
      the paper), centred at x = columnCentre;
    - T = 1/2 (var vx + var vz) per height bin from the spatial variance of
      the samples inside a narrower region `regionWidth` wide (10 d43),
      centred on the same x, within that one frame: "the variance was
      calculated instantaneously ... within a single frame by comparing the
      velocity variance of the particles in a narrow region (10 d43) of the
      same frame".

    Samples are weighted as given (volume for DEM, 1 for PIV). Bins without
    samples are NaN; a bin with a single sample has T = 0 (no spread).
    The result is a time x height map per quantity.

Usage
    gf::TransientProfiles maps(bins, xCentre, 23*d43, 10*d43);
    maps.addFrame(t, field.validSamples());
    maps.times()[k], maps.meanX()[k][bin], maps.temperature()[k][bin]
\*---------------------------------------------------------------------------*/
#pragma once

#include "profiles/ProfileAccumulator.hpp"

#include <vector>

namespace gf
{

class TransientProfiles
{
public:
    using Map = std::vector<std::vector<double>>;   //!< [frame][bin]

    TransientProfiles(const HeightBins& bins, double columnCentre, double columnWidth,
                      double regionWidth);

    void addFrame(double time, const std::vector<VelocitySample>& samples);

    const HeightBins& bins() const { return bins_; }
    const std::vector<double>& times() const { return times_; }
    const Map& meanX() const { return meanX_; }
    const Map& meanZ() const { return meanZ_; }
    const Map& temperature() const { return temperature_; }
    const Map& columnSamples() const { return columnSamples_; }
    const Map& regionSamples() const { return regionSamples_; }

private:
    HeightBins bins_;
    double centre_, columnHalfWidth_, regionHalfWidth_;
    std::vector<double> times_;
    Map meanX_, meanZ_, temperature_, columnSamples_, regionSamples_;
};

} // namespace gf
