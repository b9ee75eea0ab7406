/*---------------------------------------------------------------------------*\
Application
    caseVariant

Description
    Make a variant of a case: a copy of its inputs (constant/, system/ and
    its top-level files but logs and hidden files) with some dictionary entries changed, in a
    folder of its own that the same applications then run (DESIGN.md §7;
    gf::CaseVariant, src/caseTree/CaseVariant.hpp). Each change is
    FILE/ENTRY=VALUE, a source-preserving edit (an entry that is missing is
    added, as gfDictionary -set does); the edited file must parse.

    The variant is built in DIR.tmp and renamed when complete, with its
    record in DIR/variantOf. Run again with the same source inputs and
    changes, it keeps DIR as it is (with its outputs: a study resumes);
    when they differ it makes DIR again. A DIR that is not a variant is
    never touched. Used by cases/pivCalibration/pivStudy.

Usage
    caseVariant -case cases/chuteFixed38 -to study/windows421 -link "dem images" \
        "system/pivDict/windowSizes=(4 2 1) [d43]" system/pivDict/quarterRule=warn
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "caseTree/Application.hpp"
#include "caseTree/CaseVariant.hpp"

#include <sstream>

using namespace gf;

namespace
{

//- "a b c" -> {a, b, c}
std::vector<std::string> words(const std::string& text)
{
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

//- FILE/ENTRY=VALUE
EntryChange change(const std::string& argument)
{
    const std::size_t eq = argument.find('=');
    if (eq == std::string::npos || eq == 0)
    {
        throw Error("'" + argument + "' is not a change FILE/ENTRY=VALUE (such as"
                    " system/pivDict/windowSizes=\"(4 2 1) [d43]\")");
    }
    EntryChange c{argument.substr(0, eq), argument.substr(eq + 1)};
    CaseVariant::splitKey(c.key);   // a dictionary path, or an error naming it
    return c;
}

} // namespace


int main(int argc, char** argv)
{
    ArgSpec spec("caseVariant", "Make a variant of a case: its inputs copied, some entries changed"
                                " (kept when it is up to date, made again when not).");
    spec.addOption("to", "DIR", "the variant's folder (required)");
    spec.addOption("link", "\"NAME...\"", "top-level folders of the source to link, not copy (dem, images)");
    spec.addOption("without", "\"PATH...\"", "inputs left out (constant/pivCalibration)");
    spec.addRemainingArguments("FILE/ENTRY=VALUE", "an entry to change, relative to the case");
    spec.addExample("caseVariant -case cases/chuteFixed38 -to study/w421 -link \"dem images\""
                    " \"system/pivDict/windowSizes=(4 2 1) [d43]\"");
    spec.addExample("caseVariant -case slopes/chuteFixed38 -to study/px20 -link dem"
                    " -without constant/pivCalibration \"constant/cameraProperties/pixelSize=2e-05 [m]\"");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        if (!args.found("to"))
        {
            throw Error("caseVariant needs -to DIR (the variant's folder)");
        }
        const fs::path source = args.caseDir(), dir = args.option("to");
        std::vector<EntryChange> changes;
        for (const std::string& a : args.arguments()) changes.push_back(change(a));
        const CaseVariant variant(source, changes, words(args.optionOrDefault("link", "")),
                                  words(args.optionOrDefault("without", "")));
        const CaseVariant::State state = variant.make(dir);
        const std::string what = "variant of " + source.string() + " with "
                               + std::to_string(changes.size()) + " change(s)";
        log.info(state == CaseVariant::State::upToDate ? dir.string() + " is up to date (" + what + ")"
               : state == CaseVariant::State::madeAgain ? "made " + dir.string() + " again (" + what
                                                          + "): the source's inputs or the changes differ"
                                                          " from its variantOf"
               : "made " + dir.string() + " (" + what + ")");
        return 0;
    });
}
