/*---------------------------------------------------------------------------*\
Application
    muIChuteFoam

Description
    Steady 1-D μ(I) flow down a rough incline (Jop, Forterre & Pouliquen
    2005, 2006) with optional sidewall friction and a rolling-resistance
    proxy: the cheap continuum model of findMissingEffect. It writes the
    observables of the DEM chain: velocity and granular-temperature profiles
    in 1 d43 bins, flow height and surface velocity, and the solid fraction
    per bin and the holdup (measured in a lab by weighing, in the DEM from the
    grains), which findMissingEffect can hold out. Model and closures:
    src/continuum/MuIChuteSolver.hpp and docs/muIChuteFoam.md.

Usage
    muIChuteFoam -case cases/muIChute

    Reads constant/muIProperties and system/controlDict; writes
    postProcessing/muIChuteFoam/profiles.dat (columns z [m], zD43 [],
    u [m/s], T [m^2/s^2], phi []; comments flowHeight, surfaceVelocity,
    holdup, particleDiameter).
\*---------------------------------------------------------------------------*/
#include "caseTree/Application.hpp"
#include "caseTree/CaseTree.hpp"
#include "caseTree/DatWriter.hpp"
#include "continuum/MuIChuteSolver.hpp"

#include <sstream>

using namespace gf;

int main(int argc, char** argv)
{
    ArgSpec spec("muIChuteFoam",
                 "Steady 1-D mu(I) inclined-plane flow with sidewall friction and a"
                 " rolling-resistance proxy; writes the profiles the DEM chain measures.");
    spec.addDictionary("constant/muIProperties");
    spec.addDictionary("system/controlDict");
    spec.addExample("muIChuteFoam -case cases/muIChute");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        const CaseTree tree(args.caseDir());
        const MuIProperties properties = MuIProperties::read(tree.readDict("constant/muIProperties"));
        const MuINumerics numerics =
            MuINumerics::read(tree.readDict("system/controlDict"), properties.particleDiameter);

        const StageLock lock(tree, "muIChuteFoam", log);
        const MuIChuteSolution s = MuIChuteSolver(numerics).solve(properties);

        const double d = properties.particleDiameter;
        DatTable table({{"z", "m"}, {"zD43", ""}, {"u", "m/s"}, {"T", "m^2/s^2"}, {"phi", ""}});
        auto comment = [&table](const std::string& key, double value, const std::string& units)
        {
            std::ostringstream line;
            line.precision(10);
            line << key << " " << value << " [" << units << "]";
            table.addComment(line.str());
        };
        table.addComment("muIChuteFoam: steady mu(I) inclined-plane flow, bins of "
                         + std::to_string(numerics.binHeight/d) + " d43");
        comment("flowHeight", s.flowHeight, "m");
        comment("surfaceVelocity", s.surfaceVelocity, "m/s");
        comment("holdup", s.holdup, "m");
        comment("particleDiameter", d, "m");
        for (std::size_t k = 0; k < s.binZ.size(); ++k)
        {
            table.addRow({s.binZ[k], s.binZ[k]/d, s.binU[k], s.binT[k], s.binPhi[k]});
        }
        const fs::path out = tree.postProcessing("muIChuteFoam") / "profiles.dat";
        table.write(out);

        std::ostringstream summary;
        summary << "flow height " << s.flowHeight/d << " d43, surface velocity "
                << s.surfaceVelocity << " m/s, " << s.binZ.size() << " bins, "
                << s.iterations << " iterations; wrote " << tree.display(out);
        log.info(summary.str());
        return 0;
    });
}
