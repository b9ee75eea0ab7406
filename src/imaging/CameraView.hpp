/*---------------------------------------------------------------------------*\
Description
    gf::CameraView: one side-wall camera (SV1, SV2) of a chute: which wall it
    looks through, how far into the flow it sees (depthOfField), and the
    orthographic pixel grid on the x-z plane.

    Pixel grid (the images/<view>/viewInfo interface):
        origin (x0 z0) = physical position of the CENTRE of the bottom-left pixel;
        column c has x = x0 + c*pixelSize (x increases to the right in BOTH views);
        image row r (row 0 = top of the picture) has z = z0 + (nz - 1 - r)*pixelSize.
    SV1 sits at y = yLow and looks in +y; SV2 sits at y = yHigh and looks in -y.
    A physical camera at yHigh would see x increasing to the LEFT; SV2 images are
    mirrored so that PIV u > 0 means downslope in both views.

Usage
    gf::CameraView view;
    view.name = "SV1"; view.wall = gf::CameraView::Wall::yLow; view.wallY = 0;
    view.pixelSize = 4e-5; view.x0 = 2e-5; view.z0 = 2e-5; view.nx = 219; view.nz = 400;
    double c = view.column(x), r = view.row(z);     // continuous pixel coordinates
    double s = view.distanceFromWall(y);            // >= 0 inside the chute
    gf::atomicWriteText(dir / "viewInfo", view.viewInfoText());
\*---------------------------------------------------------------------------*/
#pragma once

#include <string>

namespace gf
{

class CameraView
{
public:
    enum class Wall { yLow, yHigh };

    std::string name;
    Wall wall = Wall::yLow;
    double wallY = 0.0;          //!< y of the wall the camera looks through [m]
    double depthOfField = 0.0;   //!< particles whose centre is within this of the wall are drawn [m]
    double pixelSize = 4e-5;     //!< [m/px]
    double x0 = 0.0, z0 = 0.0;   //!< centre of the bottom-left pixel [m]
    int nx = 0, nz = 0;          //!< image width and height [px]
    double frameRate = 0.0;      //!< camera frame rate [Hz]
    double d43 = 0.0;            //!< flow d43, written to viewInfo for PIV window sizes [m]

    static const char* wallName(Wall wall);

    //- Distance of a point from the wall plane, positive into the chute [m]
    double distanceFromWall(double y) const
    {
        return wall == Wall::yLow ? y - wallY : wallY - y;
    }

    //- Continuous column coordinate: pixel c spans [c - 0.5, c + 0.5)
    double column(double x) const { return (x - x0)/pixelSize; }
    //- Continuous row coordinate, row 0 at the top (highest z)
    double row(double z) const { return (nz - 1) - (z - z0)/pixelSize; }
    double xOfColumn(double c) const { return x0 + c*pixelSize; }
    double zOfRow(double r) const { return z0 + ((nz - 1) - r)*pixelSize; }

    //- The viewInfo dictionary (FoamFile header included)
    std::string viewInfoText() const;
};

} // namespace gf
