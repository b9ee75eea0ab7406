/*---------------------------------------------------------------------------*\
Description
    gf::ChuteObservables: what a chute model or a measurement yields and
    findMissingEffect compares: the velocity and granular-temperature profiles
    (bin centres z above the base, 1 d43 bins), the flow height and the
    surface velocity. SI units. NaN marks a bin without data.

    A model may also give point profiles on a fine grid (pointZ, pointU,
    pointT): a bin is then the mean over its part below the model's flow
    height (a bin wholly above it takes the surface value), which keeps the
    comparison smooth in the model's flow height.

    From a case: a profiles.dat table (gf::DatTable) with columns `z [m]`,
    `u [m/s]`, `T [m^2/s^2]` (another name can be given for each) and the
    comment lines `# flowHeight H [m]` and `# surfaceVelocity U [m/s]`; when
    a comment is absent, the flow height is taken as the top of the highest
    bin with data and the surface velocity as that bin's u.

Usage
    gf::ChuteObservables m = gf::ChuteObservables::fromTable(
        gf::DatTable::read("postProcessing/muIChuteFoam/profiles.dat"));
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/DatWriter.hpp"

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

    //- Optional point profiles from 0 to flowHeight (a continuum model's grid):
    //  when present, bins are averaged from them over the measured bins
    std::vector<double> pointZ, pointU, pointT;

    static ChuteObservables fromTable
    (
        const DatTable& table,
        const std::string& velocityColumn = "u",
        const std::string& temperatureColumn = "T"
    );
};

} // namespace gf
