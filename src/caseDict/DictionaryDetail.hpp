/*---------------------------------------------------------------------------*\
Description
    What Dictionary.cpp and DictionaryConvert.cpp share (not for users of
    gf::Dictionary): the text of tokens as written, the unit a message
    suggests.
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Dictionary.hpp"

#include <string>
#include <vector>

namespace gf
{
namespace detail
{

//- Tokens as written in a dictionary (strings quoted, no space inside () and [])
std::string joinTokens(const std::vector<Token>& tokens);

//- The unit a "needs units" message suggests: the one the code reads in, but an angle in
//  degrees (the code reads radians; a user writes `slope 38 [deg]`)
std::string unitHint(const std::string& units);

} // namespace detail
} // namespace gf
