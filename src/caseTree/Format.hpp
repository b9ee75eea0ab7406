/*---------------------------------------------------------------------------*\
Description
    Numbers and lists as text, for logs, reports, dictionaries and generated
    inputs: one place for the formats so that every stage writes them the same way.

Usage
    gf::formatNumber(2.3148e-6)        // "2.3148e-06" (10 significant digits)
    gf::formatNumber(1.0/3.0, 17)      // round-trip exact
    gf::formatFixed(84.2, 1)           // "84.2"
    gf::joined({"a", "b"}, " + ")      // "a + b"
\*---------------------------------------------------------------------------*/
#pragma once

#include <string>
#include <vector>

namespace gf
{

//- Shortest of fixed/scientific with `significant` digits (as std::ostream does)
std::string formatNumber(double value, int significant = 10);

//- Fixed notation with `decimals` digits after the point
std::string formatFixed(double value, int decimals);

//- The words with `separator` between them ("" for none)
std::string joined(const std::vector<std::string>& words, const std::string& separator = ", ");

} // namespace gf
