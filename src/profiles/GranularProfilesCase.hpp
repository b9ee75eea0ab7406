/*---------------------------------------------------------------------------*\
Description
    gf::GranularProfilesCase: the driver of granularProfiles (docs/granularProfiles.md).
    Profiles of velocity, variance and granular temperature at height intervals
    of binHeight above the rough base (paper §2.5):

        dem()   DEM truth from dem/frames for the whole domain (subset dem) and
                the near-wall slices the side views see (demSV1, demSV2), with
                crossSlope.dat (the free surface's velocity across the chute);
                transient: frame by frame
        piv()   PIV of one view (subset piv<view>): valid vectors only, T_PIV
                (eqs 3-4), k T_PIV with constant/pivCalibration, the base from
                the footage with `baseTop auto`; transient: frame by frame

    Output: postProcessing/granularProfiles/<subset>/profiles.dat (or
    transient.dat), steadyState.dat, a gnuplot script beside each and its PNG.

Usage
    gf::GranularProfilesCase run(tree, settings, log);
    int status = source == "dem" ? run.dem(transient) : run.piv("SV1", transient, false);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "profiles/ProfileSettings.hpp"

#include <string>

namespace gf
{

class GranularProfilesCase
{
public:
    //- The name of its stage (the postProcessing folder, the lock)
    static const std::string stage;

    GranularProfilesCase(CaseTree tree, ProfileSettings settings, Log& log);

    //- -source dem; returns the exit status
    int dem(bool transient);
    //- -source piv -view `view`; detectWindow: the paper's criterion even when DEM
    //  profiles give a window
    int piv(const std::string& view, bool transient, bool detectWindow);

private:
    CaseTree tree_;
    ProfileSettings settings_;
    Log& log_;
};

} // namespace gf
