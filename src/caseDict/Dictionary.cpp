#include "caseDict/Dictionary.hpp"

#include "caseDict/DictionaryDetail.hpp"
#include "caseDict/DictionaryParser.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace gf
{

std::string detail::unitHint(const std::string& units)
{
    return units == "rad" ? "deg" : units;
}

namespace
{
using detail::unitHint;

std::string shortNumber(double value)
{
    std::ostringstream s;
    s << value;
    return s.str();
}
} // namespace


// * * * * * * * * * * * * * * * Tokens and values * * * * * * * * * * * * * //

double Token::number() const
{
    return std::stod(text);
}

namespace
{

std::string tokenText(const Token& t)
{
    if (t.kind == Token::Kind::string)
    {
        std::string quoted = "\"";
        for (char c : t.text)
        {
            if (c == '"' || c == '\\') quoted += '\\';
            quoted += c;
        }
        return quoted + "\"";
    }
    return t.text;
}

} // namespace


std::string detail::joinTokens(const std::vector<Token>& tokens)
{
    std::string out;
    bool noSpace = true;
    for (const Token& t : tokens)
    {
        const bool closing = t.kind == Token::Kind::punctuation && (t.text == ")" || t.text == "]");
        if (!noSpace && !closing) out += ' ';
        out += tokenText(t);
        noSpace = t.kind == Token::Kind::punctuation && (t.text == "(" || t.text == "[");
    }
    return out;
}

namespace
{
using detail::joinTokens;

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t above = row[j];
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1]))
                           == std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates)
{
    std::string best;
    std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
    for (const std::string& c : candidates)
    {
        const std::size_t d = editDistance(word, c);
        if (d < bestDistance)
        {
            bestDistance = d;
            best = c;
        }
    }
    const std::size_t allowed = std::max<std::size_t>(2, word.size()/3);
    return bestDistance <= allowed ? best : std::string();
}

std::string sortedList(std::vector<std::string> names)
{
    std::sort(names.begin(), names.end());
    std::string out;
    for (const std::string& n : names)
    {
        out += (out.empty() ? "" : ", ") + n;
    }
    return out;
}

} // namespace


std::string Entry::valueText() const
{
    if (dict)
    {
        return dict->str();
    }
    return joinTokens(tokens);
}


double Quantity::in(const std::string& units, double d43) const
{
    const Unit target = Unit::parse(units);
    if (!hasUnit)
    {
        if (target.dimension.dimensionless() && target.d43Power == 0)
        {
            return value/target.toSI;
        }
        throw Error("keyword '" + keyword + "' needs units, e.g. " + shortNumber(value)
                    + " [" + unitHint(units) + "]").at(file, line).forKeyword(keyword);
    }
    try
    {
        return value*unit.factorTo(target, d43);
    }
    catch (const Error& e)
    {
        throw Error("keyword '" + keyword + "': " + e.message()).at(file, line).forKeyword(keyword);
    }
}


// * * * * * * * * * * * * * * * Construction * * * * * * * * * * * * * * * //

Dictionary::Dictionary() = default;

Dictionary::Dictionary(const std::string& name)
:
    name_(name)
{}

Dictionary::Dictionary(const Dictionary& other)
:
    name_(other.name_),
    file_(other.file_),
    line_(other.line_),
    parent_(nullptr),
    pathPrefix_(other.parent_ ? other.parent_->path() : other.pathPrefix_),
    d43_(other.d43()),
    entries_(other.entries_)
{
    for (Entry& e : entries_)
    {
        if (e.dict) e.dict = std::make_shared<Dictionary>(*e.dict);
    }
    reparentChildren();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
:
    name_(std::move(other.name_)),
    file_(std::move(other.file_)),
    line_(other.line_),
    parent_(nullptr),
    pathPrefix_(other.parent_ ? other.parent_->path() : std::move(other.pathPrefix_)),
    d43_(other.d43()),
    entries_(std::move(other.entries_))
{
    reparentChildren();
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other)
    {
        Dictionary copy(other);
        *this = std::move(copy);
    }
    return *this;
}

Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    if (this == &other) return *this;
    pathPrefix_ = other.parent_ ? other.parent_->path() : std::move(other.pathPrefix_);
    d43_ = other.d43();
    name_ = std::move(other.name_);
    file_ = std::move(other.file_);
    line_ = other.line_;
    parent_ = nullptr;
    entries_ = std::move(other.entries_);
    reparentChildren();
    return *this;
}

void Dictionary::reparentChildren()
{
    for (Entry& e : entries_)
    {
        if (e.dict) e.dict->parent_ = this;
    }
}

