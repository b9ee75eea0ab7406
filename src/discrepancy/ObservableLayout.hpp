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

    Several experiments (a designed second experiment: the same chute at
    another width): combine() stacks the layouts of the experiments, each on
    its own bins, into one vector; the blocks of the first keep their names,
    the others' are prefixed with the experiment's name ("wide/velocity").
    A block knows its observable and its experiment; stack() then takes the
    observables of every experiment, in order.

Usage
    gf::ObservableLayout layout = gf::ObservableLayout::forMeasured(
        {"velocity", "temperature", "flowHeight", "surfaceVelocity"}, measured);
    Eigen::VectorXd y = layout.stack(measured);
    for (const gf::ObservableBlock& b : layout.blocks()) ... y.segment(b.begin, b.size)
    gf::ObservableLayout both = gf::ObservableLayout::combine({"", "wide"}, {narrow, wide});
    Eigen::VectorXd y2 = both.stack({narrowObservables, wideObservables});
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
    std::string name;               //!< "velocity", or "wide/velocity" in a later experiment
    std::string observable;         //!< "velocity"
    std::size_t experiment = 0;
    std::size_t begin = 0;
    std::size_t size = 0;
    bool profile = false;
};

class ObservableLayout
{
public:
    //- Throws gf::Error for an unknown or repeated name (the message lists the valid ones)
    ObservableLayout(const std::vector<std::string>& observables, std::vector<double> binZ,
                     std::vector<double> traceTime = {}, std::vector<double> crossY = {});

    //- The trace times where the measurement has a finite erosion depth, and
    //  the bins where it has finite u and T and whose centre is
    //  at least `surfaceMargin` below the measured flow height (the sparse
    //  surface layer is represented by flowHeight and surfaceVelocity), and the
    //  cross-slope bins (distance from the wall) where it has a finite surface velocity
    static ObservableLayout forMeasured
    (
        const std::vector<std::string>& observables, const ChuteObservables& measured,
        double surfaceMargin = 0.0
    );

    //- boundaryTrace, crossSlope, flowHeight, holdup, solidFraction, surfaceVelocity, temperature,
    //  velocity
    static const std::vector<std::string>& validObservables();

    //- The layouts of several experiments, stacked in order; names[0] may be empty (the
    //  first experiment's blocks keep their names), the others must be distinct words
    static ObservableLayout combine(const std::vector<std::string>& names,
                                    const std::vector<ObservableLayout>& parts);
    //- How many experiments (1 unless combined), the layout and name of one
    std::size_t experiments() const { return parts_.empty() ? 1 : parts_.size(); }
    const ObservableLayout& experiment(std::size_t i) const { return parts_.empty() ? *this : parts_.at(i); }
    std::string experimentName(std::size_t i) const { return parts_.empty() ? "" : names_.at(i); }
    //- The layout of some of the blocks (full names, in this layout's order)
    ObservableLayout subset(const std::vector<std::string>& blockNames) const;

    //- One experiment's observables (throws for a combined layout)
    Eigen::VectorXd stack(const ChuteObservables& o) const;
    //- Every experiment's observables, in order (one for a layout that is not combined)
    Eigen::VectorXd stack(const std::vector<ChuteObservables>& o) const;
    //- The inverse of stack: observables on this layout's bins and trace times (profile
    //  entries of blocks not in the layout are 0); for synthetic measured data in studies
    //  (one experiment: throws for a combined layout)
    ChuteObservables unstack(const Eigen::VectorXd& v) const;

    const std::vector<ObservableBlock>& blocks() const { return blocks_; }
    const ObservableBlock& block(const std::string& name) const;
    bool has(const std::string& name) const;
    const std::vector<double>& binZ() const { return binZ_; }
    const std::vector<double>& traceTime() const { return traceTime_; }
    const std::vector<double>& crossY() const { return crossY_; }
    std::size_t size() const { return size_; }

private:
    std::vector<ObservableBlock> blocks_;
    std::vector<double> binZ_;
    std::vector<double> traceTime_;
    std::vector<double> crossY_;    //!< crossSlope bins: distance from the wall [m]
    std::size_t size_ = 0;
    std::vector<ObservableLayout> parts_;   //!< the experiments of a combined layout
    std::vector<std::string> names_;
};

} // namespace gf
