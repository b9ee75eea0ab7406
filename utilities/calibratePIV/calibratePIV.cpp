/*---------------------------------------------------------------------------*\
Application
    calibratePIV

Description
    The paper's PIV calibration (§3.2.2, Fig 7). Gathers matching (DEM T_2D,
    PIV T) and (DEM vx, PIV u) profile pairs over every height bin, view and
    case given, fits velocity_DEM = a velocity_PIV and T_DEM2D = k T_PIV
    through the origin, and reports a, k, R^2, the share of points within
    10 % and 20 % of the fit and a bootstrap 95 % interval on k.

    Reads   <case>/postProcessing/granularProfiles/{demSVn,pivSVn}/profiles.dat
    Writes  <-case>/constant/pivCalibration (read by granularProfiles, which
            then also writes k T_PIV), with the camera and PIV settings k holds
            for (`setup`, from piv/<view>/pivSetup), and <-case>/postProcessing/
            calibratePIV/pairs.dat, calibration.gp, calibration.png.

    Bins granularProfiles flags as PIV's surface layer (column surfaceLayer:
    within half the largest PIV window of PIV's own free surface, or beyond
    that window's quarter rule) are left out unless -keepSurfaceLayer.

    Each -cases entry is a case directory, relative to the current folder.
    Without -cases the -case directory alone is used.

Usage
    calibratePIV -case cases/chuteFixed38
    calibratePIV -case cases/pivCalibration -cases 'cases/chuteFixed36 cases/chuteFixed38 cases/chuteFixed40'
\*---------------------------------------------------------------------------*/
#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/Gnuplot.hpp"
#include "profiles/PivCalibration.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

using namespace gf;

namespace
{

std::string percent(double fraction)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << 100*fraction << " %";
    return s.str();
}

std::string number(double v)
{
    std::ostringstream s;
    s << std::setprecision(4) << v;
    return s.str();
}

} // namespace


int main(int argc, char** argv)
{
    ArgSpec spec("calibratePIV", "Fit T_DEM2D = k T_PIV and v_DEM = a v_PIV over cases (paper Fig 7).");
    spec.addOption("cases", "'DIR DIR ...'", "cases to gather (default: the -case directory)");
    spec.addOption("minSolidFraction", "PHI", "skip bins whose DEM solid fraction is below PHI (default 0.05)");
    spec.addOption("resamples", "N", "bootstrap resamples for the 95 % interval (default 2000)");
    spec.addBoolOption("keepSurfaceLayer", "also fit the bins granularProfiles flags as PIV's surface"
                       " layer (column surfaceLayer: within half the largest window of PIV's free surface"
                       " or beyond its quarter rule; left out by default)");
    spec.addExample("calibratePIV -case cases/chuteFixed38");
    spec.addExample("calibratePIV -case cases/pivCalibration -cases 'cases/chuteFixed36 cases/chuteFixed38'");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        const CaseTree tree(args.caseDir());
        PivCalibration calibration;
        if (args.found("minSolidFraction"))
        {
            calibration.minSolidFraction = args.optionDouble("minSolidFraction");
            if (!(calibration.minSolidFraction >= 0.0 && calibration.minSolidFraction < 1.0))
            {
                throw Error("-minSolidFraction must be in [0, 1) (a solid fraction; got '"
                            + args.option("minSolidFraction") + "')");
            }
        }
        if (args.found("resamples")) calibration.resamples = args.optionInt("resamples");
        calibration.keepSurfaceLayer = args.found("keepSurfaceLayer");

        const StageLock lock(tree, "calibratePIV", log);
        std::vector<std::string> cases;
        std::istringstream list(args.optionOrDefault("cases", args.caseDir()));
        for (std::string c; list >> c;) cases.push_back(c);
        if (cases.empty())
        {
            throw Error("-cases is empty");
        }
        for (const std::string& c : cases)
        {
            const std::size_t before = calibration.pairs.size();
            calibration.addCase(c);
            log.info(c + ": " + std::to_string(calibration.pairs.size() - before) + " bin pairs");
        }
        calibration.fit();

        const OriginFit& v = calibration.velocity;
        const OriginFit& t = calibration.temperature;
        log.info("velocity_DEM = " + number(v.slope) + " velocity_PIV, R2 = " + number(v.r2)
                 + ", " + percent(v.within10) + " within 10 %, " + percent(v.within20)
                 + " within 20 % (paper: 0.994, R2 0.999)");
        log.info("T_DEM2D = " + number(t.slope) + " T_PIV, R2 = " + number(t.r2) + ", "
                 + percent(t.within10) + " within 10 %, " + percent(t.within20)
                 + " within 20 %, 95 % interval of k " + number(t.ciLow) + " to "
                 + number(t.ciHigh) + " (paper: 1.344, R2 0.992, 79.75 % and 96.2 %)");
        if (std::isfinite(calibration.variance.slope))
        {
            const OriginFit& c = calibration.variance;
            log.info("varX_DEM = " + number(c.slope) + " varU_PIV, R2 = " + number(c.r2)
                     + ", 95 % interval " + number(c.ciLow) + " to " + number(c.ciHigh));
        }
        log.info(std::to_string(calibration.pairs.size()) + " pairs used, "
                 + std::to_string(calibration.skippedBins) + " bins skipped (NaN, or solid fraction < "
                 + number(calibration.minSolidFraction) + ")"
                 + (calibration.surfaceBins > 0 ? ", " + std::to_string(calibration.surfaceBins)
                    + " left out as PIV's surface layer (-keepSurfaceLayer keeps them)" : std::string()));

        fs::create_directories(tree.constant());
        for (const std::string& m : calibration.setupMismatches())
        {
            log.warning("the cases were filmed or processed differently (" + m + "): one k for both"
                        " mixes two setups (pivSetup beside their PIV fields)");
        }
        if (calibration.setups.empty())
        {
            log.warning("no piv/<view>/pivSetup in the cases (PIV of an older pivFoam): the calibration"
                        " cannot say which camera and PIV settings its k holds for");
        }
        atomicWriteText(tree.constant()/"pivCalibration", calibration.dictionaryText());
        const fs::path dir = tree.postProcessing("calibratePIV");
        calibration.pairTable().write(dir/"pairs.dat");
        atomicWriteText(dir/"calibration.gp", calibration.plotScript("pairs.dat", "calibration.png"));
        const GnuplotRun plot = runGnuplot(dir/"calibration.gp");
        if (!plot.ok)
        {
            log.warning(plot.message);
        }
        log.info("wrote " + tree.display(tree.constant()/"pivCalibration") + " and "
                 + tree.display(dir/"calibration.png"));
        return 0;
    });
}