const Dictionary& Dictionary::top() const
{
    const Dictionary* d = this;
    while (d->parent_) d = d->parent_;
    return *d;
}

Dictionary Dictionary::read(const std::string& path)
{
    if (std::filesystem::is_directory(path))
    {
        throw Error("is a folder, not a dictionary file").at(path);
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw Error(std::filesystem::exists(path) ? "cannot read file" : "file does not exist").at(path);
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return parse(buffer.str(), path);
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName)
{
    Dictionary dict(std::filesystem::path(fileName).filename().string());
    dict.file_ = fileName;
    dict.line_ = 1;
    std::vector<std::string> stack;
    if (std::filesystem::exists(fileName))
    {
        stack.push_back(std::filesystem::weakly_canonical(fileName).string());
    }
    DictionaryParser parser(stack);
    parser.parseInto(dict, text, fileName);
    return dict;
}


// * * * * * * * * * * * * * * * * Access * * * * * * * * * * * * * * * * * //

std::string Dictionary::path() const
{
    if (parent_) return parent_->path() + "/" + name_;
    if (!pathPrefix_.empty()) return pathPrefix_ + "/" + name_;
    return name_;
}

std::vector<std::string> Dictionary::keywords() const
{
    std::vector<std::string> keys;
    for (const Entry& e : entries_) keys.push_back(e.keyword);
    return keys;
}

const Entry* Dictionary::findEntry(const std::string& key) const
{
    for (const Entry& e : entries_)
    {
        if (e.keyword == key) return &e;
    }
    return nullptr;
}

bool Dictionary::found(const std::string& key) const
{
    return findEntry(key) != nullptr;
}

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDict();
}

const Entry* Dictionary::findPath(const std::string& path) const
{
    const Dictionary* d = this;
    std::string rest = path;
    while (true)
    {
        const std::size_t slash = rest.find('/');
        const std::string head = rest.substr(0, slash);
        const Entry* e = d->findEntry(head);
        if (!e) return nullptr;
        if (slash == std::string::npos) return e;
        if (!e->isDict()) return nullptr;
        d = e->dict.get();
        rest = rest.substr(slash + 1);
    }
}

const Entry& Dictionary::lookupEntry(const std::string& key) const
{
    const Entry* e = findEntry(key);
    if (!e)
    {
        throw Error::undefinedKeyword(file_, line_, path(), key);
    }
    return *e;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    if (!e.isDict())
    {
        throw Error("keyword '" + key + "' in dictionary '" + path()
                    + "' is not a sub-dictionary (expected '" + key + " { ... }')")
            .at(e.file, e.line).inDictionary(path()).forKeyword(key);
    }
    return *e.dict;
}

Dictionary& Dictionary::subDict(const std::string& key)
{
    return const_cast<Dictionary&>(static_cast<const Dictionary&>(*this).subDict(key));
}

Dictionary Dictionary::subOrEmptyDict(const std::string& key) const
{
    if (found(key)) return subDict(key);
    Dictionary empty(key);
    empty.file_ = file_;
    empty.line_ = line_;
    empty.pathPrefix_ = path();
    empty.d43_ = d43();
    return empty;
}

Quantity Dictionary::lookupQuantity(const std::string& key) const
{
    const Entry& e = lookupEntry(key);
    Quantity q;
    q.keyword = key;
    q.file = e.file;
    q.line = e.line;
    const auto& t = e.tokens;
    if (t.empty() || t[0].kind != Token::Kind::number)
    {
        throw error("keyword '" + key + "' expects a number"
                    + (t.empty() ? std::string() : ", found '" + joinTokens(t) + "'"), key);
    }
    try
    {
        q.value = t[0].number();
    }
    catch (const std::out_of_range&)
    {
        throw error("keyword '" + key + "': the number " + t[0].text + " is out of range", key);
    }
    if (t.size() == 1) return q;
    if (t.size() >= 3 && t[1].text == "[" && t.back().text == "]")
    {
        std::string unitText;
        for (std::size_t k = 2; k + 1 < t.size(); ++k)
        {
            unitText += (unitText.empty() ? "" : " ") + t[k].text;
        }
        try
        {
            q.unit = Unit::parse(unitText);
        }
        catch (const Error& err)
        {
            throw error("keyword '" + key + "': " + err.message(), key);
        }
        q.hasUnit = true;
        return q;
    }
    throw error("keyword '" + key + "' expects one number with optional units such as"
                " 0.04 [mm], found '" + joinTokens(t) + "'", key);
}

