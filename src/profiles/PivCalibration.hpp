/*---------------------------------------------------------------------------*\
Description
    The paper's PIV calibration (§3.2.2, Fig 7): over every height bin of
    every view of every case, pair the DEM truth of the slice a view sees
    (postProcessing/granularProfiles/demSV1/profiles.dat) with the PIV of
    that view (pivSV1/profiles.dat), and fit through the origin

        velocity_DEM = a velocity_PIV        (vx against u)
        T_DEM2D      = k T_PIV               (T2D against T)

    with R^2, the share of points within 10 % and 20 % of the fit, and a
    bootstrap 95 % interval on k (OriginFit). When both tables have the
    variance columns, also var_x,DEM = c var_u,PIV (the downslope velocity
    variance of the paper's Fig 5b), over the same bins. A bin is used when both sides
    are finite (NaN bins are skipped, never zero) and the DEM solid fraction
    there is at least minSolidFraction (bins above the free surface hold a
    few saltating grains, not a flow), and, unless keepSurfaceLayer, when the
    PIV table does not flag it as PIV's surface layer (column surfaceLayer,
    gf::PivSurfaceLayer: where PIV's windows straddle its own free surface;
    tables without the column are used whole). The DEM and PIV tables must have the
    same binHeight and bins that line up, or gf::Error names both files.
    The camera and PIV settings of the fields (piv/<view>/pivSetup, written by
    pivFoam) go into the `setup` sub-dictionary of constant/pivCalibration
    (the first case's; the others' differences listed as comments), which
    granularProfiles compares with the footage it applies k to.

Usage
    gf::PivCalibration c;
    c.minSolidFraction = 0.05;
    for (const auto& dir : cases) c.addCase(dir);
    c.fit();
    gf::atomicWriteText(tree.constant()/"pivCalibration", c.dictionaryText());
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "caseTree/PivSetup.hpp"
#include "profiles/OriginFit.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace gf
{

class PivCalibration
{
public:
    struct Pair
    {
        int caseIndex = 0;
        std::string view;
        double zD43 = 0;
        double demVelocity = 0, pivVelocity = 0;
        double demTemperature = 0, pivTemperature = 0;
        double demVariance = NAN, pivVariance = NAN;     //!< varX, varU (NaN: no such column)
    };

    double minSolidFraction = 0.05;
    //- Fit the bins PIV's surface layer holds too (gf::PivSurfaceLayer; the PIV table's
    //  surfaceLayer column): by default they are left out (surfaceBins counts them)
    bool keepSurfaceLayer = false;
    int resamples = 2000;
    std::uint64_t seed = 1;

    std::vector<std::string> cases;
    std::vector<Pair> pairs;
    //- piv/<view>/pivSetup of each case and view that has one ("case view", setup)
    std::vector<std::pair<std::string, PivSetup>> setups;
    int skippedBins = 0;
    int surfaceBins = 0;           //!< left out as PIV's surface layer (not in skippedBins)
    OriginFit velocity, temperature;
    OriginFit variance;            //!< slope NaN when fewer than 2 pairs have variances

    //- Every pivSV*/profiles.dat of the case with its demSV*; gf::Error when none
    void addCase(const fs::path& caseDir);
    //- One pair of tables; returns the number of pairs added
    int addTables(int caseIndex, const std::string& view, const fs::path& demFile,
                  const fs::path& pivFile);

    void fit();

    //- What differs between the setups of the cases and views and the first one's
    std::vector<std::string> setupMismatches() const;

    //- constant/pivCalibration, OpenFOAM syntax with a FoamFile header
    std::string dictionaryText() const;
    //- One row per pair (case index, view number, zD43, velocities, temperatures, k T_PIV,
    //  variances)
    DatTable pairTable() const;
    //- Fig 7 style: velocity, T and corrected T correlations
    std::string plotScript(const std::string& pairsFile, const std::string& png) const;
};

} // namespace gf
