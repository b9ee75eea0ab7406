#include "imaging/CameraView.hpp"

#include <sstream>

namespace gf
{

const char* CameraView::wallName(Wall wall)
{
    return wall == Wall::yLow ? "yLow" : "yHigh";
}


std::string CameraView::viewInfoText() const
{
    std::ostringstream out;
    out.precision(10);
    out << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
        << "    class       dictionary;\n    object      viewInfo;\n}\n\n"
        << "// Written by renderSideViews. origin is the centre of the bottom-left pixel;\n"
        << "// image columns increase with x (downslope) in every view, image row 0 is the\n"
        << "// highest z. " << (wall == Wall::yLow
            ? "SV1-type view: camera at yLow looking in +y."
            : "Camera at yHigh looking in -y; the image is mirrored so x still increases to the right.")
        << "\n\n"
        << "view            " << name << ";\n"
        << "pixelSize       " << pixelSize << " [m];\n"
        << "origin          (" << x0 << " " << z0 << ") [m];\n"
        << "nx              " << nx << ";\n"
        << "nz              " << nz << ";\n"
        << "wall            " << wallName(wall) << " " << wallY << " [m];\n"
        << "lookDirection   (0 " << (wall == Wall::yLow ? 1 : -1) << " 0);\n"
        << "imageXDirection right;\n"
        << "depthOfField    " << depthOfField << " [m];\n"
        << "frameRate       " << frameRate << " [Hz];\n"
        << "flowD43         " << d43 << " [m];\n";
    return out.str();
}

} // namespace gf
