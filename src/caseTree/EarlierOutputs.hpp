/*---------------------------------------------------------------------------*\
Description
    gf::EarlierOutputs: the outputs of a stage that a fresh run replaces, kept
    until the new run has succeeded (issue 17, item 3: no stage deletes or
    rewrites earlier results before its own run has succeeded). They are
    renamed, not copied, into a hidden folder of the case, under the same
    relative paths:

        <case>/.<stage>.previous/dem/frames/...

        setAside()  fresh start: every listed output that exists is moved
                    into the folder (no folder when none exists)
        discard()   the run succeeded: the folder is removed
        restore()   the run failed: the outputs in place (the failed run's)
                    are removed and the earlier ones moved back

    A kill can leave four states, each recognised at the next start:
        .<stage>.previous             held(): a run over the earlier outputs
                                      has not ended; the stage decides
                                      (restore(), or claim() to resume it)
        .<stage>.previous.restoring   restore() under way: the outputs in
                                      place are the failed run's;
                                      finishInterrupted() removes them and
                                      goes on as for .moving
        .<stage>.previous.moving      outputs being moved aside or back: the
                                      places of the outputs it holds are free;
                                      finishInterrupted() moves them back
        .<stage>.previous.discarding  being removed after a success;
                                      finishInterrupted() removes it
    None of the names is a temporary (removeStaleTemporaries leaves them).

    An object that has set aside (or claimed) outputs is "armed" until it
    discards or restores them; restoreArmed() restores those of this process,
    for an exit handler (LAMMPS calls exit(1) on an error, past every
    destructor).

Usage
    gf::EarlierOutputs earlier(caseRoot, "demChuteFoam", {"dem/frames", "dem/VTK"});
    earlier.finishInterrupted();
    if (earlier.held()) earlier.restore();
    earlier.setAside();
    ... the run ...
    ok ? earlier.discard() : (void)earlier.restore();
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace gf
{

namespace fs = std::filesystem;

class EarlierOutputs
{
public:
    //- outputs: paths relative to caseRoot (files or folders) that the stage writes
    EarlierOutputs(fs::path caseRoot, std::string stage, std::vector<fs::path> outputs);

    //- The names held below `relativeFolder` (e.g. "images") in any state a run or a kill
    //  left (.previous, .moving, .restoring), for a stage whose outputs are the entries of a
    //  folder: a stage that lists them now may list fewer than a killed run held
    static std::vector<std::string> namesHeldIn(const fs::path& caseRoot, const std::string& stage,
                                                const fs::path& relativeFolder);

    //- Where held outputs are kept: <case>/.<stage>.previous
    fs::path folder() const;
    //- The folder relative to the case, for messages
    std::string folderName() const;

    //- Complete a move or a removal that a killed process left half done; returns how many
    //  outputs were moved back to their places (a removal counts none)
    std::size_t finishInterrupted() const;
    //- Whether earlier outputs are held (a run over them has not ended)
    bool held() const;
    //- How many outputs the folder holds
    std::size_t heldCount() const;

    //- Fresh start: move the outputs that exist into folder(); returns how many (0: nothing
    //  to keep, no folder). Throws gf::Error when outputs are already held.
    std::size_t setAside();
    //- A run that continues over held outputs (a resume) takes them: its success discards
    //  them, its failure restores them
    void claim();
    //- Success: remove the held outputs
    void discard();
    //- Failure: remove the outputs in place and move the held ones back; returns how many
    std::size_t restore();

    //- Restore the outputs that objects of this process set aside or claimed and did not
    //  discard or restore (for an exit handler); returns how many were moved back
    static std::size_t restoreArmed();

private:
    fs::path path(const std::string& suffix) const;
    std::size_t moveBack(const fs::path& from) const;
    void clearPlaces() const;
    void arm(bool on) const;

    fs::path root_;
    std::string stage_;
    std::vector<fs::path> outputs_;
};

} // namespace gf
