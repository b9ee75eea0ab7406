/*---------------------------------------------------------------------------*\
Description
    Running the gnuplot scripts that the stages write beside their data
    (DESIGN.md §4: a user can restyle a script and rerun it). A script runs
    in its own folder, so the data and the PNG it names are relative to it.
    Nothing is printed: the result says what was drawn or why not (gnuplot's
    own first error line, or that gnuplot is missing).

Usage
    gf::GnuplotRun r = gf::runGnuplot(out / "profiles.gp");
    if (!r.ok) log.warning(r.message);
    for (const auto& png : r.images) log.info("wrote " + tree.display(png));

    auto scripts = gf::findGnuplotScripts(tree.root() / "postProcessing");
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gf
{

namespace fs = std::filesystem;

struct GnuplotRun
{
    bool ok = false;
    std::string message;            //!< why not, when !ok (names the script)
    std::vector<fs::path> images;   //!< the files named by `set output` that this run wrote
};

//- Run `gnuplot <script>` in the script's folder
GnuplotRun runGnuplot(const fs::path& script);

//- The outputs a script names with `set output '...'`, relative to its folder
std::vector<fs::path> gnuplotOutputs(const fs::path& script);

//- Every *.gp below `dir` (recursively), sorted; none when dir is missing
std::vector<fs::path> findGnuplotScripts(const fs::path& dir);

//- True when a gnuplot executable is on the PATH
bool haveGnuplot();

} // namespace gf
