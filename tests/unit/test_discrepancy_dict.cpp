/*---------------------------------------------------------------------------*\
Description
    findMissingEffectDict's checks made on reading, before any run: the
    candidates (each an effect of the catalogue, each once) and the measured
    views (their bins agree), each error naming the dictionary's file and
    line, the keyword and, for the views, their files.
\*---------------------------------------------------------------------------*/
#include "TestSupport.hpp"

#include "caseDict/Dictionary.hpp"
#include "caseTree/CaseTree.hpp"
#include "discrepancy/FindMissingEffectDict.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace gf::test;

namespace
{

void writeProfiles(const fs::path& file, int bins, int skip = -1)
{
    fs::create_directories(file.parent_path());
    std::ofstream out(file);
    out << "# flowHeight 0.01 [m]\n# surfaceVelocity 0.5 [m/s]\n# z [m] zD43 [] u [m/s] T [m^2/s^2]\n";
    for (int k = 0; k < bins; ++k)
    {
        if (k == skip) continue;
        const double z = (k + 0.5)*0.001;
        out << z << " " << k + 0.5 << " " << 0.05*(k + 1) << " " << 1e-4*(k + 1) << "\n";
    }
}

} // namespace


TEST(FindMissingEffectDict, CandidatesAreEffectsOfTheCatalogueEachOnce)
{
    const gf::Dictionary ok = gf::Dictionary::parse("candidates (restitution rollingResistance);\n", "fme");
    EXPECT_EQ(gf::missingEffectDict::readCandidates(ok),
              (std::vector<std::string>{"restitution", "rollingResistance"}));

    const gf::Dictionary typo = gf::Dictionary::parse("runBudget 4;\ncandidates (rollingResistence);\n", "fme");
    EXPECT_GF_ERROR(gf::missingEffectDict::readCandidates(typo),
                    AllOf(HasSubstr("fme at line 2:"), HasSubstr("candidates: unknown effect 'rollingResistence'"),
                          HasSubstr("valid effects: basalRoughness cohesion")));

    const gf::Dictionary twice = gf::Dictionary::parse("candidates (debulking cohesion debulking);\n", "fme");
    EXPECT_GF_ERROR(gf::missingEffectDict::readCandidates(twice),
                    AllOf(HasSubstr("fme at line 1:"), HasSubstr("'debulking' is listed twice")));
}


TEST(FindMissingEffectDict, ViewsWithOtherBinsAreAnErrorNamingTheirFiles)
{
    const fs::path dir = testDir("discrepancy");
    writeProfiles(dir / "SV1/profiles.dat", 8);
    writeProfiles(dir / "SV2/profiles.dat", 8, 3);   // a bin missing inside the profile
    const gf::CaseTree measured(dir);
    const gf::Dictionary dict = gf::Dictionary::parse(
        "views (\"SV1/profiles.dat\"\n       \"SV2/profiles.dat\");\n", "fme");
    EXPECT_GF_ERROR(gf::missingEffectDict::measuredViews(dict, measured),
                    AllOf(HasSubstr("fme at line 1:"), HasSubstr("views: profiles of different views have different bins"),
                          HasSubstr("SV1/profiles.dat, "), HasSubstr("SV2/profiles.dat)")));

    // a view that stops a bin early (a table ends at its last bin with data) is kept
    writeProfiles(dir / "SV2/profiles.dat", 7);
    EXPECT_EQ(gf::missingEffectDict::measuredViews(dict, measured).size(), 2u);
}
