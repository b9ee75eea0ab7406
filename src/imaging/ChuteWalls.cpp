#include "imaging/ChuteWalls.hpp"

#include "caseDict/Dictionary.hpp"

namespace gf
{

ChuteWalls ChuteWalls::read(const std::filesystem::path& path)
{
    if (!std::filesystem::is_regular_file(path))
    {
        throw Error("chute geometry is missing (written by demChuteFoam)").at(path.string());
    }
    const Dictionary dict = Dictionary::read(path.string());
    ChuteWalls walls;
    walls.xLength = dict.lookup<double>("xLength", "m");
    walls.yLow = dict.lookup<double>("yLow", "m");
    walls.yHigh = dict.lookup<double>("yHigh", "m");
    walls.baseTop = dict.lookupOrDefault<double>("baseTop", "m", 0.0);
    walls.periodic = dict.lookupOrDefault<bool>("periodic", true);
    walls.flowD43 = dict.lookup<double>("flowD43", "m");
    if (!(walls.xLength > 0.0))
    {
        throw dict.error("xLength must be > 0", "xLength");
    }
    if (!(walls.yHigh > walls.yLow))
    {
        throw dict.error("yHigh must be greater than yLow", "yHigh");
    }
    if (!(walls.flowD43 > 0.0))
    {
        throw dict.error("flowD43 must be > 0", "flowD43");
    }
    return walls;
}

} // namespace gf
