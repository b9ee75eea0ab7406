/*---------------------------------------------------------------------------*\
Description
    Erosion law `bernard2014`: Bernard et al. 2014 as written in the paper
    (§4.4, eqs 7-9):

        dh/dt = d43 / t_er                                   (7)
        t_er  = (m / F) v_f + (d43 - D) / v_f                (8)
        F     = m dv_f/dt                                    (9)

    so that t_er = v_f / (dv_f/dt) + (d43 - D)/v_f (the grain mass cancels).
    An accelerating flow erodes, a decelerating one deposits (t_er < 0).
    D is the distance an entrained grain travels in the interval.

    Regularisation (ours): t_er -> 0 when a strong deceleration cancels the
    two terms, and the rate would diverge. |t_er| is therefore kept >= d43/v_f,
    the time the flow takes to move one grain diameter, i.e. |rate| <= v_f.
    No flow (v_f <= 0 or h <= 0) or no acceleration: rate 0.

    Property            | Description                            | Default | Units
    entrainmentDistance | D of eq 8 (calibrated parameter)       | 0       | m (< d43)

Usage
    bulking { models (bernard2014); bernard2014Coeffs { entrainmentDistance 2e-4 [m]; } }
\*---------------------------------------------------------------------------*/
#pragma once

#include "bulking/ErosionLaw.hpp"

namespace gf
{

class Bernard2014 : public ErosionLaw
{
public:
    Bernard2014(const Dictionary& coeffs, double d43);

    std::string type() const override { return "bernard2014"; }
    double erosionRate(const FlowState& flow) const override;

    std::vector<std::string> parameterNames() const override { return {"entrainmentDistance"}; }
    double parameter(const std::string& name) const override;
    void setParameter(const std::string& name, double value) override;
    std::pair<double, double> parameterRange(const std::string& name) const override;
    bool logarithmicRange(const std::string&) const override { return false; }
    std::string parameterUnits(const std::string&) const override { return "m"; }

private:
    double d43_;
    double entrainmentDistance_;
};

} // namespace gf
