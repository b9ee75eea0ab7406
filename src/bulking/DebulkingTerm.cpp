/*---------------------------------------------------------------------------*\
Description
    gf::DebulkingTerm (see the header).
\*---------------------------------------------------------------------------*/
#include "bulking/DebulkingTerm.hpp"

#include "caseDict/Error.hpp"

#include <cmath>
#include <sstream>

namespace gf
{

namespace
{

constexpr double fastestDebulking = 1e6;   // 1/s

} // namespace

DebulkingTerm::DebulkingTerm(double rate)
:
    rate_(rate)
{
    if (!(std::isfinite(rate) && rate >= 0.0))
    {
        std::ostringstream msg;
        msg << "bulking: debulkingRate " << rate << " must be >= 0";
        throw Error(msg.str()).forKeyword(keyword());
    }
}


DebulkingTerm DebulkingTerm::read(const Dictionary& bulking, const Dictionary& lawCoeffs)
{
    const Dictionary& d = lawCoeffs.found(keyword()) ? lawCoeffs : bulking;
    if (!d.found(keyword())) return DebulkingTerm();
    // the documented range, at its line: a rate of 1e6 1/s returns the bed within a microsecond
    return DebulkingTerm(d.requireRange(keyword(), d.lookup<double>(keyword(), "1/s"), 0, fastestDebulking,
                                        true, "1/s"));
}


double DebulkingTerm::relaxation(const FlowState& flow) const
{
    if (rate_ == 0.0) return 0.0;
    const bool stopped = !(flow.velocity > 0.0) || !(flow.thickness > 0.0);
    return stopped || flow.acceleration < 0.0 ? rate_ : 0.0;
}

} // namespace gf
