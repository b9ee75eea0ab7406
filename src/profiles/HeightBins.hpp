/*---------------------------------------------------------------------------*\
Description
    Height intervals of a granular-temperature profile (paper §2.5: "each flow
    is divided vertically at height intervals of 1 d43"), measured from
    baseTop, the top of the rough base.

    Bin i covers [baseTop + i*binHeight, baseTop + (i+1)*binHeight): closed
    below, open above. A point exactly on an edge belongs to the bin above it.
    So that a height computed as baseTop + i*binHeight in floating point lands
    in bin i however it rounds, a point less than edgeTolerance bin heights
    below an edge counts as on the edge. Points below baseTop or at/above the
    top edge of the last bin are outside (index -1).

Usage
    gf::HeightBins bins(baseTop, d43, 30);                  // 30 bins of 1 d43
    gf::HeightBins b = gf::HeightBins::covering(baseTop, d43, zMax);
    int i = bins.index(z);          // -1 when outside
    double zc = bins.centre(i);     // chute frame (z = 0 floor)
    double above = bins.centreAboveBase(i);
\*---------------------------------------------------------------------------*/
#pragma once

namespace gf
{

class HeightBins
{
public:
    //- Fraction of a bin height by which a point below an edge still counts as on it
    static constexpr double edgeTolerance = 1e-9;

    HeightBins() = default;
    //- Throws gf::Error when binHeight <= 0 or count < 1
    HeightBins(double baseTop, double binHeight, int count);
    //- Enough bins that zTop (inclusive) lies inside the last one
    static HeightBins covering(double baseTop, double binHeight, double zTop);

    int size() const { return count_; }
    double baseTop() const { return baseTop_; }
    double binHeight() const { return binHeight_; }

    //- Bin of height z (chute frame), -1 outside
    int index(double z) const;
    //- Bin that z would fall in if there were infinitely many bins (may be < 0 or >= size)
    long unboundedIndex(double z) const;

    double lower(int i) const { return baseTop_ + i*binHeight_; }
    double upper(int i) const { return baseTop_ + (i + 1)*binHeight_; }
    double centre(int i) const { return baseTop_ + (i + 0.5)*binHeight_; }
    double centreAboveBase(int i) const { return (i + 0.5)*binHeight_; }
    double top() const { return upper(count_ - 1); }

    //- Same base and bin height within `relativeTolerance` of a bin height
    bool compatible(const HeightBins& other, double relativeTolerance = 1e-3) const;

private:
    double baseTop_ = 0.0;
    double binHeight_ = 1.0;
    int count_ = 0;
};

} // namespace gf
