#include "caseTree/Format.hpp"

#include <cstdio>
#include <sstream>

namespace gf
{

std::string formatNumber(double value, int significant)
{
    std::ostringstream out;
    out.precision(significant);
    out << value;
    return out.str();
}

std::string formatFixed(double value, int decimals)
{
    char text[64];
    std::snprintf(text, sizeof(text), "%.*f", decimals, value);
    return text;
}

} // namespace gf
