/*---------------------------------------------------------------------------*\
Description
    gf::ChuteWalls: what the renderer needs from dem/chuteGeometry (written by
    demChuteFoam; tests write a hand-made one): the periodic length, the two
    side walls, the base top and the flow d43.

    Property | Description                              | Required | Default | Units
    xLength  | periodic (or imaged) length along x      | yes      |         | m
    yLow     | y of the SV1 wall                        | yes      |         | m
    yHigh    | y of the SV2 wall                        | yes      |         | m
    baseTop  | top of the rough base                    | no       | 0       | m
    periodic | draw grains across x = 0 / xLength       | no       | yes     |
    flowD43  | flow d43 (resolves [d43] in cameraProperties) | yes |         | m

Usage
    gf::ChuteWalls walls = gf::ChuteWalls::read(tree.dem() / "chuteGeometry");
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>

namespace gf
{

struct ChuteWalls
{
    double xLength = 0.0;
    double yLow = 0.0;
    double yHigh = 0.0;
    double baseTop = 0.0;
    bool periodic = true;
    double flowD43 = 0.0;

    static ChuteWalls read(const std::filesystem::path& path);
};

} // namespace gf
