/*---------------------------------------------------------------------------*\
Description
    gf::Dictionary's conversions of an entry's tokens to values (numbers
    with units, integers, words, lists; Dictionary.hpp), and lookupUnit.
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"

#include "caseDict/DictionaryDetail.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gf
{

// * * * * * * * * * * * * * * * Conversions * * * * * * * * * * * * * * * * //

namespace detail
{

namespace
{

//- Split value tokens into the value part and an optional trailing [unit]
std::vector<Token> valuePart(const Entry& e, std::string* unitText)
{
    std::vector<Token> t = e.tokens;
    unitText->clear();
    if (t.size() >= 3 && t.back().kind == Token::Kind::punctuation && t.back().text == "]")
    {
        std::size_t open = t.size() - 1;
        while (open > 0 && t[open].text != "[") --open;
        if (t[open].text == "[")
        {
            for (std::size_t k = open + 1; k + 1 < t.size(); ++k)
            {
                *unitText += (unitText->empty() ? "" : " ") + t[k].text;
            }
            t.resize(open);
        }
    }
    return t;
}

//- The unit written in an entry, parsed; an unknown one is an error at the entry
Unit entryUnit(const Dictionary& d, const Entry& e, const std::string& unitText)
{
    try
    {
        return Unit::parse(unitText);
    }
    catch (const Error& err)
    {
        throw Error("keyword '" + e.keyword + "': " + err.message())
            .at(e.file, e.line).inDictionary(d.path()).forKeyword(e.keyword);
    }
}

double unitFactor(const Dictionary& d, const Entry& e, const std::string& unitText,
                  const Unit* expected, const std::string& example)
{
    if (!expected)
    {
        if (unitText.empty()) return 1.0;
        const Unit given = entryUnit(d, e, unitText);
        if (given.dimension.dimensionless() && given.d43Power == 0) return given.toSI;
        throw Error("keyword '" + e.keyword + "' takes a plain number here, not one in ["
                    + unitText + "]").at(e.file, e.line).inDictionary(d.path()).forKeyword(e.keyword);
    }
    if (unitText.empty())
    {
        if (expected->dimension.dimensionless() && expected->d43Power == 0) return 1.0/expected->toSI;
        throw Error("keyword '" + e.keyword + "' needs units, e.g. " + example + " ["
                    + unitHint(expected->text) + "]").at(e.file, e.line).inDictionary(d.path()).forKeyword(e.keyword);
    }
    const Unit given = entryUnit(d, e, unitText);
    try
    {
        return given.factorTo(*expected, d.d43());
    }
    catch (const Error& err)
    {
        throw Error("keyword '" + e.keyword + "': " + err.message())
            .at(e.file, e.line).inDictionary(d.path()).forKeyword(e.keyword);
    }
}

Error typeError(const Dictionary& d, const Entry& e, const std::string& expected)
{
    const std::string found = e.isDict() ? std::string("a dictionary") : "'" + joinTokens(e.tokens) + "'";
    return Error("keyword '" + e.keyword + "' expects " + expected + ", found " + found)
        .at(e.file, e.line).inDictionary(d.path()).forKeyword(e.keyword);
}

Error rangeError(const Dictionary& d, const Entry& e, const Token& t)
{
    return Error("keyword '" + e.keyword + "': the number " + t.text + " is out of range")
        .at(e.file, e.line).inDictionary(d.path()).forKeyword(e.keyword);
}

double numberOf(const Dictionary& d, const Entry& e, const Token& t)
{
    if (t.kind != Token::Kind::number) throw typeError(d, e, "a number");
    try
    {
        return t.number();
    }
    catch (const std::out_of_range&)
    {
        throw rangeError(d, e, t);
    }
}

//- An integer read through an optional unit: the converted value must be whole
long integerOf(const Dictionary& d, const Entry& e, const Token& t, double factor)
{
    if (t.kind != Token::Kind::number) throw typeError(d, e, "an integer");
    double value = 0;
    if (factor == 1.0 && t.integer)
    {
        try
        {
            return std::stol(t.text);
        }
        catch (const std::out_of_range&)
        {
            throw rangeError(d, e, t);
        }
    }
    value = numberOf(d, e, t)*factor;
    const double rounded = std::round(value);
    if (std::abs(value - rounded) > 1e-9*std::max(1.0, std::abs(value))
     || std::abs(rounded) > static_cast<double>(std::numeric_limits<long>::max()))
    {
        throw typeError(d, e, "an integer");
    }
    return static_cast<long>(rounded);
}

std::vector<Token> listItems(const Dictionary& d, const Entry& e, const std::vector<Token>& t,
                             const std::string& what)
{
    if (e.isDict() || t.size() < 2 || t.front().text != "(" || t.back().text != ")")
    {
        throw typeError(d, e, "a list " + what + " in ( )");
    }
    std::vector<Token> items(t.begin() + 1, t.end() - 1);
    for (const Token& item : items)
    {
        if (item.kind == Token::Kind::punctuation)
        {
            throw typeError(d, e, "a flat list " + what);
        }
    }
    return items;
}

} // namespace


void convert(const Dictionary& d, const Entry& e, double& v, const Unit* expected)
{
    if (e.isDict()) throw typeError(d, e, "a number");
    std::string unitText;
    const std::vector<Token> t = valuePart(e, &unitText);
    if (t.size() != 1) throw typeError(d, e, "one number");
    const double raw = numberOf(d, e, t[0]);
    v = raw*unitFactor(d, e, unitText, expected, t[0].text);
}

void convert(const Dictionary& d, const Entry& e, float& v, const Unit* expected)
{
    double value = 0;
    convert(d, e, value, expected);
    v = static_cast<float>(value);
}

void convert(const Dictionary& d, const Entry& e, long& v, const Unit* expected)
{
    if (e.isDict()) throw typeError(d, e, "an integer");
    std::string unitText;
    const std::vector<Token> t = valuePart(e, &unitText);
    if (t.size() != 1 || t[0].kind != Token::Kind::number || (!expected && !t[0].integer))
    {
        throw typeError(d, e, "an integer");
    }
    v = integerOf(d, e, t[0], unitFactor(d, e, unitText, expected, t[0].text));
}

void convert(const Dictionary& d, const Entry& e, int& v, const Unit* expected)
{
    long value = 0;
    convert(d, e, value, expected);
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
    {
        throw typeError(d, e, "an integer in the range of int");
    }
    v = static_cast<int>(value);
}

void convert(const Dictionary& d, const Entry& e, bool& v, const Unit*)
{
    if (!e.isDict() && e.tokens.size() == 1 && e.tokens[0].kind == Token::Kind::word)
    {
        const std::string& w = e.tokens[0].text;
        if (w == "yes" || w == "on" || w == "true") { v = true; return; }
        if (w == "no" || w == "off" || w == "false") { v = false; return; }
    }
    throw typeError(d, e, "a switch (yes/no, on/off, true/false)");
}

void convert(const Dictionary& d, const Entry& e, std::string& v, const Unit*)
{
    if (!e.isDict() && e.tokens.size() == 1
     && (e.tokens[0].kind == Token::Kind::word || e.tokens[0].kind == Token::Kind::string))
    {
        v = e.tokens[0].text;
        return;
    }
    if (!e.isDict() && e.tokens.size() == 1 && e.tokens[0].kind == Token::Kind::number)
    {
        throw Error("keyword '" + e.keyword + "' expects a word, found the number " + e.tokens[0].text)
            .at(e.file, e.line).inDictionary(d.path()).forKeyword(e.keyword);
    }
    throw typeError(d, e, "a word");
}

void convert(const Dictionary& d, const Entry& e, std::vector<double>& v, const Unit* expected)
{
    std::string unitText;
    const std::vector<Token> t = valuePart(e, &unitText);
    const std::vector<Token> items = listItems(d, e, t, "of numbers");
    const double factor = unitFactor(d, e, unitText, expected, items.empty() ? "1" : items[0].text);
    v.clear();
    for (const Token& item : items) v.push_back(numberOf(d, e, item)*factor);
}

void convert(const Dictionary& d, const Entry& e, std::vector<int>& v, const Unit* expected)
{
    std::string unitText;
    const std::vector<Token> t = valuePart(e, &unitText);
    const std::vector<Token> items = listItems(d, e, t, "of integers");
    const double factor = unitFactor(d, e, unitText, expected, items.empty() ? "1" : items[0].text);
    v.clear();
    for (const Token& item : items)
    {
        if (item.kind != Token::Kind::number || (!expected && !item.integer))
        {
            throw typeError(d, e, "a list of integers");
        }
        const long value = integerOf(d, e, item, factor);
        if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
        {
            throw rangeError(d, e, item);
        }
        v.push_back(static_cast<int>(value));
    }
}

void convert(const Dictionary& d, const Entry& e, std::vector<std::string>& v, const Unit*)
{
    const std::vector<Token> items = listItems(d, e, e.tokens, "of words");
    v.clear();
    for (const Token& item : items)
    {
        if (item.kind == Token::Kind::number) throw typeError(d, e, "a list of words");
        v.push_back(item.text);
    }
}

} // namespace detail


std::optional<Unit> Dictionary::lookupUnit(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    std::string unitText;
    detail::valuePart(e, &unitText);
    if (unitText.empty()) return std::nullopt;
    return detail::entryUnit(*this, e, unitText);
}

} // namespace gf
