/*---------------------------------------------------------------------------*\
Description
    Source-preserving edits of dictionary text for gfDictionary -set/-add/-remove:
    the file is parsed to find the entry's character span, and only that span is
    replaced, so comments and layout elsewhere are kept.
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseDict/DictionaryParser.hpp"

#include <filesystem>

namespace gf
{

namespace
{

std::vector<std::string> splitPath(const std::string& path)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= path.size())
    {
        const std::size_t slash = path.find('/', start);
        const std::string part = path.substr(start, slash - start);
        if (!part.empty()) parts.push_back(part);
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    if (parts.empty())
    {
        throw Error("empty entry path");
    }
    return parts;
}

struct Parsed
{
    Dictionary dict;
    std::vector<std::pair<std::string, std::size_t>> bodyEnds;
};

Parsed parseForEdit(const std::string& text, const std::string& fileName)
{
    Parsed p{Dictionary(std::filesystem::path(fileName).filename().string()), {}};
    std::vector<std::string> stack;
    if (std::filesystem::exists(fileName))
    {
        stack.push_back(std::filesystem::weakly_canonical(fileName).string());
    }
    DictionaryParser parser(stack);
    parser.parseInto(p.dict, text, fileName);
    p.bodyEnds = parser.bodyEnds();
    return p;
}

std::string indentFor(std::size_t depth)
{
    return std::string(4*depth, ' ');
}

std::string insertBeforeClosing(const std::string& text, std::size_t pos, const std::string& block)
{
    std::size_t lineStart = text.rfind('\n', pos == 0 ? 0 : pos - 1);
    lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
    if (pos >= text.size())
    {
        std::string out = text;
        if (!out.empty() && out.back() != '\n') out += '\n';
        return out + block;
    }
    const bool onlySpace = text.find_first_not_of(" \t", lineStart) >= pos;
    if (onlySpace)
    {
        return text.substr(0, lineStart) + block + text.substr(lineStart);
    }
    return text.substr(0, pos) + "\n" + block + text.substr(pos);
}

} // namespace


std::string setEntryInText(const std::string& text, const std::string& fileName,
                           const std::string& path, const std::string& valueText)
{
    const std::vector<std::string> parts = splitPath(path);
    Parsed parsed = parseForEdit(text, fileName);
    const bool dictValue = !valueText.empty() && valueText.front() == '{';

    const Dictionary* dict = &parsed.dict;
    for (std::size_t level = 0; level < parts.size(); ++level)
    {
        const std::string& key = parts[level];
        const bool last = level + 1 == parts.size();
        const Entry* e = dict->findEntry(key);
        if (e && last)
        {
            // only the entry itself must be written in this file; its parents may merge
            // blocks from #include files or $variables with blocks written here
            if (e->file != fileName)
            {
                throw Error("entry '" + path + "' comes from the included file " + e->file
                            + "; edit that file instead").at(e->file, e->line);
            }
            if (e->copied)
            {
                throw Error("entry '" + path + "' is a copy made by a $variable; edit the original"
                            " or set the whole dictionary").at(fileName, e->line);
            }
            if (e->isDict() || dictValue)
            {
                const std::string replacement = key + (dictValue ? "\n" + valueText : " " + valueText + ";");
                return text.substr(0, e->entryBegin) + replacement + text.substr(e->entryEnd);
            }
            return text.substr(0, e->valueBegin) + valueText + text.substr(e->valueEnd);
        }
        if (e && !e->isDict())
        {
            throw Error("entry '" + key + "' is not a dictionary, so '" + path
                        + "' cannot be set").at(fileName, e->line);
        }
        if (!e)
        {
            // build the missing dictionaries and the entry, inserted before this dict's '}'
            std::string block;
            const std::size_t depth = level;
            for (std::size_t k = level; k + 1 < parts.size(); ++k)
            {
                block += indentFor(depth + k - level) + parts[k] + "\n"
                       + indentFor(depth + k - level) + "{\n";
            }
            const std::size_t entryDepth = depth + parts.size() - 1 - level;
            block += indentFor(entryDepth) + parts.back()
                   + (dictValue ? "\n" + valueText + "\n" : " " + valueText + ";\n");
            for (std::size_t k = parts.size() - 1; k-- > level;)
            {
                block += indentFor(depth + k - level) + "}\n";
            }
            std::size_t insertAt = std::string::npos;
            for (const auto& [dictPath, end] : parsed.bodyEnds)
            {
                if (dictPath == dict->path()) insertAt = end;
            }
            if (insertAt == std::string::npos)
            {
                throw Error("dictionary '" + dict->path() + "' has no block in this file (it comes"
                            " from an #include or a $variable); set the whole dictionary or edit"
                            " the file it comes from").at(fileName, dict->line());
            }
            return insertBeforeClosing(text, insertAt, block);
        }
        dict = e->dict.get();
    }
    return text;
}


std::string removeEntryInText(const std::string& text, const std::string& fileName,
                              const std::string& path)
{
    Parsed parsed = parseForEdit(text, fileName);
    const Entry* e = parsed.dict.findPath(path);
    if (!e)
    {
        throw Error("entry '" + path + "' is not in the file").at(fileName);
    }
    if (e->file != fileName)
    {
        throw Error("entry '" + path + "' comes from the included file " + e->file
                    + "; edit that file instead").at(e->file, e->line);
    }
    if (e->copied)
    {
        throw Error("entry '" + path + "' is a copy made by a $variable; edit the original")
            .at(fileName, e->line);
    }
    std::size_t begin = e->entryBegin;
    std::size_t end = e->entryEnd;
    // take the whole line when the entry stands alone on it
    std::size_t lineStart = text.rfind('\n', begin == 0 ? 0 : begin - 1);
    lineStart = lineStart == std::string::npos ? 0 : lineStart + 1;
    const std::size_t lineEnd = text.find('\n', end);
    const bool aloneBefore = text.find_first_not_of(" \t", lineStart) >= begin;
    const bool aloneAfter = text.find_first_not_of(" \t", end) >= lineEnd;
    if (aloneBefore && aloneAfter && lineEnd != std::string::npos)
    {
        begin = lineStart;
        end = lineEnd + 1;
    }
    return text.substr(0, begin) + text.substr(end);
}

} // namespace gf
