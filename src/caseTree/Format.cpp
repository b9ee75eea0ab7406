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

std::string joined(const std::vector<std::string>& words, const std::string& separator)
{
    std::string s;
    for (const std::string& w : words) s += (s.empty() ? "" : separator) + w;
    return s;
}

} // namespace gf
