/*---------------------------------------------------------------------------*\
Description
    gf::ObservableLayout: which observables are compared and on which bins,
    and how they stack into one vector: the profiles `velocity` and
    `temperature` (one entry per bin, in bin order from the base up), the
    scalars `flowHeight` and `surfaceVelocity`, and for an erodible bed the
    profile in time `boundaryTrace` (erosion depth at the measured trace
    times, ChuteObservables::traceTime), in the order requested.
    A model's profiles are interpolated linearly onto the measured bins
    (held constant beyond its first and last bin).

Usage
    gf::ObservableLayout layout = gf::ObservableLayout::forMeasured(
        {"velocity", "temperature", "flowHeight", "surfaceVelocity"}, measured);
    Eigen::VectorXd y = layout.stack(measured);
    for (const gf::ObservableBlock& b : layout.blocks()) ... y.segment(b.begin, b.size)
\*---------------------------------------------------------------------------*/
#pragma once

#include "discrepancy/ChuteObservables.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace gf
{

struct ObservableBlock
{
    std::string name;
    std::size_t begin = 0;
    std::size_t size = 0;
    bool profile = false;
};

class ObservableLayout
{
public:
    //- Throws gf::Error for an unknown or repeated name (the message lists the valid ones)
    ObservableLayout(const std::vector<std::string>& observables, std::vector<double> binZ,
                     std::vector<double> traceTime = {});

    //- The trace times where the measurement has a finite erosion depth, and
    //  the bins where it has finite u and T and whose centre is
    //  at least `surfaceMargin` below the measured flow height (the sparse
    //  surface layer is represented by flowHeight and surfaceVelocity)
    static ObservableLayout forMeasured
    (
        const std::vector<std::string>& observables, const ChuteObservables& measured,
        double surfaceMargin = 0.0
    );

    //- boundaryTrace, flowHeight, holdup, solidFraction, surfaceVelocity, temperature, velocity
    static const std::vector<std::string>& validObservables();

    Eigen::VectorXd stack(const ChuteObservables& o) const;
    //- The inverse of stack: observables on this layout's bins and trace times (profile
    //  entries of blocks not in the layout are 0); for synthetic measured data in studies
    ChuteObservables unstack(const Eigen::VectorXd& v) const;

    const std::vector<ObservableBlock>& blocks() const { return blocks_; }
    const ObservableBlock& block(const std::string& name) const;
    bool has(const std::string& name) const;
    const std::vector<double>& binZ() const { return binZ_; }
    const std::vector<double>& traceTime() const { return traceTime_; }
    std::size_t size() const { return size_; }

private:
    std::vector<ObservableBlock> blocks_;
    std::vector<double> binZ_;
    std::vector<double> traceTime_;
    std::size_t size_ = 0;
};

} // namespace gf
