/*---------------------------------------------------------------------------*\
Description
    gf::Dictionary edited in memory (set, addSubDict, remove) and its text
    (str; Dictionary.hpp). Edits of a file that keep its comments and layout
    are in DictionaryEdit.cpp.
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"

#include "caseDict/DictionaryDetail.hpp"

#include <algorithm>
#include <sstream>

namespace gf
{

using detail::joinTokens;

void Dictionary::set(const std::string& key, const std::string& valueText)
{
    Dictionary parsed = parse(key + " " + valueText + (valueText.find('{') == 0 ? "" : ";"),
                              file_.empty() ? name_ : file_);
    Entry entry = parsed.entries_.at(0);
    if (entry.dict)
    {
        entry.dict->parent_ = this;
    }
    for (Entry& e : entries_)
    {
        if (e.keyword == key)
        {
            entry.file = e.file;
            entry.line = e.line;
            e = entry;
            return;
        }
    }
    entry.file = file_;
    entry.line = line_;
    entries_.push_back(entry);
}

Dictionary& Dictionary::addSubDict(const std::string& key)
{
    if (isDict(key)) return subDict(key);
    remove(key);
    Entry entry;
    entry.keyword = key;
    entry.file = file_;
    entry.line = line_;
    entry.dict = std::make_shared<Dictionary>(key);
    entry.dict->file_ = file_;
    entry.dict->line_ = line_;
    entry.dict->parent_ = this;
    entries_.push_back(entry);
    return *entries_.back().dict;
}

bool Dictionary::remove(const std::string& key)
{
    const auto before = entries_.size();
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [&](const Entry& e) { return e.keyword == key; }),
                   entries_.end());
    return entries_.size() != before;
}

namespace
{

void writeEntries(std::ostream& out, const Dictionary& dict, int indent)
{
    const std::string pad(4*indent, ' ');
    for (const Entry& e : dict.entries())
    {
        if (e.isDict())
        {
            out << pad << e.keyword << "\n" << pad << "{\n";
            writeEntries(out, *e.dict, indent + 1);
            out << pad << "}\n";
        }
        else
        {
            std::string key = e.keyword;
            if (key.size() < 15) key.resize(15, ' ');
            out << pad << key << ' ' << joinTokens(e.tokens) << ";\n";
        }
    }
}

} // namespace

std::string Dictionary::str(bool header, const std::string& object) const
{
    std::ostringstream out;
    if (header)
    {
        out << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
               "  granularFoam\n"
               "\\*---------------------------------------------------------------------------*/\n"
               "FoamFile\n{\n"
               "    version     2.0;\n"
               "    format      ascii;\n"
               "    class       dictionary;\n"
               "    object      " << (object.empty() ? name_ : object) << ";\n}\n"
               "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    }
    writeEntries(out, *this, 0);
    return out.str();
}

} // namespace gf
