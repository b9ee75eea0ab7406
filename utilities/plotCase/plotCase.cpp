/*---------------------------------------------------------------------------*\
Application
    plotCase

Description
    Redraw the plots of a case: runs every gnuplot script (*.gp) the stages
    wrote beside their data under <case>/postProcessing (or only those of one
    utility, or of any folder), each in its own folder, and lists the PNGs
    drawn. Use it after restyling a script, or on a machine where gnuplot was
    missing when the stages ran (they then wrote the data and the scripts
    and warned). Every script is tried; the exit status is 1 if any failed,
    with gnuplot's error line naming the script.

Usage
    plotCase                                  (every script of the case)
    plotCase -utility granularProfiles        (postProcessing/granularProfiles only)
    plotCase -dir postProcessing/calibratePIV (any folder, relative to the case)
    plotCase -list                            (the scripts and the files they draw; runs nothing)
\*---------------------------------------------------------------------------*/
#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"

#include <optional>
#include "caseTree/Gnuplot.hpp"

using namespace gf;

int main(int argc, char** argv)
{
    ArgSpec spec("plotCase", "Run the case's gnuplot scripts (postProcessing/**/*.gp) and list the PNGs drawn.");
    spec.addOption("utility", "NAME", "only postProcessing/NAME");
    spec.addOption("dir", "DIR", "only the scripts below DIR (relative to the case)");
    spec.addBoolOption("list", "list the scripts and the files they draw; run nothing");
    spec.addExample("plotCase -case cases/chuteFixed38");
    spec.addExample("plotCase -utility calibratePIV -list");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        const CaseTree tree(args.caseDir());
        if (args.found("utility") && args.found("dir"))
        {
            throw Error("give -utility or -dir, not both");
        }
        fs::path dir = tree.root() / "postProcessing";
        if (args.found("utility"))
        {
            dir /= args.option("utility");
        }
        else if (args.found("dir"))
        {
            dir = tree.root() / args.option("dir");
        }
        if (!fs::is_directory(dir))
        {
            throw Error("no folder " + tree.display(dir) + ": run the stages that write it first");
        }
        const std::vector<fs::path> scripts = findGnuplotScripts(dir);
        if (scripts.empty())
        {
            throw Error("no gnuplot scripts (*.gp) below " + tree.display(dir));
        }
        std::optional<StageLock> lock;
        if (!args.found("list")) lock.emplace(tree, "plotCase", log);

        if (args.found("list"))
        {
            for (const fs::path& script : scripts)
            {
                std::string line = tree.display(script) + " ->";
                for (const fs::path& out : gnuplotOutputs(script))
                {
                    line += " " + out.string();
                }
                log.info(line);
            }
            return 0;
        }

        int failed = 0, drawn = 0;
        for (const fs::path& script : scripts)
        {
            const GnuplotRun r = runGnuplot(script);
            for (const fs::path& image : r.images)
            {
                log.info("wrote " + tree.display(image));
                ++drawn;
            }
            if (!r.ok)
            {
                log.warning(r.message);
                ++failed;
            }
        }
        log.info(std::to_string(scripts.size() - failed) + " of " + std::to_string(scripts.size())
                 + " scripts ran, " + std::to_string(drawn) + " files drawn");
        if (failed > 0)
        {
            throw Error(std::to_string(failed) + " gnuplot script(s) failed (above)");
        }
        return 0;
    });
}
