/*---------------------------------------------------------------------------*\
Description
    gf::EarlierOutputs (EarlierOutputs.hpp): earlier outputs set aside by
    rename until a new run has succeeded.
\*---------------------------------------------------------------------------*/
#include "caseTree/EarlierOutputs.hpp"

#include "caseDict/Error.hpp"

#include <algorithm>
#include <set>
#include <system_error>

namespace gf
{

namespace
{

//- The armed objects of this process; never destroyed, so that an exit handler can use it
std::vector<EarlierOutputs>& armed()
{
    static auto* objects = new std::vector<EarlierOutputs>;
    return *objects;
}

void check(const std::error_code& ec, const std::string& what, const fs::path& p)
{
    if (ec)
    {
        throw Error("cannot " + what + ": " + ec.message()).at(p.string());
    }
}

bool present(const fs::path& p)
{
    std::error_code ec;
    return fs::symlink_status(p, ec).type() != fs::file_type::not_found && !ec;
}

//- Rename `from` to `to`, creating the folders above `to`
void moveTo(const fs::path& from, const fs::path& to, const std::string& what)
{
    std::error_code ec;
    fs::create_directories(to.parent_path(), ec);
    check(ec, what, to.parent_path());
    fs::rename(from, to, ec);
    check(ec, what, from);
}

} // namespace


EarlierOutputs::EarlierOutputs(fs::path caseRoot, std::string stage, std::vector<fs::path> outputs)
:
    root_(fs::absolute(caseRoot).lexically_normal()),
    stage_(std::move(stage)),
    outputs_(std::move(outputs))
{}

std::vector<std::string> EarlierOutputs::namesHeldIn
(
    const fs::path& caseRoot, const std::string& stage, const fs::path& relativeFolder
)
{
    const EarlierOutputs e(caseRoot, stage, {});
    std::set<std::string> names;
    for (const char* state : {"", ".moving", ".restoring"})
    {
        const fs::path held = e.path(state) / relativeFolder;
        std::error_code ec;
        if (!fs::is_directory(held, ec)) continue;
        for (const auto& entry : fs::directory_iterator(held, ec)) names.insert(entry.path().filename().string());
    }
    return {names.begin(), names.end()};
}

fs::path EarlierOutputs::path(const std::string& suffix) const
{
    return root_ / ("." + stage_ + ".previous" + suffix);
}

fs::path EarlierOutputs::folder() const
{
    return path("");
}

std::string EarlierOutputs::folderName() const
{
    return folder().filename().string();
}

bool EarlierOutputs::held() const
{
    return present(folder());
}

std::size_t EarlierOutputs::heldCount() const
{
    std::size_t n = 0;
    for (const fs::path& o : outputs_) n += present(folder() / o);
    return n;
}

std::size_t EarlierOutputs::moveBack(const fs::path& from) const
{
    // the places of what `from` holds are free; the earlier output wins one that is taken
    std::size_t n = 0;
    for (const fs::path& o : outputs_)
    {
        if (!present(from / o)) continue;
        std::error_code ec;
        fs::remove_all(root_ / o, ec);
        check(ec, "free the place of an earlier output", root_ / o);
        moveTo(from / o, root_ / o, "move an earlier output back");
        ++n;
    }
    std::error_code ec;
    fs::remove_all(from, ec);
    check(ec, "remove the emptied folder", from);
    return n;
}

std::size_t EarlierOutputs::finishInterrupted() const
{
    std::error_code ec;
    fs::remove_all(path(".discarding"), ec);
    check(ec, "remove the earlier outputs of a finished run", path(".discarding"));
    if (present(path(".restoring"))) clearPlaces();
    return present(path(".moving")) ? moveBack(path(".moving")) : 0;
}

void EarlierOutputs::clearPlaces() const
{
    // .restoring: every output in place is the failed run's (a kill meanwhile: done again);
    // then .moving, in which nothing in place is removed again
    for (const fs::path& o : outputs_)
    {
        std::error_code ec;
        fs::remove_all(root_ / o, ec);
        check(ec, "remove the output of the failed run", root_ / o);
    }
    std::error_code ec;
    fs::rename(path(".restoring"), path(".moving"), ec);
    check(ec, "rename the folder of the earlier outputs", path(".restoring"));
}

std::size_t EarlierOutputs::setAside()
{
    if (held() || present(path(".moving")) || present(path(".restoring")))
    {
        throw Error("earlier outputs are already held (restore or discard them first)")
            .at(folder().string());
    }
    std::size_t n = 0;
    for (const fs::path& o : outputs_) n += present(root_ / o);
    if (n == 0) return 0;
    // moved into .moving first and renamed at once: a kill in between leaves .moving, whose
    // outputs finishInterrupted() puts back (nothing new has been written yet)
    const fs::path moving = path(".moving");
    try
    {
        for (const fs::path& o : outputs_)
        {
            if (present(root_ / o)) moveTo(root_ / o, moving / o, "move an earlier output aside");
        }
        std::error_code ec;
        fs::rename(moving, folder(), ec);
        check(ec, "rename the folder of the earlier outputs", moving);
    }
    catch (const Error&)
    {
        // what was moved goes back before the error is reported (a failure here: the next
        // start puts it back)
        try { finishInterrupted(); } catch (const Error&) {}
        throw;
    }
    arm(true);
    return n;
}

void EarlierOutputs::claim()
{
    if (held()) arm(true);
}

void EarlierOutputs::discard()
{
    arm(false);
    if (!held()) return;
    const fs::path discarding = path(".discarding");
    std::error_code ec;
    fs::remove_all(discarding, ec);
    fs::rename(folder(), discarding, ec);
    check(ec, "rename the folder of the earlier outputs", folder());
    fs::remove_all(discarding, ec);
    check(ec, "remove the earlier outputs", discarding);
}

std::size_t EarlierOutputs::restore()
{
    arm(false);
    if (!held()) return 0;
    std::error_code ec;
    fs::rename(folder(), path(".restoring"), ec);
    check(ec, "rename the folder of the earlier outputs", folder());
    // from here on the same steps as the recovery of a run killed while restoring
    return finishInterrupted();
}

void EarlierOutputs::arm(bool on) const
{
    auto& a = armed();
    a.erase(std::remove_if(a.begin(), a.end(), [this](const EarlierOutputs& e)
            { return e.folder() == folder(); }), a.end());
    if (on) a.push_back(*this);
}

std::size_t EarlierOutputs::restoreArmed()
{
    std::size_t n = 0;
    const std::vector<EarlierOutputs> pending = armed();
    for (EarlierOutputs e : pending)
    {
        try
        {
            n += e.restore();
        }
        catch (const Error&)
        {
            // left held: the next start of the stage restores it
        }
    }
    return n;
}

} // namespace gf
