#include "dem/RestartFiles.hpp"

#include "caseTree/CaseTree.hpp"

#include <cstdlib>

namespace gf
{

namespace
{

fs::path restartFile(const fs::path& dir, long k)
{
    return dir / ("restart_" + std::to_string(k) + ".lammps");
}

fs::path stateFile(const fs::path& dir, long k)
{
    return dir / ("state_" + std::to_string(k));
}

} // namespace

RestartFiles::RestartFiles(fs::path dir)
:
    dir_(std::move(dir))
{}

std::optional<std::pair<fs::path, fs::path>> RestartFiles::newest() const
{
    if (!fs::is_directory(dir_))
    {
        return std::nullopt;
    }
    long best = -1;
    for (const auto& e : fs::directory_iterator(dir_))
    {
        const std::string name = e.path().filename().string();
        if (name.rfind("state_", 0) == 0 && name.find(".tmp") == std::string::npos)
        {
            const long k = std::atol(name.c_str() + 6);
            if (k > best && fs::exists(restartFile(dir_, k)))
            {
                best = k;
            }
        }
    }
    if (best < 0)
    {
        return std::nullopt;
    }
    return std::make_pair(restartFile(dir_, best), stateFile(dir_, best));
}

void RestartFiles::commit(long k, const std::string& stateText, long every) const
{
    fs::rename(writing(), restartFile(dir_, k));
    atomicWriteText(stateFile(dir_, k), stateText);
    const long old = k - 2*every;
    if (old > 0)
    {
        fs::remove(restartFile(dir_, old));
        fs::remove(stateFile(dir_, old));
    }
}

} // namespace gf
