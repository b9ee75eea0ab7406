/*---------------------------------------------------------------------------*\
Description
    gf::DebulkingTerm: the debulking (re-compaction / deposition) term an
    erosion law can carry (paper §4.4: the laws "do not capture the
    oscillation" between bulking and debulking of the bed). While the flow
    slows (dv_f/dt < 0) or has stopped (v_f <= 0 or h <= 0), the material it
    has bulked out of the bed returns to it at a rate proportional to the
    eroded depth:

        de/dt = erosionRate(flow) - k s(flow) max(e, 0)

    e erosion depth, k = debulkingRate [1/s], s = 1 while slowing or stopped,
    0 otherwise. Absent at k = 0 (the law alone). It returns only bulked
    material: it never raises the bed above its initial level by itself.
    An accelerating flow then erodes and a decelerating one refills the bed,
    so the bed level oscillates with the surges of the flow.

    Integration (gf::predictBedLevel): trapezoidal, implicit in the
    relaxation term, so that a step k dt > 2 stays stable:
        e_i = (e_{i-1} + dt/2 (E_{i-1} + E_i) - dt/2 k_{i-1} e_{i-1}) / (1 + dt/2 k_i)
    with k_j = k s_j (0 while e_{i-1} <= 0).

    Property      | Description                                  | Default | Units
    debulkingRate | k, in bulking or in <law>Coeffs (wins)       | 0       | 1/s

Usage
    bulking { debulkingRate 2 [1/s]; fagentsBaloga2006Coeffs { debulkingRate 3 [1/s]; } }
    gf::DebulkingTerm d = gf::DebulkingTerm::read(bulking, coeffs);
    gf::BedLevelPrediction p = gf::predictBedLevel(*law, series, d);
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/ErosionLaw.hpp"

namespace gf
{

class DebulkingTerm
{
public:
    //- Absent (k = 0)
    DebulkingTerm() = default;
    //- Throws gf::Error for k < 0 or not finite
    explicit DebulkingTerm(double rate);

    //- `debulkingRate` of the law's coefficients, else of the bulking dictionary, else 0
    static DebulkingTerm read(const Dictionary& bulking, const Dictionary& lawCoeffs);

    static const char* keyword() { return "debulkingRate"; }

    double rate() const { return rate_; }
    bool absent() const { return rate_ == 0.0; }
    //- k s(flow) [1/s]: the relaxation rate of the bulked depth in this state
    double relaxation(const FlowState& flow) const;

private:
    double rate_ = 0.0;
};

} // namespace gf
