/*---------------------------------------------------------------------------*\
Description
    gf::CaseVariant: "a model is a case" (DESIGN.md §7). A variant of a case
    is a copy of its inputs (constant/, system/ and its top-level files but
    logs and hidden files) with some dictionary entries changed, run by the same applications
    and read back from its files. One implementation for every study that
    makes variants: findMissingEffect's model runs (gf::CaseModel, which
    keeps its own numbered runs and record), the PIV studies of
    cases/pivCalibration/pivStudy (through the utility caseVariant).

    A change is a dictionary path below the case and the value's text:
    `system/pivDict/windowSizes` `(4 2 1) [d43]`. It is a source-preserving
    edit (comments and layout elsewhere kept; an entry that is missing is
    added, as gfDictionary -set does), and the edited file is parsed before
    it is written, so a value that breaks the file is an error naming it.

    make(dir) builds the variant in dir.tmp and renames it when complete
    (a killed make leaves no half variant), with its record in
    dir/variantOf: the source, its links, what it leaves out, the changes
    and the source's inputs. A dir whose record is the same is kept as it is
    (its outputs too: a study resumes); one with another record is made
    again (the source's inputs or the changes differ: its outputs are
    stale); a dir without a record is not touched (an error: not a variant).

    `links`: top-level folders of the source linked, not copied (dem,
    images: the footage of a study, read only). `without`: inputs left out
    of the copy and of the record (constant/pivCalibration, which a
    calibration writes into the source between studies).

Usage
    gf::CaseVariant v("cases/chuteFixed38", {{"system/pivDict/windowSizes", "(4 2 1) [d43]"}},
                      {"dem", "images"}, {"constant/pivCalibration"});
    gf::CaseVariant::State s = v.make("study/windows421");
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

//- One entry to change: its dictionary path below the case (file/entry/...) and value text
struct EntryChange
{
    std::string key;
    std::string value;
};

class CaseVariant
{
public:
    enum class State { made, madeAgain, upToDate };

    CaseVariant(fs::path source, std::vector<EntryChange> changes,
                std::vector<std::string> links = {}, std::vector<std::string> without = {});

    //- Make the variant in `dir` (see above); throws gf::Error naming the file and entry of a
    //  change that cannot be made, leaving `dir` as it was
    State make(const fs::path& dir) const;
    //- What dir/variantOf holds for this variant
    std::string record() const;

    // ---- the pieces, for a study that keeps its own record (gf::CaseModel)
    //- A top-level item of a case that is one of its inputs: constant/, system/ and the
    //  top-level files but logs (log.*) and hidden files (a run's locks)
    static bool isInput(const fs::directory_entry& item);
    //- Copy the inputs of `source` to `target` (created), but the paths in `without`
    static void copyInputs(const fs::path& source, const fs::path& target,
                           const std::vector<std::string>& without = {});
    //- "constant/muIProperties/wallFriction" -> ("constant/muIProperties", "wallFriction")
    static std::pair<std::string, std::string> splitKey(const std::string& key);
    //- Set entry `key` of the case in `dir` to `value` (source-preserving, parsed first)
    static void setEntry(const fs::path& dir, const std::string& key, const std::string& value);
    //- The unit an entry's number is written in ("d43" for `width 6 [d43];`), "" when none
    //  (or the file or entry does not exist)
    static std::string writtenUnit(const fs::path& file, const std::string& entry);
    //- The inputs of a case but `without`, path and text of each in path order
    static std::string inputsText(const fs::path& caseDir, const std::vector<std::string>& without = {});

private:
    //- The source, its links, the folder (not the source, not inside its inputs) and every
    //  change made on the source's text: nothing written; returns the edited text of each
    //  changed file (by its path in the case)
    std::map<std::string, std::string> check(const fs::path& dir) const;
    //- The variant in `dir`: the inputs, links, edited files and record
    void build(const fs::path& dir, const std::map<std::string, std::string>& edited,
               const std::string& record) const;

    fs::path source_;
    std::vector<EntryChange> changes_;
    std::vector<std::string> links_, without_;
};

} // namespace gf
