/*---------------------------------------------------------------------------*\
Description
    gf::CaseVariant (see the header).
\*---------------------------------------------------------------------------*/
#include "caseTree/CaseVariant.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"

#include <algorithm>
#include <map>

namespace gf
{

namespace
{

const char* const recordName = "variantOf";

//- Whether `relative` (generic form) is one of `without` or below one of them
bool leftOut(const fs::path& relative, const std::vector<std::string>& without)
{
    const std::string r = relative.generic_string();
    for (const std::string& w : without)
    {
        if (r == w || r.rfind(w + "/", 0) == 0) return true;
    }
    return false;
}

} // namespace


CaseVariant::CaseVariant
(
    fs::path source, std::vector<EntryChange> changes, std::vector<std::string> links,
    std::vector<std::string> without
)
:
    source_(std::move(source)), changes_(std::move(changes)), links_(std::move(links)),
    without_(std::move(without))
{}


bool CaseVariant::isInput(const fs::directory_entry& item)
{
    const std::string name = item.path().filename().string();
    // not the logs, nor the hidden files of a run (its locks, .<stage>.previous)
    return item.is_directory() ? (name == "constant" || name == "system")
                               : item.is_regular_file() && name.rfind("log.", 0) != 0
                                 && name.rfind(".", 0) != 0;
}


void CaseVariant::copyInputs
(
    const fs::path& source, const fs::path& target, const std::vector<std::string>& without
)
{
    fs::create_directories(target);
    for (const auto& item : fs::directory_iterator(source))
    {
        if (!isInput(item)) continue;
        const std::string name = item.path().filename().string();
        fs::copy(item.path(), target / name,
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
    for (const std::string& w : without)
    {
        fs::remove_all(target / w);
    }
}


std::pair<std::string, std::string> CaseVariant::splitKey(const std::string& key)
{
    const auto first = key.find('/');
    const auto second = first == std::string::npos ? first : key.find('/', first + 1);
    if (second == std::string::npos || second + 1 == key.size())
    {
        throw Error("parameter '" + key + "' is not a dictionary path such as"
                    " constant/muIProperties/muS");
    }
    return {key.substr(0, second), key.substr(second + 1)};
}


void CaseVariant::setEntry(const fs::path& dir, const std::string& key, const std::string& value)
{
    const auto [file, entry] = splitKey(key);
    const fs::path path = dir / file;
    if (!fs::is_regular_file(path))
    {
        throw Error("no dictionary " + file + " for the change of '" + entry + "'").at(path.string());
    }
    const std::string edited = setEntryInText(readTextFile(path), path.string(), entry, value);
    Dictionary::parse(edited, path.string());
    atomicWriteText(path, edited);
}


std::string CaseVariant::writtenUnit(const fs::path& path, const std::string& entry)
{
    if (!fs::exists(path)) return "";
    const Dictionary dict = Dictionary::read(path.string());
    const std::size_t slash = entry.rfind('/');
    const Entry* parent = slash == std::string::npos ? nullptr : dict.findPath(entry.substr(0, slash));
    const Dictionary* owner = slash == std::string::npos ? &dict : parent && parent->isDict() ? parent->dict.get() : nullptr;
    const std::string key = slash == std::string::npos ? entry : entry.substr(slash + 1);
    if (!owner || !owner->found(key)) return "";
    try
    {
        const Quantity q = owner->lookupQuantity(key);
        return q.hasUnit ? q.unit.text : "";
    }
    catch (const Error&)
    {
        return "";   // not a number: nothing to keep
    }
}


std::string CaseVariant::inputsText(const fs::path& caseDir, const std::vector<std::string>& without)
{
    std::vector<fs::path> files;
    for (const auto& item : fs::directory_iterator(caseDir))
    {
        if (!isInput(item)) continue;
        if (item.is_regular_file())
        {
            files.push_back(item.path());
            continue;
        }
        for (const auto& f : fs::recursive_directory_iterator(item.path()))
        {
            if (f.is_regular_file()) files.push_back(f.path());
        }
    }
    files.erase(std::remove_if(files.begin(), files.end(), [&](const fs::path& f)
                { return leftOut(fs::relative(f, caseDir), without); }), files.end());
    std::sort(files.begin(), files.end());
    std::string text;
    for (const fs::path& f : files)
    {
        const std::string body = readTextFile(f);
        text += "==> " + fs::relative(f, caseDir).generic_string() + " ("
              + std::to_string(body.size()) + " bytes) <==\n" + body + "\n";
    }
    return text;
}


std::string CaseVariant::record() const
{
    std::string text = "// caseVariant: a variant of a case; made again when any of this differs\n"
                       "source \"" + fs::absolute(source_).lexically_normal().generic_string() + "\";\nlinks (";
    for (const std::string& l : links_) text += " " + l;
    text += " );\nwithout (";
    for (const std::string& w : without_) text += " " + w;
    text += " );\nchanges\n{\n";
    for (const EntryChange& c : changes_) text += "    \"" + c.key + "\" " + c.value + ";\n";
    return text + "}\n// the source's inputs:\n" + inputsText(source_, without_);
}


std::map<std::string, std::string> CaseVariant::check(const fs::path& dir) const
{
    if (!fs::is_directory(source_))
    {
        throw Error("no source case " + source_.string() + " to make a variant of");
    }
    // not the source itself, nor inside what is copied (a copy of system/ into system/x)
    const fs::path from = fs::weakly_canonical(source_), to = fs::weakly_canonical(dir);
    if (to == from)
    {
        throw Error("the variant " + dir.string() + " is the source case itself");
    }
    for (const char* input : {"constant", "system"})
    {
        const fs::path inside = fs::relative(to, from / input);
        if (!inside.empty() && *inside.begin() != "..")
        {
            throw Error("the variant " + dir.string() + " is inside the source's " + input
                        + "/, which it copies: put it beside the source");
        }
    }
    for (const std::string& l : links_)
    {
        if (!fs::exists(source_ / l))
        {
            throw Error("the source case " + source_.string() + " has no " + l + " to link");
        }
    }
    // every change made on the source's text first (several on one file in turn): an error
    // names the source's file and line; the edited texts are what build() writes
    std::map<std::string, std::string> edited;
    for (const EntryChange& c : changes_)
    {
        const auto [file, entry] = splitKey(c.key);
        const fs::path path = source_ / file;
        if (!fs::is_regular_file(path))
        {
            throw Error("no dictionary " + file + " for the change of '" + entry + "'").at(path.string());
        }
        auto text = edited.find(file);
        if (text == edited.end()) text = edited.emplace(file, readTextFile(path)).first;
        text->second = setEntryInText(text->second, path.string(), entry, c.value);
        Dictionary::parse(text->second, path.string());
    }
    return edited;
}


void CaseVariant::build
(
    const fs::path& dir, const std::map<std::string, std::string>& edited, const std::string& record
) const
{
    copyInputs(source_, dir, without_);
    for (const std::string& l : links_)
    {
        fs::create_directory_symlink(fs::absolute(source_ / l), dir / l);
    }
    for (const auto& [file, text] : edited)
    {
        atomicWriteText(dir / file, text);
    }
    atomicWriteText(dir / recordName, record);
}


CaseVariant::State CaseVariant::make(const fs::path& dir) const
{
    const std::map<std::string, std::string> edited = check(dir);
    const std::string record = this->record();
    State state = State::made;
    if (fs::exists(dir))
    {
        if (!fs::exists(dir / recordName))
        {
            throw Error(dir.string() + " exists and is not a variant of a case (no "
                        + recordName + "): remove it or choose another folder");
        }
        if (readTextFile(dir / recordName) == record)
        {
            return State::upToDate;
        }
        state = State::madeAgain;
    }
    fs::path tmp = dir;
    tmp += ".tmp";
    fs::remove_all(tmp);
    try
    {
        build(tmp, edited, record);
    }
    catch (...)
    {
        fs::remove_all(tmp);
        throw;
    }
    fs::remove_all(dir);
    fs::rename(tmp, dir);
    return state;
}

} // namespace gf
