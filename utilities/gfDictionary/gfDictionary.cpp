/*---------------------------------------------------------------------------*\
Application
    gfDictionary

Description
    Query and edit case dictionaries from the command line, as OpenFOAM's
    foamDictionary. Edits keep the file's comments and layout: only the
    entry's text is replaced. Used by tests to shorten tutorial cases.

Usage
    gfDictionary system/controlDict -entry endTime -value
    gfDictionary system/pivDict -entry passes/windowSizes -set "(4 2 1) [d43]"
    gfDictionary system/demDict -entry steadyState/tolerance -add 0.05
    gfDictionary system/pivDict -entry validation -remove
    gfDictionary constant/chuteProperties -keywords
    gfDictionary system/pivDict -expand        (the file with #include and $var resolved)

    A malformed file prints one line naming file and line, and exits 1.
\*---------------------------------------------------------------------------*/
#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"

#include <iostream>

using namespace gf;

namespace
{

//- -set, -add or -remove of `path`, keeping the rest of the file; the edited text must still
//  parse before it replaces the file
void editEntry(const ArgList& args, const std::string& file, const Dictionary& dict, const std::string& path)
{
    const std::string text = readTextFile(file);
    std::string edited;
    if (args.found("remove"))
    {
        edited = removeEntryInText(text, file, path);
    }
    else
    {
        if (args.found("add") && dict.findPath(path))
        {
            throw Error("entry '" + path + "' exists already (use -set)").at(file);
        }
        const std::string value = args.found("set") ? args.option("set") : args.option("add");
        edited = setEntryInText(text, file, path, value);
    }
    Dictionary::parse(edited, file);
    atomicWriteText(file, edited);
}

//- The error for a path that is not there: the first missing part (nothere of nothere/x), in
//  the dictionary that lacks it
[[noreturn]] void missingEntry(const Dictionary& dict, const std::string& file, const std::string& path)
{
    const Dictionary* parent = &dict;
    int line = 1;
    std::string rest = path, missing = path;
    while (true)
    {
        const std::size_t slash = rest.find('/');
        const std::string head = rest.substr(0, slash);
        const Entry* part = parent->findEntry(head);
        if (!part || slash == std::string::npos)
        {
            missing = head;
            break;
        }
        if (!part->isDict())
        {
            throw Error("entry '" + head + "' of '" + path + "' is not a dictionary").at(file, part->line);
        }
        line = part->line;
        parent = part->dict.get();
        rest = rest.substr(slash + 1);
    }
    throw Error::undefinedKeyword(file, line, parent->path(), missing);
}

//- One entry: its value (-value, or a dictionary) or `keyword value;`
void printEntry(const Entry& e, bool valueOnly)
{
    if (valueOnly || e.isDict())
    {
        std::cout << (e.isDict() ? e.dict->str() : e.valueText()) << "\n";
    }
    else
    {
        std::cout << e.keyword << " " << e.valueText() << ";\n";
    }
}

} // namespace

int main(int argc, char** argv)
{
    ArgSpec spec("gfDictionary", "Query and edit OpenFOAM-syntax case dictionaries.");
    spec.noCase();
    spec.addArgument("file", "the dictionary file");
    spec.addOption("entry", "PATH", "the entry, as a slash path (a/b/c)");
    spec.addBoolOption("value", "print the entry's value only");
    spec.addOption("set", "VALUE", "set the entry (created when missing), keeping the rest of the file");
    spec.addOption("add", "VALUE", "add the entry (like -set, but fails if it exists)");
    spec.addBoolOption("remove", "remove the entry");
    spec.addBoolOption("keywords", "list the keywords of the file (or of -entry's dictionary)");
    spec.addBoolOption("expand", "print the dictionary with #include and $variables resolved");
    spec.addExample("gfDictionary system/controlDict -entry endTime -set 2.0");
    spec.addExample("gfDictionary system/pivDict -entry passes/windowSizes -value");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log&)
    {
        const std::string file = args.arguments()[0];
        const bool edit = args.found("set") || args.found("add") || args.found("remove");
        if (edit && !args.found("entry"))
        {
            throw Error("-set, -add and -remove need -entry");
        }
        Dictionary dict = Dictionary::read(file);

        if (edit)
        {
            editEntry(args, file, dict, args.option("entry"));
            return 0;
        }

        const Dictionary* scope = &dict;
        if (args.found("entry"))
        {
            const std::string path = args.option("entry");
            const Entry* e = dict.findPath(path);
            if (!e) missingEntry(dict, file, path);
            if (!args.found("keywords"))
            {
                printEntry(*e, args.found("value"));
                return 0;
            }
            if (!e->isDict()) throw Error("entry '" + path + "' is not a dictionary").at(file, e->line);
            scope = e->dict.get();
        }
        if (args.found("keywords"))
        {
            for (const std::string& k : scope->keywords()) std::cout << k << "\n";
            return 0;
        }
        std::cout << dict.str(args.found("expand") ? false : true);
        return 0;
    });
}
