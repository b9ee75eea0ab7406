/*---------------------------------------------------------------------------*\
Description
    checkErodibleFlow: validation checks of an erodible-bed case (issue 7)
    after its Allrun (demChuteFoam -> ... -> trackBoundary):

      - dem/chuteGeometry says periodic no and gives bedTop;
      - the front arrives: t_front = the first frame of
        postProcessing/trackBoundary/zones.dat with flow whose velocity maximum
        reaches frontVelocity (the creep of the bed top before the front, a few
        mm/s, also counts as flow for trackBoundary);
      - erosion: of the frames with flow after t_front, at least minEroded have
        the substrate top more than minDrop (d43) below the initial bed level
        (one odd frame is not enough);
      - DEM truth: after t_front, the mean vx of the grains whose centres lie
        inside the initial bed (between bedTop - 2 d43 and bedTop - 1 d43, in
        the column of columnWidth about windowCentre) exceeds minBedVelocity in
        at least one frame (the bed moves under the flow);
      - buffer zone: of the frames with flow after t_front, at least
        minFraction have a buffer zone whose exponential fit has R² >= minR2.

    Prints every number it tests. Exit 0 when all pass, 1 otherwise.

Usage
    checkErodibleFlow CASE [-minDrop 0.5] [-minBedVelocity 0.005] [-minR2 0.9]
                      [-minFraction 0.5] [-columnWidth 10] [-frontVelocity 0.05]
                      [-minEroded 0.1]
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseTree/DatWriter.hpp"
#include "frames/FrameFile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

int main(int argc, char** argv)
{
    if (argc < 2)
    {
        std::cerr << "Usage: checkErodibleFlow CASE [-minDrop D43] [-minBedVelocity M/S] "
                     "[-minR2 R2] [-minFraction F] [-columnWidth D43] [-frontVelocity M/S]\n";
        return 1;
    }
    const fs::path caseDir = argv[1];
    double minDrop = 0.5, minBedVelocity = 0.005, minR2 = 0.9, minFraction = 0.5, columnWidth = 10;
    double frontVelocity = 0.05, minEroded = 0.1;
    for (int i = 2; i + 1 < argc; i += 2)
    {
        const std::string o = argv[i];
        const double v = std::atof(argv[i + 1]);
        if (o == "-minDrop") minDrop = v;
        else if (o == "-minBedVelocity") minBedVelocity = v;
        else if (o == "-minR2") minR2 = v;
        else if (o == "-minFraction") minFraction = v;
        else if (o == "-columnWidth") columnWidth = v;
        else if (o == "-frontVelocity") frontVelocity = v;
        else if (o == "-minEroded") minEroded = v;
        else { std::cerr << "checkErodibleFlow: unknown option " << o << "\n"; return 1; }
    }
    try
    {
        bool ok = true;
        auto check = [&ok](bool pass, const std::string& what)
        {
            std::cout << (pass ? "PASS " : "FAIL ") << what << "\n";
            ok = ok && pass;
        };
        const gf::Dictionary geometry = gf::Dictionary::read((caseDir / "dem/chuteGeometry").string());
        const double d43 = geometry.lookup<double>("flowD43", "m");
        const double bedTop = geometry.lookup<double>("bedTop", "m");
        const double centre = geometry.lookup<double>("windowCentre", "m");
        check(!geometry.lookup<bool>("periodic"), "dem/chuteGeometry: periodic no");

        const gf::DatTable zones = gf::DatTable::read(caseDir / "postProcessing/trackBoundary/zones.dat");
        const double bed = std::stod(zones.commentValue("initialBedLevel"));
        const auto time = zones.column("time"), substrate = zones.column("substrateTop");
        const auto r2 = zones.column("bufferR2"), hasBuffer = zones.column("hasBuffer");
        const auto hasFlow = zones.column("hasFlow"), maxVelocity = zones.column("maxVelocity");
        std::size_t front = time.size();
        for (std::size_t i = 0; i < time.size(); ++i)
        {
            if (hasFlow[i] > 0.5 && maxVelocity[i] >= frontVelocity) { front = i; break; }
        }
        std::ostringstream s;
        s << "initial bed level " << bed << " m (DEM bedTop " << bedTop << " m, "
          << (bed - bedTop)/d43 << " d43 apart); " << time.size() << " frames in zones.dat";
        std::cout << s.str() << "\n";
        if (front == time.size())
        {
            check(false, "the front arrives (no frame with a velocity maximum of "
                         + std::to_string(frontVelocity) + " m/s)");
            return 1;
        }
        const double tFront = time[front];
        check(true, "the front arrives at t = " + std::to_string(tFront) + " s");

        double lowest = substrate[front];
        double tLowest = tFront;
        std::size_t flowing = 0, buffered = 0, eroded = 0;
        for (std::size_t i = front; i < time.size(); ++i)
        {
            if (std::isfinite(substrate[i]) && substrate[i] < lowest) { lowest = substrate[i]; tLowest = time[i]; }
            if (hasFlow[i] < 0.5) continue;
            ++flowing;
            if (std::isfinite(substrate[i]) && bed - substrate[i] > minDrop*d43) ++eroded;
            if (hasBuffer[i] > 0.5 && r2[i] >= minR2) ++buffered;
        }
        std::ostringstream e;
        const double erodedFraction = flowing ? double(eroded)/flowing : 0.0;
        e << "erosion: the substrate top lies more than " << minDrop << " d43 below the initial"
          << " bed level in " << eroded << " of " << flowing << " flowing frames after the front ("
          << 100*erodedFraction << " %, >= " << 100*minEroded << " %); deepest " << (bed - lowest)/d43
          << " d43 at t = " << tLowest << " s";
        check(erodedFraction >= minEroded, e.str());
        std::ostringstream b;
        const double fraction = flowing ? double(buffered)/flowing : 0.0;
        b << "buffer zone with R2 >= " << minR2 << " in " << buffered << " of " << flowing
          << " flowing frames after the front (" << 100*fraction << " %, >= " << 100*minFraction << " %)";
        check(fraction >= minFraction, b.str());

        // DEM truth: grains inside the initial bed move after the front
        double fastest = 0, tFastest = 0;
        std::size_t framesAfter = 0;
        for (const fs::path& f : gf::listFrames(caseDir / "dem/frames"))
        {
            const gf::Frame frame = gf::readFrame(f);
            if (frame.time < tFront) continue;
            ++framesAfter;
            double sum = 0, n = 0;
            for (std::size_t i = 0; i < frame.size(); ++i)
            {
                if (frame.type[i] != 1.0f || std::abs(frame.x[i] - centre) > 0.5*columnWidth*d43) continue;
                if (frame.z[i] < bedTop - 2*d43 || frame.z[i] > bedTop - d43) continue;
                sum += frame.vx[i];
                n += 1;
            }
            const double mean = n > 0 ? sum/n : 0.0;
            if (mean > fastest) { fastest = mean; tFastest = frame.time; }
        }
        std::ostringstream v;
        v << "DEM: largest mean vx inside the initial bed (1-2 d43 below bedTop) " << fastest
          << " m/s at t = " << tFastest << " s over " << framesAfter << " frames after the front (> "
          << minBedVelocity << ")";
        check(fastest > minBedVelocity, v.str());
        return ok ? 0 : 1;
    }
    catch (const std::exception& ex)
    {
        std::cerr << "checkErodibleFlow: " << ex.what() << "\n";
        return 1;
    }
}
