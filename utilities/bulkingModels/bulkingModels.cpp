/*---------------------------------------------------------------------------*\
Application
    bulkingModels

Description
    Compare depth-averaged erosion-deposition laws with the measured
    flow-substrate boundary (paper §4.4, Fig 10): Bernard et al. 2014
    (bernard2014, eqs 7-9) and Fagents & Baloga 2006 (fagentsBaloga2006,
    eqs 10-12), or any registered law, selected by name in
    system/postProcessDict (bulking/models), driven by trackBoundary's
    v_f(t) and h(t), calibrated to the observed maximum erosion depth.
    Writes postProcessing/bulkingModels/bedLevel.dat, errors.dat,
    bulkingModels.gp and bulkingModels.png (docs/bulkingModels.md).

Usage
    bulkingModels -case cases/chuteErodible31
    bulkingModels -case cases/chuteErodible31 -zones other/zones.dat -noPlot
    bulkingModels -listModels
\*---------------------------------------------------------------------------*/
#include "bulking/BulkingModels.hpp"
#include "caseTree/Application.hpp"
#include "caseTree/Gnuplot.hpp"

#include <cstdlib>
#include <iostream>
#include <sstream>

using namespace gf;

int main(int argc, char** argv)
{
    ArgSpec spec("bulkingModels",
                 "Predict the bed level with erosion laws driven by the tracked flow; compare with the observed.");
    spec.addOption("zones", "FILE", "the zones table (default postProcessing/trackBoundary/zones.dat)");
    spec.addBoolOption("noPlot", "write the gnuplot script but do not run gnuplot");
    spec.addBoolOption("listModels", "print the registered erosion laws and exit");
    spec.addDictionary("system/postProcessDict");
    spec.addExample("bulkingModels -case cases/chuteErodible31");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        if (args.found("listModels"))
        {
            for (const std::string& name : ErosionLaw::names()) std::cout << name << '\n';
            return 0;
        }
        CaseTree tree(args.caseDir());
        const BulkingModels stage(tree, args.optionOrDefault("zones", ""));
        const StageLock lock(tree, "bulkingModels", log);
        std::ostringstream what;
        what << stage.series().size() << " times, observed maximum erosion depth "
             << stage.series().maxObservedErosion() << " m";
        log.info(what.str());

        for (const BulkingModels::Result& r : stage.run())
        {
            std::ostringstream line;
            line << r.name << ": ";
            if (r.calibration)
            {
                line << r.calibration->parameter << " = " << r.calibration->value << " "
                     << r.law->parameterUnits(r.calibration->parameter)
                     << (r.calibration->converged ? " (calibrated)" : " (NOT converged: closest value)") << ", ";
                if (!r.calibration->converged)
                {
                    log.warning(r.name + ": no " + r.calibration->parameter
                                + " in its range reproduces the observed maximum erosion depth");
                }
            }
            line << "max depth " << r.prediction.maxErosionDepth << " m, RMS error " << r.errors.rms
                 << " m, max-depth error " << r.errors.maxDepthError << " m";
            log.info(line.str());
        }
        const fs::path out = stage.outputDir();
        log.info("wrote " + tree.display(out / "bedLevel.dat") + ", errors.dat");
        if (!args.found("noPlot"))
        {
            const GnuplotRun plot = runGnuplot(out / "bulkingModels.gp");
            if (!plot.ok) log.warning(plot.message);
            for (const fs::path& image : plot.images) log.info("wrote " + tree.display(image));
        }
        return 0;
    });
}
