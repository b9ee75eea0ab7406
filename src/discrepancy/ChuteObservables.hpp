/*---------------------------------------------------------------------------*\
Description
    gf::ChuteObservables: what a chute model or a measurement yields and
    findMissingEffect compares: the velocity and granular-temperature profiles
    (bin centres z above the base, 1 d43 bins), the flow height and the
    surface velocity. SI units. NaN marks a bin without data.

    For an erodible bed, the boundary trace: the erosion depth (initial bed
    level - substrate top, trackBoundary's zones.dat `erosionDepth`) at the
    times traceTime; empty otherwise. Views are averaged time by time.

    A model may also give point profiles on a fine grid (pointZ, pointU,
    pointT): a bin is then the mean over its part below the model's flow
    height (a bin wholly above it takes the surface value), which keeps the
    comparison smooth in the model's flow height.

    From a case: a profiles.dat table (gf::DatTable) with columns `z [m]`,
    `u [m/s]`, `T [m^2/s^2]` (another name can be given for each) and the
    comment lines `# flowHeight H [m]` and `# surfaceVelocity U [m/s]`. When
    a comment is absent: with a `samples` column (granularProfiles), the flow
    height is where the samples per bin fall to half their bulk level (the
    median of the lower half of the bins), interpolated between bin centres,
    and the surface velocity is u half a bin below it; otherwise the top of
    the highest bin with data and that bin's u. A table with a `zD43` column
    and a `# d43` comment (granularProfiles) gives heights above its own base
    top, z = zD43·d43. An optional column `phi` gives the solid fraction per bin
    and a comment `# holdup H [m]` the holdup. fromFile() also reads the
    cross-slope surface velocity from crossSlope.dat beside the table.

Usage
    gf::ChuteObservables m = gf::ChuteObservables::fromTable(
        gf::DatTable::read("postProcessing/muIChuteFoam/profiles.dat"));
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/DatWriter.hpp"

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace gf
{

struct ChuteObservables
{
    std::vector<double> z;              //!< bin centres [m]
    std::vector<double> u;              //!< mean downslope velocity [m/s]
    std::vector<double> T;              //!< granular temperature [m^2/s^2]
    double flowHeight = 0.0;            //!< m
    double surfaceVelocity = 0.0;       //!< m/s
    //- Where measured (a DEM record, a weighed flow): the solid fraction per bin and
    //  the holdup ∫φ dz [m] (solid volume per unit bed area); empty / NaN otherwise
    std::vector<double> phi;
    double holdup = std::numeric_limits<double>::quiet_NaN();

    //- Optional point profiles from 0 to flowHeight (a continuum model's grid):
    //  when present, bins are averaged from them over the measured bins
    std::vector<double> pointZ, pointU, pointT, pointPhi;

    //- Boundary trace of an erodible bed (bulkingModels): erosion depth [m] at traceTime [s]
    std::vector<double> traceTime, erosionDepth;

    //- The free surface's downslope velocity across the chute [m/s] (crossU) at the
    //  distance crossY [m] from the view's wall (a camera above the flow; DEM truth:
    //  gf::CrossSlopeProfile); empty where not measured
    std::vector<double> crossY, crossU;

    static ChuteObservables fromTable
    (
        const DatTable& table,
        const std::string& velocityColumn = "u",
        const std::string& temperatureColumn = "T"
    );

    //- fromTable of the table at `path`, with the cross-slope profile of the file
    //  crossSlope.dat beside it (columns yWall [m], u [m/s]) when that exists
    static ChuteObservables fromFile
    (
        const std::filesystem::path& path,
        const std::string& velocityColumn = "u",
        const std::string& temperatureColumn = "T"
    );

    //- Bin-by-bin mean of views with the same bins; a view that ends lower has no
    //  data (NaN) in the bins above its last one
    static ChuteObservables mean(const std::vector<ChuteObservables>& views);

    //- The error mean() gives for views whose bins differ (one may end lower)
    static void requireSameBins(const std::vector<ChuteObservables>& views);

    //- Height where `samples` falls to half its bulk level (see above)
    static double occupancyHeight
    (
        const std::vector<double>& z, const std::vector<double>& samples, double binHeight
    );

    //- Linear interpolation of the finite entries of f at zq (the end values beyond)
    static double valueAt(const std::vector<double>& z, const std::vector<double>& f, double zq);
};

} // namespace gf
