#include "caseDict/DictionaryParser.hpp"


#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gf
{

namespace
{

bool isPunctuation(char c)
{
    return c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']' || c == ';';
}

bool looksLikeNumber(const std::string& s, bool* integer)
{
    if (s.empty()) return false;
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return false;
    // strtod also takes "inf", "nan" and hex: accept only decimal notation
    const char c = s[0];
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.')) return false;
    if (s.find_first_of("xXnN") != std::string::npos) return false;
    *integer = s.find_first_of(".eE") == std::string::npos;
    return true;
}

std::string readFileText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw Error("cannot open file").at(path);
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

} // namespace


namespace
{

//- Past a comment starting at i (// to the end of the line, /* to */): true when there is one
bool skipComment(const std::string& text, std::size_t& i, int& line, const std::string& fileName)
{
    const std::size_t n = text.size();
    if (text[i] != '/' || i + 1 >= n)
    {
        return false;
    }
    if (text[i + 1] == '/')
    {
        while (i < n && text[i] != '\n') ++i;
        return true;
    }
    if (text[i + 1] != '*')
    {
        return false;
    }
    const int startLine = line;
    i += 2;
    while (i + 1 < n && !(text[i] == '*' && text[i + 1] == '/'))
    {
        if (text[i] == '\n') ++line;
        ++i;
    }
    if (i + 1 >= n)
    {
        throw Error("unterminated comment '/*'").at(fileName, startLine);
    }
    i += 2;
    return true;
}

//- The string whose opening quote is at i (escapes resolved, on one line); i past its close
std::string quotedString(const std::string& text, std::size_t& i, int line, const std::string& fileName)
{
    const std::size_t n = text.size();
    ++i;
    std::string value;
    while (i < n)
    {
        if (text[i] == '\\' && i + 1 < n)
        {
            value += text[i + 1];
            i += 2;
            continue;
        }
        if (text[i] == '"')
        {
            ++i;
            return value;
        }
        if (text[i] == '\n')
        {
            break;
        }
        value += text[i++];
    }
    throw Error("unterminated string").at(fileName, line);
}

//- The end of the word starting at i: up to a space, punctuation, a quote or a comment
//  (${...} keeps its braces inside the word)
std::size_t wordEnd(const std::string& text, std::size_t i, int line, const std::string& fileName)
{
    const std::size_t n = text.size();
    std::size_t j = i;
    while
    (
        j < n && !std::isspace(static_cast<unsigned char>(text[j]))
     && !isPunctuation(text[j]) && text[j] != '"'
     && !(text[j] == '/' && j + 1 < n && (text[j + 1] == '/' || text[j + 1] == '*'))
    )
    {
        if (text[j] == '$' && j + 1 < n && text[j + 1] == '{')
        {
            const std::size_t close = text.find('}', j);
            if (close == std::string::npos)
            {
                throw Error("unterminated '${'").at(fileName, line);
            }
            j = close + 1;
            continue;
        }
        ++j;
    }
    return j;
}

} // namespace


std::vector<SourceToken> tokenize(const std::string& text, const std::string& fileName)
{
    std::vector<SourceToken> tokens;
    int line = 1;
    std::size_t i = 0;
    const std::size_t n = text.size();
    while (i < n)
    {
        const char c = text[i];
        if (c == '\n') { ++line; ++i; continue; }
        if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
        if (skipComment(text, i, line, fileName))
        {
            continue;
        }
        SourceToken token;
        token.file = fileName;
        token.line = line;
        token.begin = i;
        if (isPunctuation(c))
        {
            token.kind = Token::Kind::punctuation;
            token.text = std::string(1, c);
            ++i;
        }
        else if (c == '"')
        {
            token.kind = Token::Kind::string;
            token.text = quotedString(text, i, line, fileName);
        }
        else
        {
            const std::size_t j = wordEnd(text, i, line, fileName);
            token.text = text.substr(i, j - i);
            bool integer = false;
            token.kind = looksLikeNumber(token.text, &integer) ? Token::Kind::number : Token::Kind::word;
            token.integer = integer;
            i = j;
        }
        token.end = i;
        tokens.push_back(std::move(token));
    }
    return tokens;
}


DictionaryParser::DictionaryParser(std::vector<std::string> includeStack, bool followIncludes)
:
    includeStack_(std::move(includeStack)),
    followIncludes_(followIncludes)
{}


void DictionaryParser::parseInto(Dictionary& dict, const std::string& text, const std::string& fileName)
{
    const std::vector<SourceToken> tokens = tokenize(text, fileName);
    std::size_t i = 0;
    parseBody(dict, tokens, i, false, fileName, text);
}


void DictionaryParser::addEntry(Dictionary& dict, Entry entry) const
{
    for (Entry& existing : dict.entries_)
    {
        if (existing.keyword == entry.keyword)
        {
            if (existing.isDict() && entry.isDict())
            {
                // OpenFOAM's default mode: a repeated sub-dictionary merges into the first
                for (const Entry& sub : entry.dict->entries())
                {
                    Entry copy = sub;
                    if (copy.dict)
                    {
                        copy.dict = std::make_shared<Dictionary>(*copy.dict);
                        copy.dict->parent_ = existing.dict.get();
                    }
                    addEntry(*existing.dict, copy);
                }
                return;
            }
            existing = std::move(entry);   // a later value overrides, as in OpenFOAM
            return;
        }
    }
    dict.entries_.push_back(std::move(entry));
}

namespace
{

void markCopied(Entry& entry)
{
    entry.copied = true;
    if (entry.dict)
    {
        for (const Entry& sub : entry.dict->entries())
        {
            markCopied(const_cast<Entry&>(sub));
        }
    }
}

} // namespace


const Entry* DictionaryParser::resolveVariable
(
    const Dictionary& scope, const std::string& name, const Token& at
) const
{
    std::string path = name;
    const Dictionary* start = &scope;
    if (!path.empty() && path[0] == '/')
    {
        while (start->parent_) start = start->parent_;
        path = path.substr(1);
    }
    while (path.rfind("../", 0) == 0)
    {
        if (!start->parent_)
        {
            throw Error("variable '$" + name + "' goes above the top dictionary").at(at.file, at.line);
        }
        start = start->parent_;
        path = path.substr(3);
    }
    const std::string head = path.substr(0, path.find('/'));
    // scoped: this dictionary, then its parents
    for (const Dictionary* d = start; d; d = d->parent_)
    {
        if (d->findEntry(head))
        {
            const Entry* e = d->findPath(path);
            if (e) return e;
            break;
        }
    }
    throw Error("variable '$" + name + "' is undefined").at(at.file, at.line);
}


std::vector<Token> DictionaryParser::expand
(
    const Dictionary& scope, const std::vector<SourceToken>& tokens,
    std::size_t first, std::size_t last
) const
{
    std::vector<Token> out;
    for (std::size_t k = first; k < last; ++k)
    {
        const SourceToken& t = tokens[k];
        if (t.kind == Token::Kind::word && t.text.size() > 1 && t.text[0] == '$')
        {
            std::string name = t.text.substr(1);
            if (name.size() > 2 && name.front() == '{' && name.back() == '}')
            {
                name = name.substr(1, name.size() - 2);
            }
            const Entry* e = resolveVariable(scope, name, t);
            if (e->isDict())
            {
                throw Error("variable '$" + name + "' is a dictionary and cannot be used inside a value")
                    .at(t.file, t.line);
            }
            for (Token v : e->tokens)
            {
                out.push_back(v);
            }
        }
        else
        {
            out.push_back(static_cast<const Token&>(t));
        }
    }
    return out;
}


void DictionaryParser::include
(
    Dictionary& dict, const std::string& target, const SourceToken& at, bool optional
)
{
    namespace fs = std::filesystem;
    fs::path path(target);
    if (path.is_relative())
    {
        path = fs::path(at.file).parent_path() / path;
    }
    if (!fs::exists(path))
    {
        if (optional) return;
        throw Error("#include file '" + target + "' does not exist").at(at.file, at.line);
    }
    const std::string canonical = fs::weakly_canonical(path).string();
    if (std::find(includeStack_.begin(), includeStack_.end(), canonical) != includeStack_.end())
    {
        throw Error("cyclic #include of '" + target + "'").at(at.file, at.line);
    }
    includeStack_.push_back(canonical);
    const std::string text = readFileText(path.string());
    const std::vector<SourceToken> tokens = tokenize(text, path.string());
    std::size_t i = 0;
    const auto savedEnds = bodyEnds_;
    parseBody(dict, tokens, i, false, path.string(), text);
    bodyEnds_ = savedEnds;   // spans of included files do not describe the including text
    includeStack_.pop_back();
}


bool DictionaryParser::directive
(
    Dictionary& dict, const std::vector<SourceToken>& tokens, std::size_t& i,
    const std::string& fileName
)
{
    const SourceToken& t = tokens[i];
    if (t.kind != Token::Kind::word || t.text[0] != '#') return false;
    if (t.text == "#include" || t.text == "#includeIfPresent")
    {
        if (i + 1 >= tokens.size() || tokens[i + 1].kind != Token::Kind::string)
        {
            throw Error(t.text + " needs a quoted file name").at(fileName, t.line);
        }
        if (followIncludes_)
        {
            include(dict, tokens[i + 1].text, tokens[i + 1], t.text == "#includeIfPresent");
        }
        i += 2;
        return true;
    }
    if (t.text == "#inputMode")
    {
        i += 2;
        return true;
    }
    throw Error("unknown directive '" + t.text + "' (known: #include, #includeIfPresent)")
        .at(fileName, t.line);
}


bool DictionaryParser::mergeVariable
(
    Dictionary& dict, const std::vector<SourceToken>& tokens, std::size_t& i,
    const std::string& fileName
) const
{
    const SourceToken& t = tokens[i];
    if (t.kind != Token::Kind::word || t.text[0] != '$') return false;
    const Entry* e = resolveVariable(dict, t.text.substr(1), t);
    if (!e->isDict())
    {
        throw Error("'" + t.text + "' stands alone but is not a dictionary").at(fileName, t.line);
    }
    for (const Entry& sub : e->dict->entries())
    {
        Entry copy = sub;
        if (copy.dict)
        {
            copy.dict = std::make_shared<Dictionary>(*copy.dict);
            copy.dict->parent_ = &dict;
        }
        markCopied(copy);
        addEntry(dict, copy);
    }
    ++i;
    return true;
}


void DictionaryParser::subDictionary
(
    Dictionary& dict, Entry entry, const std::vector<SourceToken>& tokens, std::size_t& i,
    const std::string& fileName, const std::string& text
)
{
    auto sub = std::make_shared<Dictionary>(entry.keyword);
    sub->file_ = fileName;
    sub->line_ = tokens[i].line;
    sub->parent_ = &dict;
    entry.valueBegin = tokens[i].begin;
    ++i;
    parseBody(*sub, tokens, i, true, fileName, text);
    entry.dict = sub;
    entry.valueEnd = tokens[i - 1].end;
    entry.entryEnd = tokens[i - 1].end;
    if (entry.keyword == "FoamFile")
    {
        return;   // the header describes the file; it is not an entry
    }
    addEntry(dict, std::move(entry));
}


std::size_t DictionaryParser::valueEnd
(
    const Entry& entry, const std::vector<SourceToken>& tokens, std::size_t i,
    const std::string& fileName
)
{
    int depth = 0;
    int listLine = 0;
    for (; i < tokens.size(); ++i)
    {
        const SourceToken& v = tokens[i];
        if (v.kind != Token::Kind::punctuation) continue;
        if (v.text == "(" || v.text == "[")
        {
            if (depth == 0) listLine = v.line;
            ++depth;
        }
        else if (v.text == ")" || v.text == "]")
        {
            if (depth == 0)
            {
                throw Error("unmatched '" + v.text + "' in the value of keyword '"
                            + entry.keyword + "'").at(fileName, v.line);
            }
            --depth;
        }
        else if (v.text == ";" && depth == 0)
        {
            return i;
        }
        else if ((v.text == "{" || v.text == "}") && depth > 0)
        {
            throw Error("list opened at line " + std::to_string(listLine)
                        + " in keyword '" + entry.keyword + "' is not closed")
                .at(fileName, listLine);
        }
        else if (v.text == "{" || v.text == "}")
        {
            throw Error("keyword '" + entry.keyword + "' is missing its ';' before '"
                        + v.text + "'").at(fileName, entry.line);
        }
    }
    if (depth > 0)
    {
        throw Error("list opened at line " + std::to_string(listLine)
                    + " in keyword '" + entry.keyword + "' is not closed")
            .at(fileName, listLine);
    }
    throw Error("keyword '" + entry.keyword + "' has no terminating ';'").at(fileName, entry.line);
}


bool DictionaryParser::copiedDictionary
(
    Dictionary& dict, Entry& entry, const std::vector<SourceToken>& tokens, std::size_t first,
    std::size_t last
) const
{
    if (last - first != 1 || tokens[first].kind != Token::Kind::word || tokens[first].text[0] != '$')
    {
        return false;
    }
    std::string name = tokens[first].text.substr(1);
    if (name.size() > 2 && name.front() == '{' && name.back() == '}')
    {
        name = name.substr(1, name.size() - 2);
    }
    const Entry* e = resolveVariable(dict, name, tokens[first]);
    if (!e->isDict()) return false;
    entry.dict = std::make_shared<Dictionary>(*e->dict);
    entry.dict->name_ = entry.keyword;
    entry.dict->parent_ = &dict;
    for (const Entry& sub : entry.dict->entries())
    {
        markCopied(const_cast<Entry&>(sub));
    }
    addEntry(dict, std::move(entry));
    return true;
}


void DictionaryParser::parseBody
(
    Dictionary& dict, const std::vector<SourceToken>& tokens, std::size_t& i,
    bool braced, const std::string& fileName, const std::string& text
)
{
    const int openLine = dict.line_;
    while (true)
    {
        if (i >= tokens.size())
        {
            if (braced)
            {
                throw Error("dictionary '" + dict.name_ + "' opened at line "
                            + std::to_string(openLine) + " has no closing '}'")
                    .at(fileName, openLine);
            }
            bodyEnds_.emplace_back(dict.path(), text.size());
            return;
        }
        const SourceToken& t = tokens[i];
        if (t.kind == Token::Kind::punctuation)
        {
            if (t.text == "}")
            {
                if (!braced)
                {
                    throw Error("unexpected '}' (no dictionary is open)").at(fileName, t.line);
                }
                bodyEnds_.emplace_back(dict.path(), t.begin);
                ++i;
                return;
            }
            if (t.text == ";") { ++i; continue; }
            throw Error("unexpected '" + t.text + "' where a keyword is due").at(fileName, t.line);
        }
        if (t.kind == Token::Kind::number)
        {
            throw Error("a number (" + t.text + ") where a keyword is due").at(fileName, t.line);
        }
        // directives; $var; merges a dictionary's entries here
        if (directive(dict, tokens, i, fileName) || mergeVariable(dict, tokens, i, fileName)) continue;

        // keyword
        Entry entry;
        entry.keyword = t.text;
        entry.file = fileName;
        entry.line = t.line;
        entry.entryBegin = t.begin;
        ++i;
        if (i >= tokens.size())
        {
            throw Error("keyword '" + entry.keyword + "' has no value and no terminating ';'")
                .at(fileName, t.line);
        }
        if (tokens[i].kind == Token::Kind::punctuation && tokens[i].text == "{")
        {
            subDictionary(dict, std::move(entry), tokens, i, fileName, text);
            continue;
        }

        // value tokens up to ';' outside lists and brackets
        const std::size_t first = i;
        const std::size_t last = valueEnd(entry, tokens, i, fileName);   // the ';'
        entry.valueBegin = first < last ? tokens[first].begin : tokens[last].begin;
        entry.valueEnd = first < last ? tokens[last - 1].end : tokens[last].begin;
        entry.entryEnd = tokens[last].end;
        i = last + 1;

        // key $dict; copies a dictionary
        if (copiedDictionary(dict, entry, tokens, first, last)) continue;
        entry.tokens = expand(dict, tokens, first, last);
        addEntry(dict, std::move(entry));
    }
}

} // namespace gf