std::string Dictionary::lookupChoice
(
    const std::string& key, const std::vector<std::string>& choices
) const
{
    const std::string word = lookup<std::string>(key);
    if (std::find(choices.begin(), choices.end(), word) == choices.end())
    {
        const std::string hint = closest(word, choices);
        throw error("keyword '" + key + "' is '" + word + "' but must be one of: "
                    + sortedList(choices) + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                    key);
    }
    return word;
}

std::string Dictionary::lookupChoiceOrDefault
(
    const std::string& key, const std::vector<std::string>& choices, const std::string& deflt
) const
{
    return found(key) ? lookupChoice(key, choices) : deflt;
}

void Dictionary::setD43(double d43Metres)
{
    const_cast<Dictionary&>(top()).d43_ = d43Metres;
}

double Dictionary::d43() const
{
    return top().d43_;
}

std::vector<Error> Dictionary::keywordErrors(const std::vector<std::string>& known) const
{
    // The keywords valid here, and for each sub-dictionary the paths below it
    std::vector<std::string> here;
    std::map<std::string, std::vector<std::string>> below;
    for (const std::string& path : known)
    {
        const std::size_t slash = path.find('/');
        const std::string first = path.substr(0, slash);
        if (std::find(here.begin(), here.end(), first) == here.end()) here.push_back(first);
        if (slash != std::string::npos) below[first].push_back(path.substr(slash + 1));
    }
    // Where a keyword that is valid elsewhere belongs: "deformation/interpolation"
    auto placesOf = [&known](const std::string& keyword)
    {
        std::vector<std::string> places;
        for (const std::string& path : known)
        {
            const std::size_t slash = path.rfind('/');
            if (slash != std::string::npos && path.compare(slash + 1, std::string::npos, keyword) == 0)
            {
                places.push_back(path);
            }
        }
        return places;
    };

    // "*" stands for any keyword (sizes/*/width: any named size), checked as "*" below it
    const bool anyName = std::find(here.begin(), here.end(), "*") != here.end();
    here.erase(std::remove(here.begin(), here.end(), "*"), here.end());

    std::vector<Error> errors;
    for (const Entry& e : entries_)
    {
        const bool named = std::find(here.begin(), here.end(), e.keyword) != here.end();
        if (named || anyName)
        {
            const auto sub = below.find(named ? e.keyword : "*");
            if (e.isDict() && sub != below.end())
            {
                for (Error& inner : e.dict->keywordErrors(sub->second)) errors.push_back(std::move(inner));
            }
            continue;
        }
        std::string hint;
        if (const std::vector<std::string> places = placesOf(e.keyword); !places.empty())
        {
            for (const std::string& place : places) hint += (hint.empty() ? "'" : "' or '") + place;
            hint = " (did you mean " + hint + "'?)";
        }
        else if (const std::string nearest = closest(e.keyword, here); !nearest.empty())
        {
            hint = " (did you mean '" + nearest + "'?)";
        }
        else
        {
            hint = " (known: " + sortedList(here) + ")";
        }
        Error error("unknown keyword '" + e.keyword + "' in dictionary '" + path() + "'" + hint);
        error.at(e.file, e.line).inDictionary(path()).forKeyword(e.keyword);
        errors.push_back(std::move(error));
    }
    return errors;
}

std::vector<std::string> Dictionary::unknownKeywords(const std::vector<std::string>& known) const
{
    std::vector<std::string> warnings;
    for (const Error& e : keywordErrors(known)) warnings.push_back(e.what());
    return warnings;
}

void Dictionary::checkKeywords(const std::vector<std::string>& known) const
{
    const std::vector<Error> errors = keywordErrors(known);
    if (!errors.empty()) throw errors.front();
}

Error Dictionary::error(const std::string& message, const std::string& key) const
{
    Error e(message);
    const Entry* entry = key.empty() ? nullptr : findEntry(key);
    e.at(entry ? entry->file : file_, entry ? entry->line : line_).inDictionary(path());
    if (!key.empty()) e.forKeyword(key);
    return e;
}

double Dictionary::requireRange
(
    const std::string& key, double value, double lo, double hi, bool closedLow,
    const std::string& unit, bool openHigh
) const
{
    const bool above = closedLow ? value >= lo : value > lo;
    const bool below = openHigh ? value < hi : value <= hi;
    if (!(above && below))
    {
        const std::string u = unit.empty() ? "" : " " + unit;
        std::ostringstream msg;
        msg << std::setprecision(6) << "'" << key << "' = " << value << u << " is outside "
            << (closedLow ? "[" : "(") << lo << ", " << hi << (openHigh ? ")" : "]") << u;
        throw error(msg.str(), key);
    }
    return value;
}


// * * * * * * * * * * * * * * * * * Edit * * * * * * * * * * * * * * * * * //

} // namespace gf
