/*---------------------------------------------------------------------------*\
Application
    findMissingEffect

Description
    Find where a model and a measurement disagree, name the missing effect,
    add it to the model and show the gap shrink (docs/findMissingEffect.md).
    The driver is gf::FindMissingEffectCase (src/discrepancy).
    The model is a case directory (muIChuteFoam, or the DEM chain of
    demChuteFoam, renderSideViews, pivFoam and granularProfiles), run as copies under
    <modelCase>/findMissingEffect/runs/NNN (resumable); the measured case
    provides replicate views (SV1, SV2) or time windows of its profiles.
    For an erodible bed, model kind bulkingModels: one erosion law of the
    model case's system/postProcessDict (bulking), evaluated in-process
    (gf::BulkingModel, no case copies), driven by the mean flow series of
    two measured views (trackBoundary's zones.dat of SV1 and SV2), compared
    by the boundary trace (erosion depth against time); its effect is
    debulking. Set-up errors (unknown effect or law, missing observable or
    column, budget too small) stop the study before any run.
    Designed further experiments (`experiments`, e.g. the same chute at
    another width, measured in a folder of the measured case): every trial
    runs the model case once per experiment and the gap stacks them, each
    with its own bins and noise (docs/dictionaries.md).

Usage
    findMissingEffect -case cases/hidden/rolling -model cases/muIChute
    findMissingEffect -case cases/erodibleMeasured -model cases/erodibleModel

    Reads <modelCase>/system/findMissingEffectDict; writes
    postProcessing/findMissingEffect/report.md, report.json, profiles.dat
    (trace.dat for a boundary trace), scores.dat, plots.gp and (with
    gnuplot) velocity.png, temperature.png (boundaryTrace.png), scores.png
    in the measured case, and <modelCase>.with<Effect> when an effect is
    named (the calibrated size and re-tuned baseline written in).

    bulkingModels, in <modelCase>/system/findMissingEffectDict:
        model { kind bulkingModels; law fagentsBaloga2006; }
        measured { views ("postProcessing/trackBoundary/SV1/zones.dat"
                          "postProcessing/trackBoundary/SV2/zones.dat"); noiseModel replicates; }
        observables (boundaryTrace);
        candidates (debulking);
        retune { lambda { key system/postProcessDict/bulking/fagentsBaloga2006Coeffs/lambda;
                          step 0.01; min 0.1; max 20; } }
    (a synthetic pair of such cases: makeBulkingCase make DIR, in
    tests/validation/findMissingEffectBulking)
\*---------------------------------------------------------------------------*/
#include "caseDict/Error.hpp"
#include "caseTree/Application.hpp"
#include "discrepancy/FindMissingEffectCase.hpp"

using namespace gf;

int main(int argc, char** argv)
{
    ArgSpec spec("findMissingEffect",
                 "Find where model and measurement disagree, name the missing effect,"
                 " calibrate it and report the gap before and after (profiles, or the boundary"
                 " trace of an erodible bed with model kind bulkingModels).");
    spec.addOption("model", "DIR", "the model case (holds system/findMissingEffectDict)");
    spec.addDictionary("<model>/system/findMissingEffectDict");
    spec.addExample("findMissingEffect -case cases/hidden/rolling -model cases/muIChute");
    spec.addExample("findMissingEffect -case cases/hidden/rolling -model cases/muIChute"
                    "   (model { kind muIChuteFoam; inProcess yes; } heldOut (holdup solidFraction);"
                    " maxEffects 3; -- joint fits, several effects, held-out checks)");
    spec.addExample("findMissingEffect -case sidewallFriction -model ../modelTwoWidths"
                    "   (experiments { wide { measured wide; set { constant/muIProperties/channelWidth"
                    " 20 [d43]; } } } -- a designed second experiment: the same chute twice as wide,"
                    " measured in sidewallFriction/wide)");
    spec.addExample("cd cases/muIChute/hidden/pivSpatialAveraging && findMissingEffect -model ../model"
                    "   (a named effect is checked against the catalogue's other effects: \"ambiguous:"
                    " pivSpatialAveraging or restitution (not a candidate)\"; lookAlikes (); when the"
                    " grains' restitution is known)");
    spec.addExample("findMissingEffect -case erodibleMeasured -model erodibleModel"
                    "   (model { kind bulkingModels; }, observables (boundaryTrace);)");

    return runApplication(spec, argc, argv, [](const ArgList& args, Log& log)
    {
        if (!args.found("model"))
        {
            throw Error("findMissingEffect needs -model <modelCase>");
        }
        FindMissingEffectCase study(args.caseDir(), args.option("model"), args.commandLine(), log);
        return study.run();
    });
}
