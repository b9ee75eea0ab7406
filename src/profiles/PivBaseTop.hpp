/*---------------------------------------------------------------------------*\
Description
    gf::pivBaseTop: the top of the static substrate (a fixed rough base, or a
    bed that does not move in the window) from the PIV fields of a view, for
    footage whose base height nobody measured (postProcessDict `baseTop auto`;
    issue 19). The paper separates flowing from static grains by the PIV error
    floor, 0.025 px/frame (§2.5; gf::pivErrorFloor): here the mean downslope
    displacement of each row of vectors (valid vectors only, every column,
    averaged over up to `maxFields` fields spread evenly over the series) is
    followed from the lowest row up; the static band ends at the first of
    `persistence` consecutive rows whose |mean| exceeds the threshold (the
    search starts at the lowest static row: the row at the image's edge may
    read above the floor; static rows read 0.019-0.027 px/frame on the lab
    footage of ctest labChute and its blind variants, so the paper's floor is
    close to our PIV's own bias there), and the
    static band's top is where the mean crosses it, linearly between that row
    and the one below. A window moves as soon as its upper half reaches the
    moving grains, so the crossing lies about half the last window below the
    grains' top: the base top is the crossing plus `windowHalf` (half the last
    window, in metres; on the CI's lab footage, ctest -R labChute, 0.02 d43
    above the DEM's baseTop with it, 0.21 d43 below without; docs/labFootage.md).
    Two lowest rows that already move (no static band in view) and a band that
    never ends (nothing flows) are errors naming the first field.

Usage
    gf::PivBaseTop base = gf::pivBaseTop(paths, 0.025, 0.5*lastWindow*pixelSize);
    settings.baseTop = base.z;
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

namespace gf
{

struct PivBaseTop
{
    double z = 0.0;                     //!< [m], in the fields' frame
    double crossing = 0.0;              //!< [m], the static band's top (z - windowHalf)
    double threshold = 0.0;             //!< px/frame
    std::size_t fields = 0;             //!< fields averaged
    std::vector<double> rowZ;           //!< [m], lowest first
    std::vector<double> rowDisplacement;   //!< mean downslope displacement per row [px/frame]
};

PivBaseTop pivBaseTop
(
    const std::vector<std::filesystem::path>& fields, double threshold, double windowHalf = 0.0,
    int persistence = 2, std::size_t maxFields = 200
);

} // namespace gf
