/*---------------------------------------------------------------------------*\
Description
    Internal: the typed conversions behind Dictionary::lookup<T>. Each overload
    reads an entry's tokens into one C++ type; `expected` (may be null) is the
    unit asked for, and the value is converted into it.
\*---------------------------------------------------------------------------*/
#pragma once

#include <string>
#include <vector>

namespace gf
{

class Dictionary;
struct Entry;
struct Unit;

namespace detail
{

void convert(const Dictionary& d, const Entry& e, double& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, float& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, int& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, long& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, bool& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, std::string& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, std::vector<double>& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, std::vector<int>& v, const Unit* expected);
void convert(const Dictionary& d, const Entry& e, std::vector<std::string>& v, const Unit* expected);

} // namespace detail


template<class T>
T Dictionary::lookup(const std::string& key) const
{
    T value{};
    detail::convert(*this, lookupEntry(key), value, nullptr);
    return value;
}

template<class T>
T Dictionary::lookupOrDefault(const std::string& key, const T& deflt) const
{
    const Entry* e = findEntry(key);
    if (!e) return deflt;
    T value{};
    detail::convert(*this, *e, value, nullptr);
    return value;
}

template<class T>
T Dictionary::lookup(const std::string& key, const std::string& units) const
{
    const Unit unit = Unit::parse(units);
    T value{};
    detail::convert(*this, lookupEntry(key), value, &unit);
    return value;
}

template<class T>
T Dictionary::lookupOrDefault
(
    const std::string& key, const std::string& units, const T& deflt
) const
{
    const Unit unit = Unit::parse(units);
    const Entry* e = findEntry(key);
    if (!e) return deflt;
    T value{};
    detail::convert(*this, *e, value, &unit);
    return value;
}

} // namespace gf
