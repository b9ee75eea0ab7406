/*---------------------------------------------------------------------------*\
Description
    Unit tests of src/caseDict: the OpenFOAM-syntax dictionary reader (every
    syntax element), units at the dictionary boundary, every error with its
    message text (file and line included), and source-preserving edits.

    Files on disk (for #include) are written under GF_TEST_TMP/caseDict/<test>.

Usage
    build-tests/tests/test_caseDict [--gtest_filter=Dictionary*]
\*---------------------------------------------------------------------------*/
#include "caseDict/Dictionary.hpp"
#include "caseDict/Error.hpp"
#include "caseDict/Units.hpp"

#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace gf::test;

namespace
{

constexpr double pi = 3.14159265358979323846;

gf::Dictionary parse(const std::string& text, const std::string& file = "system/pivDict")
{
    return gf::Dictionary::parse(text, file);
}

fs::path testDir()
{
    return gf::test::testDir("caseDict");
}

const std::string foamHeader =
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  =========                 |\n"
    "  \\\\      /  F ield         | granularFoam\n"
    "\\*---------------------------------------------------------------------------*/\n"
    "FoamFile\n"
    "{\n"
    "    version     2.0;\n"
    "    format      ascii;\n"
    "    class       dictionary;\n"
    "    object      pivDict;\n"
    "}\n"
    "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n";
// the header above is 12 lines: the first entry after it is on line 13

} // namespace


// * * * * * * * * * * * * * * * * Syntax * * * * * * * * * * * * * * * * * //

TEST(DictionarySyntax, FoamFileHeaderIsSkippedAndLinesCount)
{
    const gf::Dictionary d = parse(foamHeader + "overlap 0.5;\n", "pivDict");
    ASSERT_EQ(d.keywords(), std::vector<std::string>{"overlap"});
    EXPECT_FALSE(d.found("FoamFile"));
    EXPECT_EQ(d.findEntry("overlap")->line, 13);
    EXPECT_EQ(d.name(), "pivDict");
}

TEST(DictionarySyntax, KeyValueEntriesInFileOrder)
{
    const gf::Dictionary d = parse("b 1;\na 2;\n  c   word ;\n");
    EXPECT_EQ(d.keywords(), (std::vector<std::string>{"b", "a", "c"}));
    EXPECT_EQ(d.lookup<int>("b"), 1);
    EXPECT_EQ(d.lookup<int>("a"), 2);
    EXPECT_EQ(d.lookup<std::string>("c"), "word");
    EXPECT_EQ(d.findEntry("c")->line, 3);
    EXPECT_EQ(d.findEntry("c")->file, "system/pivDict");
}

TEST(DictionarySyntax, NestedSubDictionaries)
{
    const gf::Dictionary d = parse
    (
        "validation\n"
        "{\n"
        "    normalisedMedian { threshold 2; epsilon 0.1; }\n"
        "    enabled yes;\n"
        "}\n"
    );
    ASSERT_TRUE(d.isDict("validation"));
    const gf::Dictionary& v = d.subDict("validation");
    EXPECT_EQ(v.path(), "pivDict/validation");
    const gf::Dictionary& nm = v.subDict("normalisedMedian");
    EXPECT_EQ(nm.path(), "pivDict/validation/normalisedMedian");
    EXPECT_DOUBLE_EQ(nm.lookup<double>("threshold"), 2.0);
    EXPECT_DOUBLE_EQ(nm.lookup<double>("epsilon"), 0.1);
    EXPECT_TRUE(v.lookup<bool>("enabled"));
    ASSERT_NE(d.findPath("validation/normalisedMedian/epsilon"), nullptr);
    EXPECT_EQ(d.findPath("validation/normalisedMedian/epsilon")->line, 3);
    EXPECT_EQ(d.findPath("validation/nope"), nullptr);
    EXPECT_EQ(d.findPath("validation/enabled/x"), nullptr);
}

TEST(DictionarySyntax, Lists)
{
    const gf::Dictionary d = parse
    (
        "sizes (64 32 16 8);\n"
        "fractions (0.1 0.25 -1e-3 .5);\n"
        "names (hertz hooke \"two words\");\n"
        "empty ();\n"
        "nested ((1 2) (3 4));\n"
        "multiLine\n(\n    1\n    2\n);\n"
    );
    EXPECT_EQ(d.lookup<std::vector<int>>("sizes"), (std::vector<int>{64, 32, 16, 8}));
    const auto f = d.lookup<std::vector<double>>("fractions");
    ASSERT_EQ(f.size(), 4u);
    EXPECT_DOUBLE_EQ(f[0], 0.1);
    EXPECT_DOUBLE_EQ(f[1], 0.25);
    EXPECT_DOUBLE_EQ(f[2], -1e-3);
    EXPECT_DOUBLE_EQ(f[3], 0.5);
    EXPECT_EQ(d.lookup<std::vector<std::string>>("names"),
              (std::vector<std::string>{"hertz", "hooke", "two words"}));
    EXPECT_TRUE(d.lookup<std::vector<double>>("empty").empty());
    EXPECT_EQ(d.lookup<std::vector<int>>("multiLine"), (std::vector<int>{1, 2}));
    EXPECT_GF_ERROR(d.lookup<std::vector<double>>("nested"),
                    Eq("file: system/pivDict at line 5: keyword 'nested' expects a flat list"
                       " of numbers, found '((1 2) (3 4))'"));
    EXPECT_GF_ERROR(d.lookup<std::vector<int>>("fractions"),
                    HasSubstr("keyword 'fractions' expects a list of integers"));
    EXPECT_GF_ERROR(d.lookup<std::vector<double>>("names"),
                    HasSubstr("at line 3: keyword 'names' expects a number"));
}

TEST(DictionarySyntax, LineAndBlockComments)
{
    const gf::Dictionary d = parse
    (
        "// a line comment; with { braces\n"
        "a 1; // trailing\n"
        "/* block\n"
        "   over lines; b 7;\n"
        "*/\n"
        "b /* inside */ 2;\n"
        "c (1 /* in a list */ 2);\n"
        "path a/b;\n"
        "d 4;\n"
    );
    EXPECT_EQ(d.keywords(), (std::vector<std::string>{"a", "b", "c", "path", "d"}));
    EXPECT_EQ(d.lookup<int>("b"), 2);
    EXPECT_EQ(d.lookup<std::vector<int>>("c"), (std::vector<int>{1, 2}));
    EXPECT_EQ(d.lookup<std::string>("path"), "a/b");
    EXPECT_EQ(d.findEntry("b")->line, 6);   // lines inside the block comment are counted
    EXPECT_EQ(d.findEntry("d")->line, 9);
}

TEST(DictionarySyntax, QuotedStringsWithEscapes)
{
    const gf::Dictionary d = parse
    (
        "title \"side view; SV1 { x }\";\n"
        "quote \"say \\\"cheese\\\"\";\n"
        "backslash \"a\\\\b\";\n"
        "empty \"\";\n"
    );
    EXPECT_EQ(d.lookup<std::string>("title"), "side view; SV1 { x }");
    EXPECT_EQ(d.lookup<std::string>("quote"), "say \"cheese\"");
    EXPECT_EQ(d.lookup<std::string>("backslash"), "a\\b");
    EXPECT_EQ(d.lookup<std::string>("empty"), "");
}

TEST(DictionarySyntax, IntegersVersusFloats)
{
    const gf::Dictionary d = parse
    (
        "i 42;\nneg -7;\nplus +3;\nf 4.0;\ne 1e3;\nE 2E-2;\nbig 3000000000;\n"
    );
    EXPECT_EQ(d.findEntry("i")->tokens.at(0).kind, gf::Token::Kind::number);
    EXPECT_TRUE(d.findEntry("i")->tokens.at(0).integer);
    EXPECT_FALSE(d.findEntry("f")->tokens.at(0).integer);
    EXPECT_FALSE(d.findEntry("e")->tokens.at(0).integer);
    EXPECT_EQ(d.lookup<int>("i"), 42);
    EXPECT_EQ(d.lookup<int>("neg"), -7);
    EXPECT_EQ(d.lookup<int>("plus"), 3);
    EXPECT_DOUBLE_EQ(d.lookup<double>("i"), 42.0);     // an integer is a valid float
    EXPECT_DOUBLE_EQ(d.lookup<double>("e"), 1000.0);
    EXPECT_DOUBLE_EQ(d.lookup<double>("E"), 0.02);
    EXPECT_FLOAT_EQ(d.lookup<float>("f"), 4.0f);
    EXPECT_EQ(d.lookup<long>("big"), 3000000000L);
    EXPECT_GF_ERROR(d.lookup<int>("f"),
                    Eq("file: system/pivDict at line 4: keyword 'f' expects an integer, found '4.0'"));
    EXPECT_GF_ERROR(d.lookup<int>("e"), HasSubstr("keyword 'e' expects an integer, found '1e3'"));
    EXPECT_GF_ERROR(d.lookup<int>("big"), HasSubstr("at line 7: keyword 'big' expects an integer in the range of int"));
}

// LIBRARY BUG (kept failing on purpose, see the report): a number out of the range of
// double or long escapes as std::out_of_range ("stod", "stol") instead of a gf::Error
// naming the file and line; the executable then prints "error: stod".
TEST(DictionarySyntax, OutOfRangeNumbersAreErrorsWithFileAndLine)
{
    const gf::Dictionary d = parse("a 1;\nhuge 1e400;\ntiny 1e-400;\nbig 99999999999999999999;\n");
    const auto message = [&](const std::function<void()>& f)
    {
        try { f(); }
        catch (const gf::Error& e) { return std::string(e.what()); }
        catch (const std::exception& e) { return "not a gf::Error: " + std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_TEXT(message([&] { d.lookup<double>("huge"); }), HasSubstr("file: system/pivDict at line 2: keyword 'huge'"));
    EXPECT_TEXT(message([&] { d.lookup<long>("big"); }), HasSubstr("file: system/pivDict at line 4: keyword 'big'"));
    // 1e-400 underflows: an error or 0 are both acceptable, an escaping std::out_of_range is not
    const std::string tiny = message([&] { EXPECT_EQ(d.lookup<double>("tiny"), 0.0); });
    EXPECT_TRUE(tiny == "no error" || tiny.rfind("file: system/pivDict at line 3: ", 0) == 0) << tiny;
}

TEST(DictionarySyntax, Booleans)
{
    const gf::Dictionary d = parse
    (
        "a yes; b no; c on; d off; e true; f false; g maybe; h 1;\n"
    );
    EXPECT_TRUE(d.lookup<bool>("a"));
    EXPECT_FALSE(d.lookup<bool>("b"));
    EXPECT_TRUE(d.lookup<bool>("c"));
    EXPECT_FALSE(d.lookup<bool>("d"));
    EXPECT_TRUE(d.lookup<bool>("e"));
    EXPECT_FALSE(d.lookup<bool>("f"));
    EXPECT_GF_ERROR(d.lookup<bool>("g"),
                    Eq("file: system/pivDict at line 1: keyword 'g' expects a switch"
                       " (yes/no, on/off, true/false), found 'maybe'"));
    EXPECT_GF_ERROR(d.lookup<bool>("h"), HasSubstr("keyword 'h' expects a switch"));
    EXPECT_TRUE(d.lookupOrDefault<bool>("absent", true));
    EXPECT_FALSE(d.lookupOrDefault<bool>("absent", false));
}

TEST(DictionarySyntax, LaterEntriesOverride)
{
    const gf::Dictionary d = parse("a 1;\nb 2;\na 3;\n");
    EXPECT_EQ(d.lookup<int>("a"), 3);
    EXPECT_EQ(d.findEntry("a")->line, 3);
    EXPECT_EQ(d.keywords().size(), 2u);   // overridden, not duplicated
}

// LIBRARY BUG / deviation from OpenFOAM (kept failing on purpose, see the report):
// OpenFOAM's default input mode merges a repeated sub-dictionary into the earlier one; here the later one
// replaces it, so `#include "defaults"` followed by a partial block loses the defaults.
TEST(DictionarySyntax, RepeatedSubDictionaryMergesAsInOpenFOAM)
{
    const gf::Dictionary d = parse("passes { windowSize 64; overlap 0.5; }\npasses { windowSize 32; }\n");
    EXPECT_EQ(d.subDict("passes").lookup<int>("windowSize"), 32);
    EXPECT_TRUE(d.subDict("passes").found("overlap"));
}

TEST(DictionarySyntax, EmptyStatementsAndInputModeAreAccepted)
{
    const gf::Dictionary d = parse(";;\n#inputMode merge\na 1;;\n");
    EXPECT_EQ(d.keywords(), std::vector<std::string>{"a"});
}


// * * * * * * * * * * * * * * * * Includes * * * * * * * * * * * * * * * * //

TEST(DictionaryInclude, RelativeToTheIncludingFile)
{
    const fs::path dir = testDir();
    writeFile(dir / "system" / "pivDict",
              "#include \"common/defaults\"\n"
              "passes\n{\n    #include \"common/passDefaults\"\n    windowSize 32;\n}\n"
              "overlap 0.75;\n");
    writeFile(dir / "system" / "common" / "defaults",
              "overlap 0.5;\nsubpixel gauss2x3;\n#include \"more\"\n");
    writeFile(dir / "system" / "common" / "more", "fromMore 7;\n");
    writeFile(dir / "system" / "common" / "passDefaults", "windowSize 64;\ncount 4;\n");

    const gf::Dictionary d = gf::Dictionary::read((dir / "system" / "pivDict").string());
    EXPECT_DOUBLE_EQ(d.lookup<double>("overlap"), 0.75);        // the later entry wins
    EXPECT_EQ(d.lookup<std::string>("subpixel"), "gauss2x3");
    EXPECT_EQ(d.lookup<int>("fromMore"), 7);                     // relative to common/defaults
    EXPECT_EQ(d.subDict("passes").lookup<int>("windowSize"), 32);
    EXPECT_EQ(d.subDict("passes").lookup<int>("count"), 4);
    EXPECT_EQ(d.findEntry("subpixel")->file, (dir / "system" / "common" / "defaults").string());
    EXPECT_EQ(d.findEntry("subpixel")->line, 2);
    EXPECT_EQ(d.findEntry("fromMore")->file, (dir / "system" / "common" / "more").string());
}

TEST(DictionaryInclude, IncludeIfPresent)
{
    const fs::path dir = testDir();
    writeFile(dir / "main", "#includeIfPresent \"absent\"\n#includeIfPresent \"present\"\na 1;\n");
    writeFile(dir / "present", "b 2;\n");
    const gf::Dictionary d = gf::Dictionary::read((dir / "main").string());
    EXPECT_EQ(d.lookup<int>("a"), 1);
    EXPECT_EQ(d.lookup<int>("b"), 2);
}

TEST(DictionaryInclude, MissingIncludeNamesFileAndLine)
{
    const fs::path dir = testDir();
    const std::string main = (dir / "main").string();
    writeFile(main, "a 1;\n#include \"absent\"\n");
    EXPECT_GF_ERROR(gf::Dictionary::read(main),
                    Eq("file: " + main + " at line 2: #include file 'absent' does not exist"));
    EXPECT_GF_ERROR(parse("#include absent\n"),
                    Eq("file: system/pivDict at line 1: #include needs a quoted file name"));
}

TEST(DictionaryInclude, CyclicIncludeNamesFileAndLine)
{
    const fs::path dir = testDir();
    const std::string a = (dir / "a").string();
    const std::string b = (dir / "b").string();
    writeFile(a, "x 1;\n#include \"b\"\n");
    writeFile(b, "y 2;\n\n#include \"a\"\n");
    EXPECT_GF_ERROR(gf::Dictionary::read(a), Eq("file: " + b + " at line 3: cyclic #include of 'a'"));

    const std::string self = (dir / "self").string();
    writeFile(self, "#include \"self\"\n");
    EXPECT_GF_ERROR(gf::Dictionary::read(self), Eq("file: " + self + " at line 1: cyclic #include of 'self'"));
}

TEST(DictionaryInclude, DiamondIncludeIsNotACycle)
{
    const fs::path dir = testDir();
    writeFile(dir / "main", "#include \"left\"\n#include \"right\"\n");
    writeFile(dir / "left", "#include \"shared\"\nleft 1;\n");
    writeFile(dir / "right", "#include \"shared\"\nright 2;\n");
    writeFile(dir / "shared", "shared 3;\n");
    const gf::Dictionary d = gf::Dictionary::read((dir / "main").string());
    EXPECT_EQ(d.lookup<int>("shared") + d.lookup<int>("left") + d.lookup<int>("right"), 6);
}

TEST(DictionaryInclude, SyntaxErrorInIncludedFileNamesThatFile)
{
    const fs::path dir = testDir();
    const std::string inc = (dir / "inc").string();
    writeFile(dir / "main", "a 1;\n#include \"inc\"\n");
    writeFile(inc, "b 2;\nc 3\n");
    EXPECT_GF_ERROR(gf::Dictionary::read((dir / "main").string()),
                    Eq("file: " + inc + " at line 2: keyword 'c' has no terminating ';'"));
}

TEST(DictionaryInclude, UnknownDirective)
{
    EXPECT_GF_ERROR(parse("a 1;\n#includeEtc \"x\"\n"),
                    Eq("file: system/pivDict at line 2: unknown directive '#includeEtc'"
                       " (known: #include, #includeIfPresent)"));
}

// LIBRARY BUG (kept failing on purpose, see the report): reading a folder instead of a
// file gives an empty dictionary, so the user is told later that every keyword is undefined.
TEST(DictionaryRead, FolderIsNotADictionary)
{
    const fs::path dir = testDir();
    EXPECT_GF_ERROR(gf::Dictionary::read(dir.string()), HasSubstr("file: " + dir.string() + ": "));
}

TEST(DictionaryRead, MissingFile)
{
    const fs::path dir = testDir();
    const std::string path = (dir / "absent").string();
    EXPECT_GF_ERROR(gf::Dictionary::read(path), Eq("file: " + path + ": file does not exist"));
}


// * * * * * * * * * * * * * * * Substitution * * * * * * * * * * * * * * * //

TEST(DictionaryVariables, ScopedToParents)
{
    const gf::Dictionary d = parse
    (
        "size 64;\n"
        "overlap 0.5;\n"
        "passes\n"
        "{\n"
        "    overlap 0.25;\n"
        "    first { windowSize $size; overlap $overlap; }\n"
        "    braced ${size};\n"
        "}\n"
        "top $overlap;\n"
    );
    const gf::Dictionary& first = d.subDict("passes").subDict("first");
    EXPECT_EQ(first.lookup<int>("windowSize"), 64);               // from the top
    EXPECT_DOUBLE_EQ(first.lookup<double>("overlap"), 0.25);      // the nearest parent wins
    EXPECT_EQ(d.subDict("passes").lookup<int>("braced"), 64);
    EXPECT_DOUBLE_EQ(d.lookup<double>("top"), 0.5);
}

TEST(DictionaryVariables, SlashPathsRelativeAndFromTheTop)
{
    const gf::Dictionary d = parse
    (
        "material { density 2650 [kg/m^3]; psd { d43 8.754e-4 [m]; } }\n"
        "rho $material/density;\n"
        "d $material/psd/d43;\n"
        "camera\n"
        "{\n"
        "    material { density 1; }\n"
        "    local $material/density;\n"
        "    fromTop $/material/density;\n"
        "    up $../rho;\n"
        "}\n"
        "list ($rho 1);\n"
    );
    EXPECT_DOUBLE_EQ(d.lookup<double>("rho", "kg/m^3"), 2650.0);
    EXPECT_DOUBLE_EQ(d.lookup<double>("d", "m"), 8.754e-4);
    const gf::Dictionary& camera = d.subDict("camera");
    EXPECT_DOUBLE_EQ(camera.lookup<double>("local"), 1.0);
    EXPECT_DOUBLE_EQ(camera.lookup<double>("fromTop", "kg/m^3"), 2650.0);
    EXPECT_DOUBLE_EQ(camera.lookup<double>("up", "g/cm^3"), 2.65);
    EXPECT_EQ(d.findEntry("list")->valueText(), "(2650 [kg/m^3] 1)");
}

TEST(DictionaryVariables, KeyDollarDictCopiesADictionary)
{
    const gf::Dictionary d = parse
    (
        "defaults { windowSize 64; overlap 0.5; }\n"
        "pass1 $defaults;\n"
        "pass2 { $defaults; windowSize 32; }\n"
    );
    ASSERT_TRUE(d.isDict("pass1"));
    const gf::Dictionary& p1 = d.subDict("pass1");
    EXPECT_EQ(p1.name(), "pass1");
    EXPECT_EQ(p1.path(), "pivDict/pass1");
    EXPECT_EQ(p1.lookup<int>("windowSize"), 64);
    EXPECT_DOUBLE_EQ(p1.lookup<double>("overlap"), 0.5);

    const gf::Dictionary& p2 = d.subDict("pass2");   // $defaults; merges, later entries override
    EXPECT_EQ(p2.keywords(), (std::vector<std::string>{"windowSize", "overlap"}));
    EXPECT_EQ(p2.lookup<int>("windowSize"), 32);
    EXPECT_DOUBLE_EQ(p2.lookup<double>("overlap"), 0.5);
}

TEST(DictionaryVariables, MergedSubDictionariesAreDeepCopies)
{
    const gf::Dictionary d = parse
    (
        "defaults { validation { threshold 2; } }\n"
        "pass { $defaults; }\n"
    );
    const gf::Dictionary& v = d.subDict("pass").subDict("validation");
    EXPECT_EQ(v.path(), "pivDict/pass/validation");
    EXPECT_EQ(v.lookup<int>("threshold"), 2);
}

TEST(DictionaryVariables, Errors)
{
    EXPECT_GF_ERROR(parse("a 1;\nb $nope;\n"),
                    Eq("file: system/pivDict at line 2: variable '$nope' is undefined"));
    EXPECT_GF_ERROR(parse("a { x 1; }\nb $a/y;\n"),
                    Eq("file: system/pivDict at line 2: variable '$a/y' is undefined"));
    EXPECT_GF_ERROR(parse("a { x 1; }\nb (1 $a);\n"),
                    Eq("file: system/pivDict at line 2: variable '$a' is a dictionary and cannot"
                       " be used inside a value"));
    EXPECT_GF_ERROR(parse("a 1;\nsub\n{\n    $a;\n}\n"),
                    Eq("file: system/pivDict at line 4: '$a' stands alone but is not a dictionary"));
    EXPECT_GF_ERROR(parse("b $../a;\n"),
                    Eq("file: system/pivDict at line 1: variable '$../a' goes above the top dictionary"));
    // a variable is visible only after it is defined, as in OpenFOAM
    EXPECT_GF_ERROR(parse("b $a;\na 1;\n"), HasSubstr("at line 1: variable '$a' is undefined"));
}


// * * * * * * * * * * * * * * * * * Units * * * * * * * * * * * * * * * * * //

TEST(Units, ParseScalesAndDimensions)
{
    EXPECT_DOUBLE_EQ(gf::Unit::parse("mm").toSI, 1e-3);
    EXPECT_DOUBLE_EQ(gf::Unit::parse("kg/m^3").toSI, 1.0);
    EXPECT_DOUBLE_EQ(gf::Unit::parse("g/cm^3").toSI, 1e3);
    EXPECT_DOUBLE_EQ(gf::Unit::parse("deg").toSI, pi/180.0);
    EXPECT_EQ(gf::Unit::parse("kg/m^3").dimension.str(), "kg m^-3");
    EXPECT_EQ(gf::Unit::parse("kg m^-3").dimension, gf::Unit::parse("kg/m^3").dimension);
    EXPECT_EQ(gf::Unit::parse("m/s^2").dimension.str(), "m s^-2");
    EXPECT_EQ(gf::Unit::parse("m/s/s").dimension, gf::Unit::parse("m/s^2").dimension);
    EXPECT_EQ(gf::Unit::parse("Hz").dimension, gf::Unit::parse("1/s").dimension);
    EXPECT_EQ(gf::Unit::parse("N").dimension, gf::Unit::parse("kg*m/s^2").dimension);
    EXPECT_EQ(gf::Unit::parse("px/frame").dimension.str(), "px frame^-1");
    EXPECT_EQ(gf::Unit::parse("d43").d43Power, 1);
    EXPECT_EQ(gf::Unit::parse("d43").dimension, gf::Unit::parse("m").dimension);
    EXPECT_TRUE(gf::Unit::parse("").dimension.dimensionless());
    EXPECT_EQ(gf::Dimension().str(), "dimensionless");
    EXPECT_DOUBLE_EQ(gf::Unit::parse("\xC2\xB5m").toSI, 1e-6);
    EXPECT_DOUBLE_EQ(gf::Unit::parse("mm").factorTo(gf::Unit::parse("um")), 1000.0);
    EXPECT_DOUBLE_EQ(gf::Unit::parse("mm").factorTo(gf::Unit::parse("d43"), 0.5e-3), 2.0);
}

TEST(Units, ParseErrors)
{
    EXPECT_GF_ERROR(gf::Unit::parse("furlong"),
                    AllOf(HasSubstr("unit [furlong]: unknown unit 'furlong' (known units: "),
                          HasSubstr(" mm "), HasSubstr(" d43 ")));
    EXPECT_GF_ERROR(gf::Unit::parse("furlong"),
                    ContainsRegex("^unit \\[furlong\\]: unknown unit 'furlong' \\(known units: [^)]*\\bd43\\b"));
    EXPECT_GF_ERROR(gf::Unit::parse("m/"), HasSubstr("unit [m/]: ends with '/'"));
    EXPECT_GF_ERROR(gf::Unit::parse("m^x"), HasSubstr("unit [m^x]: '^' must be followed by an integer power"));
    EXPECT_GF_ERROR(gf::Unit::parse("m//s"), HasSubstr("two '/' in a row"));
    EXPECT_GF_ERROR(gf::Unit::parse("s").factorTo(gf::Unit::parse("m")),
                    Eq("[s] (s) cannot be converted to [m] (m)"));
}

TEST(Units, LookupConvertsToSI)
{
    const gf::Dictionary d = parse
    (
        "pixelSize 0.04 [mm];\n"
        "slope 38 [deg];\n"
        "frameRate 1800 [Hz];\n"
        "density 2500 [kg/m^3];\n"
        "threshold 0.025 [px/frame];\n"
        "gravity 9.81 [m/s^2];\n"
        "stiffness 5 [MPa];\n"
        "spacedUnit 3 [kg / m^3];\n"
        "ratio 0.5 [1];\n"
    );
    EXPECT_NEAR(d.lookup<double>("pixelSize", "m"), 4e-5, 1e-18);
    EXPECT_NEAR(d.lookup<double>("slope", "rad"), 38.0*pi/180.0, 1e-14);
    EXPECT_NEAR(d.lookup<double>("slope", "rad"), 0.6632251157578453, 1e-14);
    EXPECT_DOUBLE_EQ(d.lookup<double>("frameRate", "Hz"), 1800.0);
    EXPECT_DOUBLE_EQ(d.lookup<double>("frameRate", "1/s"), 1800.0);
    EXPECT_DOUBLE_EQ(d.lookup<double>("density", "kg/m^3"), 2500.0);
    EXPECT_DOUBLE_EQ(d.lookup<double>("threshold", "px/frame"), 0.025);
    EXPECT_DOUBLE_EQ(d.lookup<double>("gravity", "m/s^2"), 9.81);
    EXPECT_DOUBLE_EQ(d.lookup<double>("stiffness", "Pa"), 5e6);
    EXPECT_DOUBLE_EQ(d.lookup<double>("spacedUnit", "kg/m^3"), 3.0);
    EXPECT_DOUBLE_EQ(d.lookup<double>("ratio"), 0.5);
    EXPECT_FLOAT_EQ(d.lookup<float>("pixelSize", "m"), 4e-5f);
}

TEST(Units, LookupInNonSIUnits)
{
    const gf::Dictionary d = parse
    (
        "pixelSize 0.04 [mm];\nsi 4e-5 [m];\nslope 0.5 [rad];\nrate 1800 [Hz];\ndensity 2500 [kg/m^3];\n"
    );
    EXPECT_DOUBLE_EQ(d.lookup<double>("pixelSize", "mm"), 0.04);
    EXPECT_NEAR(d.lookup<double>("si", "mm"), 0.04, 1e-15);
    EXPECT_NEAR(d.lookup<double>("si", "um"), 40.0, 1e-12);
    EXPECT_NEAR(d.lookup<double>("slope", "deg"), 28.64788975654116, 1e-12);
    EXPECT_DOUBLE_EQ(d.lookup<double>("rate", "kHz"), 1.8);
    EXPECT_DOUBLE_EQ(d.lookup<double>("density", "g/cm^3"), 2.5);
    EXPECT_DOUBLE_EQ(d.lookupOrDefault<double>("pixelSize", "mm", 9.0), 0.04);
    EXPECT_DOUBLE_EQ(d.lookupOrDefault<double>("absent", "mm", 9.0), 9.0);
}

TEST(Units, D43ResolvedOnlyOnceTheMaterialIsKnown)
{
    gf::Dictionary d = parse
    (
        "postProcess\n"
        "{\n"
        "    binHeight 2 [d43];\n"
        "    windows (4 2 1) [d43];\n"
        "    depth 0.5 [mm];\n"
        "}\n"
    );
    const gf::Dictionary& pp = d.subDict("postProcess");
    EXPECT_DOUBLE_EQ(d.d43(), 0.0);
    EXPECT_GF_ERROR(pp.lookup<double>("binHeight", "m"),
                    Eq("file: system/pivDict at line 3: keyword 'binHeight': a value in [d43] needs"
                       " the particle size d43, which is not known here (give the value in [m] or"
                       " [mm] instead)"));
    EXPECT_GF_ERROR(pp.lookup<std::vector<double>>("windows", "m"),
                    HasSubstr("at line 4: keyword 'windows': a value in [d43] needs the particle size d43"));
    // d43 to d43 needs no particle size
    EXPECT_DOUBLE_EQ(pp.lookup<double>("binHeight", "d43"), 2.0);

    d.setD43(8.754e-4);
    EXPECT_DOUBLE_EQ(pp.d43(), 8.754e-4);   // shared by the whole tree
    EXPECT_NEAR(pp.lookup<double>("binHeight", "m"), 1.7508e-3, 1e-15);
    EXPECT_NEAR(pp.lookup<double>("binHeight", "mm"), 1.7508, 1e-12);
    const auto windows = pp.lookup<std::vector<double>>("windows", "m");
    ASSERT_EQ(windows.size(), 3u);
    EXPECT_NEAR(windows[0], 4*8.754e-4, 1e-15);
    EXPECT_NEAR(windows[1], 2*8.754e-4, 1e-15);
    EXPECT_NEAR(windows[2], 8.754e-4, 1e-15);
    EXPECT_NEAR(pp.lookup<double>("depth", "d43"), 0.5e-3/8.754e-4, 1e-12);

    // setting it on a sub-dictionary sets it for the tree
    d.subDict("postProcess").setD43(1e-3);
    EXPECT_DOUBLE_EQ(d.d43(), 1e-3);
}

TEST(Units, AnAngleWithoutUnitsIsHintedInDegrees)
{
    // the code reads angles in radians; the hint said "38 [rad]" for `slope 38;`
    const gf::Dictionary d = parse("slope 38;\n");
    EXPECT_GF_ERROR(d.lookup<double>("slope", "rad"),
                    Eq("file: system/pivDict at line 1: keyword 'slope' needs units, e.g. 38 [deg]"));
    EXPECT_GF_ERROR(d.lookupQuantity("slope").in("rad"), HasSubstr("needs units, e.g. 38 [deg]"));
}


TEST(Units, ListWithUnits)
{
    const gf::Dictionary d = parse("origin (1.5 2) [mm];\nsizes (64 32) [px];\nplain (1 2);\n");
    const auto origin = d.lookup<std::vector<double>>("origin", "m");
    ASSERT_EQ(origin.size(), 2u);
    EXPECT_NEAR(origin[0], 1.5e-3, 1e-18);
    EXPECT_NEAR(origin[1], 2e-3, 1e-18);
    EXPECT_EQ(d.lookup<std::vector<double>>("sizes", "px"), (std::vector<double>{64, 32}));
    EXPECT_GF_ERROR(d.lookup<std::vector<double>>("plain", "m"),
                    Eq("file: system/pivDict at line 3: keyword 'plain' needs units, e.g. 1 [m]"));
    EXPECT_GF_ERROR(d.lookup<std::vector<double>>("origin", "s"),
                    HasSubstr("at line 1: keyword 'origin': [mm] (m) cannot be converted to [s] (s)"));
}

// LIBRARY BUG (kept failing on purpose, see the report): the header lists int and
// std::vector<int> among the types of lookup<T>(key, units), but `windowSize 32 [px]`
// cannot be read as an int in px, nor `(64 32 16) [px]` as a std::vector<int>.
TEST(Units, IntegerLookupWithUnits)
{
    const gf::Dictionary d = parse("windowSize 32 [px];\nplain 32;\n");
    int windowSize = 0;
    EXPECT_NO_THROW(windowSize = d.lookup<int>("windowSize", "px"));
    EXPECT_EQ(windowSize, 32);
    EXPECT_GF_ERROR(d.lookup<int>("plain", "px"), HasSubstr("at line 2: keyword 'plain'"));
    const gf::Dictionary sizes = parse("windowSizes (64 32 16) [px];\n");
    std::vector<int> windowSizes;
    EXPECT_NO_THROW(windowSizes = sizes.lookup<std::vector<int>>("windowSizes", "px"));
    EXPECT_EQ(windowSizes, (std::vector<int>{64, 32, 16}));
}

TEST(Units, Errors)
{
    const gf::Dictionary d = parse
    (
        "duration 0.04 [s];\n"
        "noUnit 0.04;\n"
        "badUnit 0.04 [furlong];\n"
        "withUnit 3 [mm];\n"
        "word gauss2x3;\n"
        "twoNumbers 1 2;\n"
        "sub { x 1; }\n"
    );
    // wrong unit: a time where a length is due
    EXPECT_GF_ERROR(d.lookup<double>("duration", "m"),
                    Eq("file: system/pivDict at line 1: keyword 'duration': [s] (s) cannot be"
                       " converted to [m] (m)"));
    // missing unit
    EXPECT_GF_ERROR(d.lookup<double>("noUnit", "m"),
                    Eq("file: system/pivDict at line 2: keyword 'noUnit' needs units, e.g. 0.04 [m]"));
    EXPECT_GF_ERROR(d.lookupOrDefault<double>("noUnit", "m", 1.0), HasSubstr("needs units"));
    // unknown unit
    EXPECT_GF_ERROR(d.lookup<double>("badUnit", "m"),
                    HasSubstr("file: system/pivDict at line 3: keyword 'badUnit': unit [furlong]:"
                              " unknown unit 'furlong' (known units: "));
    EXPECT_GF_ERROR(d.lookup<double>("badUnit"), HasSubstr("at line 3: keyword 'badUnit': unit [furlong]"));
    // a dimensioned value read as a plain number
    EXPECT_GF_ERROR(d.lookup<double>("withUnit"),
                    Eq("file: system/pivDict at line 4: keyword 'withUnit' takes a plain number"
                       " here, not one in [mm]"));
    // the unit asked for is itself unknown
    EXPECT_GF_ERROR(d.lookup<double>("withUnit", "parsec"), HasSubstr("unknown unit 'parsec'"));
    // a word where a number is due
    EXPECT_GF_ERROR(d.lookup<double>("word", "m"),
                    Eq("file: system/pivDict at line 5: keyword 'word' expects a number, found 'gauss2x3'"));
    EXPECT_GF_ERROR(d.lookup<double>("twoNumbers"),
                    Eq("file: system/pivDict at line 6: keyword 'twoNumbers' expects one number, found '1 2'"));
    EXPECT_GF_ERROR(d.lookup<double>("sub"),
                    Eq("file: system/pivDict at line 7: keyword 'sub' expects a number, found a dictionary"));
}

// issue 17: an unknown unit is reported at the entry's file and line with its keyword by every
// lookup that reads a unit, lists included (pivFoam said only "unit [furlong]: unknown unit")
TEST(Units, UnknownUnitIsLocatedByEveryLookup)
{
    const gf::Dictionary d = parse
    (
        "windowSizes (32 16) [furlong];\n"
        "sub\n{\n    size 4 [furlong];\n}\n"
        "sizes (64 32) [px];\n"
        "plain (1 2);\n"
    );
    const std::string at1 = "file: system/pivDict at line 1: keyword 'windowSizes': unit [furlong]:"
                            " unknown unit 'furlong' (known units: ";
    EXPECT_GF_ERROR(d.lookupUnit("windowSizes"), HasSubstr(at1));
    EXPECT_GF_ERROR(d.lookup<std::vector<double>>("windowSizes", "px"), HasSubstr(at1));
    EXPECT_GF_ERROR(d.lookup<std::vector<int>>("windowSizes", "px"), HasSubstr(at1));
    EXPECT_GF_ERROR(d.lookup<std::vector<double>>("windowSizes"), HasSubstr(at1));
    EXPECT_GF_ERROR(d.lookupOrDefault<std::vector<double>>("windowSizes", "m", {}), HasSubstr(at1));
    const gf::Dictionary& sub = d.subDict("sub");
    const std::string at4 = "file: system/pivDict at line 4: keyword 'size': unit [furlong]: unknown unit";
    EXPECT_GF_ERROR(sub.lookupUnit("size"), HasSubstr(at4));
    EXPECT_GF_ERROR(sub.lookup<int>("size", "px"), HasSubstr(at4));
    EXPECT_GF_ERROR(sub.lookupOrDefault<double>("size", "m", 1.0), HasSubstr(at4));
    EXPECT_GF_ERROR(sub.lookupQuantity("size"), HasSubstr(at4));
    try
    {
        sub.lookupUnit("size");
        ADD_FAILURE() << "no error";
    }
    catch (const gf::Error& e)
    {
        EXPECT_EQ(e.file(), "system/pivDict");
        EXPECT_EQ(e.line(), 4);
        EXPECT_EQ(e.keyword(), "size");
        EXPECT_EQ(e.dictPath(), "pivDict/sub");
    }
    // a known unit, and none
    const std::optional<gf::Unit> px = d.lookupUnit("sizes");
    ASSERT_TRUE(px.has_value());
    EXPECT_EQ(px->text, "px");
    EXPECT_TRUE(px->dimension == gf::Unit::parse("px").dimension);
    EXPECT_FALSE(d.lookupUnit("plain").has_value());
    EXPECT_GF_ERROR(d.lookupUnit("missing"), HasSubstr("keyword 'missing' is undefined"));
}

TEST(Units, LookupQuantity)
{
    const gf::Dictionary d = parse("pixelSize 0.04 [mm];\nplain 3;\nbad 1 2;\nword x;\n");
    const gf::Quantity q = d.lookupQuantity("pixelSize");
    EXPECT_DOUBLE_EQ(q.value, 0.04);
    EXPECT_TRUE(q.hasUnit);
    EXPECT_EQ(q.unit.text, "mm");
    EXPECT_EQ(q.line, 1);
    EXPECT_FALSE(q.inD43());
    EXPECT_NEAR(q.in("m"), 4e-5, 1e-18);
    EXPECT_GF_ERROR(q.in("s"), Eq("file: system/pivDict at line 1: keyword 'pixelSize': [mm] (m)"
                                  " cannot be converted to [s] (s)"));
    const gf::Quantity plain = d.lookupQuantity("plain");
    EXPECT_FALSE(plain.hasUnit);
    EXPECT_DOUBLE_EQ(plain.in(""), 3.0);
    EXPECT_GF_ERROR(plain.in("m"), HasSubstr("at line 2: keyword 'plain' needs units"));
    EXPECT_GF_ERROR(d.lookupQuantity("bad"),
                    Eq("file: system/pivDict at line 3: keyword 'bad' expects one number with optional"
                       " units such as 0.04 [mm], found '1 2'"));
    EXPECT_GF_ERROR(d.lookupQuantity("word"),
                    Eq("file: system/pivDict at line 4: keyword 'word' expects a number, found 'x'"));
    const gf::Quantity h = parse("h 2 [d43];").lookupQuantity("h");
    EXPECT_TRUE(h.inD43());
    EXPECT_NEAR(h.in("m", 1e-3), 2e-3, 1e-18);
    EXPECT_GF_ERROR(h.in("m"), HasSubstr("needs the particle size d43"));
}


// * * * * * * * * * * * * * * * Lookup errors * * * * * * * * * * * * * * * //

TEST(DictionaryErrors, UndefinedKeywordMessage)
{
    const gf::Dictionary d = parse
    (
        foamHeader
      + "overlap 0.5;\n"       // 13
        "passes {\n"           // 14
        "    windowSize 64;\n"
        "}\n",
        "cases/chuteFixed38/system/pivDict"
    );
    EXPECT_GF_ERROR(d.subDict("passes").lookup<std::vector<double>>("windowSizes"),
                    Eq("file: cases/chuteFixed38/system/pivDict at line 14: keyword 'windowSizes'"
                       " is undefined in dictionary 'pivDict/passes'"));
    EXPECT_GF_ERROR(d.lookup<int>("passCount"),
                    Eq("file: cases/chuteFixed38/system/pivDict at line 1: keyword 'passCount'"
                       " is undefined in dictionary 'pivDict'"));
    EXPECT_GF_ERROR(d.subDict("nothing"), HasSubstr("keyword 'nothing' is undefined in dictionary 'pivDict'"));

    // the error carries its parts too
    try
    {
        d.subDict("passes").lookup<int>("windowSizes");
        FAIL() << "no error";
    }
    catch (const gf::Error& e)
    {
        EXPECT_EQ(e.file(), "cases/chuteFixed38/system/pivDict");
        EXPECT_EQ(e.line(), 14);
        EXPECT_EQ(e.dictPath(), "pivDict/passes");
        EXPECT_EQ(e.keyword(), "windowSizes");
        EXPECT_EQ(e.message(), "keyword 'windowSizes' is undefined in dictionary 'pivDict/passes'");
    }
}

TEST(DictionaryErrors, NotASubDictionary)
{
    const gf::Dictionary d = parse("a 1;\npasses 3;\n");
    EXPECT_GF_ERROR(d.subDict("passes"),
                    Eq("file: system/pivDict at line 2: keyword 'passes' in dictionary 'pivDict' is"
                       " not a sub-dictionary (expected 'passes { ... }')"));
    const gf::Dictionary empty = d.subOrEmptyDict("absent");
    EXPECT_TRUE(empty.entries().empty());
    EXPECT_EQ(empty.path(), "pivDict/absent");
    EXPECT_EQ(d.subOrEmptyDict("absent").lookupOrDefault<int>("x", 5), 5);
}

TEST(DictionaryErrors, NumberWhereAWordIsDue)
{
    const gf::Dictionary d = parse("subpixel 3;\nlist (a 2);\n");
    EXPECT_GF_ERROR(d.lookup<std::string>("subpixel"),
                    Eq("file: system/pivDict at line 1: keyword 'subpixel' expects a word, found the number 3"));
    EXPECT_GF_ERROR(d.lookupChoice("subpixel", {"gauss2x3", "centroid"}),
                    HasSubstr("at line 1: keyword 'subpixel' expects a word, found the number 3"));
    EXPECT_GF_ERROR(d.lookup<std::vector<std::string>>("list"),
                    HasSubstr("at line 2: keyword 'list' expects a list of words"));
}

TEST(DictionaryErrors, NumberWhereAKeywordIsDue)
{
    EXPECT_GF_ERROR(parse("a 1;\n3 4;\n"),
                    Eq("file: system/pivDict at line 2: a number (3) where a keyword is due"));
    EXPECT_GF_ERROR(parse("a 1;\n(1 2);\n"),
                    Eq("file: system/pivDict at line 2: unexpected '(' where a keyword is due"));
}

TEST(DictionaryErrors, UnterminatedBrace)
{
    EXPECT_GF_ERROR(parse("a 1;\npasses\n{\n    windowSize 32;\n"),
                    Eq("file: system/pivDict at line 3: dictionary 'passes' opened at line 3 has no closing '}'"));
    EXPECT_GF_ERROR(parse("a 1;\n}\n"),
                    Eq("file: system/pivDict at line 2: unexpected '}' (no dictionary is open)"));
    EXPECT_GF_ERROR(parse("passes\n{\n    windowSize 32\n}\n"),
                    Eq("file: system/pivDict at line 3: keyword 'windowSize' is missing its ';' before '}'"));
}

TEST(DictionaryErrors, UnterminatedString)
{
    EXPECT_GF_ERROR(parse("a 1;\ntitle \"side view;\nb 2;\n"),
                    Eq("file: system/pivDict at line 2: unterminated string"));
    EXPECT_GF_ERROR(parse("title \"at the end"), Eq("file: system/pivDict at line 1: unterminated string"));
}

TEST(DictionaryErrors, UnterminatedComment)
{
    EXPECT_GF_ERROR(parse("a 1;\n\n/* never\nclosed;\n"),
                    Eq("file: system/pivDict at line 3: unterminated comment '/*'"));
}

TEST(DictionaryErrors, UnterminatedList)
{
    EXPECT_GF_ERROR(parse("a 1;\nsizes (64 32 16;\nb 2;\n"),
                    Eq("file: system/pivDict at line 2: list opened at line 2 in keyword 'sizes' is not closed"));
    EXPECT_GF_ERROR(parse("a 1 );\n"),
                    Eq("file: system/pivDict at line 1: unmatched ')' in the value of keyword 'a'"));
}

// LIBRARY BUG (kept failing on purpose, see the report): an unclosed '(' inside a
// sub-dictionary is reported as a missing ';' on the keyword instead of as an unclosed list.
TEST(DictionaryErrors, UnterminatedListInsideSubDictionary)
{
    EXPECT_GF_ERROR(parse("passes\n{\n    sizes (64 32 16;\n}\n"),
                    AllOf(HasSubstr("file: system/pivDict at line 3: "), HasSubstr("list"),
                          HasSubstr("not closed")));
}

TEST(DictionaryErrors, MissingSemicolonAtEnd)
{
    EXPECT_GF_ERROR(parse("a 1;\nb 2"), Eq("file: system/pivDict at line 2: keyword 'b' has no terminating ';'"));
    EXPECT_GF_ERROR(parse("a 1;\nb"),
                    Eq("file: system/pivDict at line 2: keyword 'b' has no value and no terminating ';'"));
}

TEST(DictionaryErrors, UnknownKeywordWarningWithSuggestion)
{
    const gf::Dictionary d = parse
    (
        "passes\n{\n    windowSize 64;\n    overlap 0.5;\n    colour red;\n}\n"
    );
    const std::vector<std::string> warnings =
        d.subDict("passes").unknownKeywords({"windowSizes", "overlap", "deformation"});
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0], "file: system/pivDict at line 3: unknown keyword 'windowSize' in dictionary"
                           " 'pivDict/passes' (did you mean 'windowSizes'?)");
    // nothing close: the known keywords are listed, sorted
    EXPECT_EQ(warnings[1], "file: system/pivDict at line 5: unknown keyword 'colour' in dictionary"
                           " 'pivDict/passes' (known: deformation, overlap, windowSizes)");
    EXPECT_TRUE(d.subDict("passes").unknownKeywords({"windowSize", "overlap", "colour"}).empty());
}

TEST(DictionaryErrors, KeywordErrorsOverSlashPathsNameTheLineAndTheNearestOrTheRightPlace)
{
    const gf::Dictionary d = parse
    (
        "windowSizes (64 32) [px];\n"
        "windowSize 64;\n"                                   // a typo
        "interpolation bicubic;\n"                           // valid only in deformation
        "deformation { images second; interpolaton spline; }\n"
        "fooBar 3;\n"
        "mask { anything 1; }\n"                             // not looked into: no path below mask
        "validation { normalisedMedian no; }\n"              // a value where a dictionary may be
    );
    const std::vector<std::string> known = {
        "windowSizes", "deformation/interpolation", "deformation/images", "mask",
        "validation/normalisedMedian/threshold"};
    const std::vector<gf::Error> errors = d.keywordErrors(known);
    ASSERT_EQ(errors.size(), 4u);
    EXPECT_EQ(std::string(errors[0].what()), "file: system/pivDict at line 2: unknown keyword 'windowSize'"
                                             " in dictionary 'pivDict' (did you mean 'windowSizes'?)");
    EXPECT_EQ(errors[0].keyword(), "windowSize");
    EXPECT_EQ(errors[0].line(), 2);
    EXPECT_EQ(std::string(errors[1].what()), "file: system/pivDict at line 3: unknown keyword 'interpolation'"
                                             " in dictionary 'pivDict' (did you mean 'deformation/interpolation'?)");
    EXPECT_EQ(std::string(errors[2].what()), "file: system/pivDict at line 4: unknown keyword 'interpolaton'"
                                             " in dictionary 'pivDict/deformation' (did you mean 'interpolation'?)");
    EXPECT_EQ(std::string(errors[3].what()), "file: system/pivDict at line 5: unknown keyword 'fooBar'"
                                             " in dictionary 'pivDict' (known: deformation, mask, validation,"
                                             " windowSizes)");
    EXPECT_GF_ERROR(d.checkKeywords(known), Eq(errors[0].what()));
    EXPECT_NO_THROW(d.checkKeywords({"windowSizes", "windowSize", "interpolation", "deformation", "fooBar",
                                     "mask", "validation"}));
    // the warnings are the same lines
    EXPECT_EQ(d.unknownKeywords(known).size(), 4u);
    EXPECT_EQ(d.unknownKeywords(known)[1], errors[1].what());
}

TEST(DictionaryErrors, KeywordErrorsWildcardStandsForAnyName)
{
    const gf::Dictionary d = parse
    (
        "size small;\n"
        "sizes\n{\n    small { length 10; width 10; }\n    paper { length 40; widht 10; }\n}\n"
    );
    const std::vector<std::string> known = {"size", "sizes/*/length", "sizes/*/width", "sizes/*/depth"};
    const std::vector<gf::Error> errors = d.keywordErrors(known);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_EQ(std::string(errors[0].what()), "file: system/pivDict at line 5: unknown keyword 'widht'"
                                             " in dictionary 'pivDict/sizes/paper' (did you mean 'width'?)");
    // "*" is not a name to suggest
    EXPECT_EQ(parse("sizes { a { x 1; } }\nsiz 1;\n").keywordErrors({"size", "sizes/*/length"}).size(), 2u);
}

TEST(DictionaryErrors, LookupChoiceListsValidNamesSorted)
{
    const gf::Dictionary d = parse("subpixel gaus2x3;\ncorrelator fft;\nother zzzzzzzzzz;\n");
    EXPECT_GF_ERROR(d.lookupChoice("subpixel", {"gauss2x3", "centroid", "parabolic"}),
                    Eq("file: system/pivDict at line 1: keyword 'subpixel' is 'gaus2x3' but must be one"
                       " of: centroid, gauss2x3, parabolic (did you mean 'gauss2x3'?)"));
    EXPECT_GF_ERROR(d.lookupChoice("other", {"hooke", "hertz"}),
                    Eq("file: system/pivDict at line 3: keyword 'other' is 'zzzzzzzzzz' but must be one"
                       " of: hertz, hooke"));
    EXPECT_EQ(d.lookupChoice("correlator", {"direct", "fft"}), "fft");
    EXPECT_EQ(d.lookupChoiceOrDefault("absent", {"a", "b"}, "b"), "b");
    EXPECT_GF_ERROR(d.lookupChoiceOrDefault("subpixel", {"b", "a"}, "a"), HasSubstr("must be one of: a, b"));
}

TEST(DictionaryErrors, ErrorLocationHelpers)
{
    EXPECT_STREQ(gf::Error("plain").what(), "plain");
    EXPECT_STREQ(gf::Error("whole file").at("f").what(), "file: f: whole file");
    EXPECT_STREQ(gf::Error("m").at("f", 12).what(), "file: f at line 12: m");
    EXPECT_STREQ(gf::Error::undefinedKeyword("f", 3, "a/b", "k").what(),
                 "file: f at line 3: keyword 'k' is undefined in dictionary 'a/b'");
    const gf::Dictionary d = parse("a 1;\nb 2;\n");
    EXPECT_STREQ(d.error("bad b", "b").what(), "file: system/pivDict at line 2: bad b");
    EXPECT_EQ(d.error("bad b", "b").keyword(), "b");
    EXPECT_STREQ(d.error("bad dict").what(), "file: system/pivDict at line 1: bad dict");
}


// * * * * * * * * * * * * * * * Write and edit * * * * * * * * * * * * * * //

TEST(DictionaryWrite, StrRoundTripsThroughParse)
{
    const gf::Dictionary d = parse
    (
        foamHeader
      + "overlap 0.5; // comment\n"
        "pixelSize 0.04 [mm];\n"
        "density 2500 [kg/m^3];\n"
        "title \"a \\\"quoted\\\" title\";\n"
        "sizes (64 32 16) [px];\n"
        "names (a b);\n"
        "enabled yes;\n"
        "passes\n{\n    first { windowSize 64; }\n    count 4;\n}\n"
        "aVeryLongKeywordIndeed 1e-5;\n"
    );
    const std::string text = d.str();
    const gf::Dictionary again = parse(text);
    EXPECT_EQ(again.str(), text);
    EXPECT_EQ(again.keywords(), d.keywords());
    EXPECT_DOUBLE_EQ(again.lookup<double>("pixelSize", "m"), 4e-5);
    EXPECT_EQ(again.lookup<std::string>("title"), "a \"quoted\" title");
    EXPECT_EQ(again.lookup<std::vector<double>>("sizes", "px"), (std::vector<double>{64, 32, 16}));
    EXPECT_EQ(again.subDict("passes").subDict("first").lookup<int>("windowSize"), 64);
    EXPECT_DOUBLE_EQ(again.lookup<double>("aVeryLongKeywordIndeed"), 1e-5);
    EXPECT_TEXT(text, HasSubstr("pixelSize       0.04 [mm];\n"));
    EXPECT_TEXT(text, HasSubstr("passes\n{\n    first\n    {\n        windowSize      64;\n    }\n"));

    const std::string withHeader = d.str(true, "pivDict");
    EXPECT_TEXT(withHeader, HasSubstr("FoamFile\n{\n"));
    EXPECT_TEXT(withHeader, HasSubstr("    object      pivDict;\n"));
    EXPECT_EQ(parse(withHeader).str(), text);
}

TEST(DictionaryWrite, InMemorySetAddRemove)
{
    gf::Dictionary d = parse("a 1;\nb 2;\n");
    d.set("a", "0.04 [mm]");
    EXPECT_DOUBLE_EQ(d.lookup<double>("a", "mm"), 0.04);
    EXPECT_EQ(d.findEntry("a")->line, 1);        // keeps its place and location
    d.set("c", "(1 2 3)");
    EXPECT_EQ(d.keywords(), (std::vector<std::string>{"a", "b", "c"}));
    d.set("sub", "{ x 5; }");
    EXPECT_EQ(d.subDict("sub").lookup<int>("x"), 5);
    EXPECT_EQ(d.subDict("sub").path(), "pivDict/sub");
    gf::Dictionary& added = d.addSubDict("passes");
    added.set("windowSize", "32");
    EXPECT_EQ(d.subDict("passes").lookup<int>("windowSize"), 32);
    EXPECT_EQ(&d.addSubDict("passes"), &d.subDict("passes"));   // existing one returned
    EXPECT_TRUE(d.remove("b"));
    EXPECT_FALSE(d.remove("b"));
    EXPECT_FALSE(d.found("b"));
    EXPECT_EQ(parse(d.str()).subDict("passes").lookup<int>("windowSize"), 32);
}

TEST(DictionaryWrite, CopiesAreDeepAndReparented)
{
    gf::Dictionary copy;
    {
        const gf::Dictionary original = parse("v 3;\nsub { inner { x 2 [d43]; } }\n");
        copy = original;
    }
    copy.setD43(1e-3);
    const gf::Dictionary& inner = copy.subDict("sub").subDict("inner");
    EXPECT_EQ(inner.path(), "pivDict/sub/inner");
    EXPECT_NEAR(inner.lookup<double>("x", "m"), 2e-3, 1e-18);
}

// LIBRARY BUG (kept failing on purpose, see the report): a copy of a sub-dictionary
// keeps a raw pointer to the parent of its source. When the source tree is replaced
// (here) or destroyed (`Dictionary p = Dictionary::read(f).subDict("passes");`, a
// use-after-free under AddressSanitizer), the copy's path(), d43() and messages change.
TEST(DictionaryWrite, CopiedSubDictionaryDoesNotDependOnItsSource)
{
    gf::Dictionary top = parse("passes { windowSize 2 [d43]; }\n");
    top.setD43(1e-3);
    const gf::Dictionary passes = top.subDict("passes");
    top = parse("other 1;\n", "system/demDict");
    EXPECT_EQ(passes.path(), "pivDict/passes");
    EXPECT_DOUBLE_EQ(passes.d43(), 1e-3);
    EXPECT_GF_ERROR(passes.lookup<int>("absent"), HasSubstr("in dictionary 'pivDict/passes'"));
}

namespace
{

const std::string editText =
    "// top comment\n"
    "FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }\n"
    "overlap   0.5;  // half windows\n"
    "passes\n"
    "{\n"
    "    windowSize 64 [px];   /* first */\n"
    "}\n"
    "removable 1;\n"
    "// end\n";

} // namespace

TEST(DictionaryEdit, SetKeepsCommentsAndLayout)
{
    EXPECT_EQ(gf::setEntryInText(editText, "pivDict", "overlap", "0.75"),
              "// top comment\n"
              "FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }\n"
              "overlap   0.75;  // half windows\n"
              "passes\n"
              "{\n"
              "    windowSize 64 [px];   /* first */\n"
              "}\n"
              "removable 1;\n"
              "// end\n");
    EXPECT_EQ(gf::setEntryInText(editText, "pivDict", "passes/windowSize", "32 [px]"),
              "// top comment\n"
              "FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }\n"
              "overlap   0.5;  // half windows\n"
              "passes\n"
              "{\n"
              "    windowSize 32 [px];   /* first */\n"
              "}\n"
              "removable 1;\n"
              "// end\n");
}

TEST(DictionaryEdit, AddEntries)
{
    // at the top: appended at the end
    EXPECT_EQ(gf::setEntryInText(editText, "pivDict", "subpixel", "gauss2x3"), editText + "subpixel gauss2x3;\n");
    // into an existing dictionary: before its '}', indented
    EXPECT_EQ(gf::setEntryInText(editText, "pivDict", "passes/deformation", "yes"),
              "// top comment\n"
              "FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }\n"
              "overlap   0.5;  // half windows\n"
              "passes\n"
              "{\n"
              "    windowSize 64 [px];   /* first */\n"
              "    deformation yes;\n"
              "}\n"
              "removable 1;\n"
              "// end\n");
    // a text without a final newline
    EXPECT_EQ(gf::setEntryInText("a 1;", "pivDict", "b", "2"), "a 1;\nb 2;\n");
    // a '}' that shares its line with an entry
    const std::string compact = gf::setEntryInText("passes { a 1; }\n", "pivDict", "passes/b", "2");
    const gf::Dictionary d = parse(compact);
    EXPECT_EQ(d.subDict("passes").lookup<int>("a"), 1);
    EXPECT_EQ(d.subDict("passes").lookup<int>("b"), 2);
}

TEST(DictionaryEdit, CreatesMissingParentDictionaries)
{
    const std::string top = gf::setEntryInText(editText, "pivDict", "validation/normalisedMedian/threshold", "2");
    EXPECT_EQ(top, editText
                 + "validation\n{\n    normalisedMedian\n    {\n        threshold 2;\n    }\n}\n");
    const std::string nested = gf::setEntryInText(editText, "pivDict", "passes/validation/threshold", "2");
    EXPECT_EQ(nested,
              "// top comment\n"
              "FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }\n"
              "overlap   0.5;  // half windows\n"
              "passes\n"
              "{\n"
              "    windowSize 64 [px];   /* first */\n"
              "    validation\n"
              "    {\n"
              "        threshold 2;\n"
              "    }\n"
              "}\n"
              "removable 1;\n"
              "// end\n");
    const gf::Dictionary d = parse(nested);
    EXPECT_EQ(d.subDict("passes").subDict("validation").lookup<int>("threshold"), 2);
    // a whole dictionary as the value
    const gf::Dictionary withDict = parse(gf::setEntryInText(editText, "pivDict", "extra", "{ a 1; b 2; }"));
    EXPECT_EQ(withDict.subDict("extra").lookup<int>("b"), 2);
    const gf::Dictionary replaced = parse(gf::setEntryInText(editText, "pivDict", "overlap", "{ a 1; }"));
    EXPECT_EQ(replaced.subDict("overlap").lookup<int>("a"), 1);
    const gf::Dictionary toScalar = parse(gf::setEntryInText(editText, "pivDict", "passes", "3"));
    EXPECT_EQ(toScalar.lookup<int>("passes"), 3);
    EXPECT_EQ(toScalar.lookup<int>("removable"), 1);
}

TEST(DictionaryEdit, Errors)
{
    EXPECT_GF_ERROR(gf::setEntryInText(editText, "pivDict", "overlap/x", "1"),
                    Eq("file: pivDict at line 3: entry 'overlap' is not a dictionary, so 'overlap/x'"
                       " cannot be set"));
    EXPECT_GF_ERROR(gf::setEntryInText(editText, "pivDict", "", "1"), HasSubstr("empty entry path"));
    EXPECT_GF_ERROR(gf::setEntryInText("a 1;\nb (2;\n", "pivDict", "a", "3"), HasSubstr("at line 2: list opened"));
    EXPECT_GF_ERROR(gf::removeEntryInText(editText, "pivDict", "passes/nope"),
                    Eq("file: pivDict: entry 'passes/nope' is not in the file"));
}

TEST(DictionaryEdit, RemoveKeepsTheRest)
{
    EXPECT_EQ(gf::removeEntryInText(editText, "pivDict", "removable"),
              "// top comment\n"
              "FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }\n"
              "overlap   0.5;  // half windows\n"
              "passes\n"
              "{\n"
              "    windowSize 64 [px];   /* first */\n"
              "}\n"
              "// end\n");
    EXPECT_EQ(gf::removeEntryInText(editText, "pivDict", "passes"),
              "// top comment\n"
              "FoamFile { version 2.0; format ascii; class dictionary; object pivDict; }\n"
              "overlap   0.5;  // half windows\n"
              "removable 1;\n"
              "// end\n");
    // an entry sharing its line with a comment: the comment stays
    EXPECT_EQ(gf::removeEntryInText("a 1;\nb 2; // keep me\n", "pivDict", "b"), "a 1;\n // keep me\n");
    EXPECT_EQ(gf::removeEntryInText("a 1; b 2;\n", "pivDict", "a"), " b 2;\n");
}

TEST(DictionaryEdit, RefusesEntriesFromIncludedFiles)
{
    const fs::path dir = testDir();
    const std::string main = (dir / "pivDict").string();
    const std::string inc = (dir / "defaults").string();
    const std::string mainText = "a 1;\n\n\n\n#include \"defaults\"\nb 2;\n";
    writeFile(main, mainText);
    writeFile(inc, "// defaults\nfromInclude 3;\n");

    EXPECT_GF_ERROR(gf::setEntryInText(mainText, main, "fromInclude", "4"),
                    HasSubstr("entry 'fromInclude' comes from the included file " + inc
                              + "; edit that file instead"));
    EXPECT_GF_ERROR(gf::removeEntryInText(mainText, main, "fromInclude"),
                    HasSubstr("entry 'fromInclude' comes from the included file " + inc));
    // entries of the file itself can still be edited
    EXPECT_EQ(gf::setEntryInText(mainText, main, "b", "5"), "a 1;\n\n\n\n#include \"defaults\"\nb 5;\n");
}

// LIBRARY BUG (kept failing on purpose, see the report): the refusal pairs the
// including file's name with the line number of the entry in the included file ("pivDict at line 2", where
// line 2 is in 'defaults'); the location should be the #include line of pivDict (5)
// or the included file with its own line (defaults, line 2).
TEST(DictionaryEdit, RefusalNamesAConsistentFileAndLine)
{
    const fs::path dir = testDir();
    const std::string main = (dir / "pivDict").string();
    const std::string inc = (dir / "defaults").string();
    const std::string mainText = "a 1;\n\n\n\n#include \"defaults\"\nb 2;\n";
    writeFile(main, mainText);
    writeFile(inc, "// defaults\nfromInclude 3;\n");
    std::string what;
    try { gf::setEntryInText(mainText, main, "fromInclude", "4"); }
    catch (const gf::Error& e) { what = e.what(); }
    const bool includingLine = what.rfind("file: " + main + " at line 5: ", 0) == 0;
    const bool includedLine = what.rfind("file: " + inc + " at line 2: ", 0) == 0;
    EXPECT_TRUE(includingLine || includedLine) << what;
}

// LIBRARY BUG (kept failing on purpose, see the report): entries of a dictionary
// copied with `b $a;` (or merged with `$a;`) keep the text spans of the source, so editing b/x rewrites a/x,
// and adding b/y lands at the top level. Refusing the edit would also be acceptable.
TEST(DictionaryEdit, EditingACopiedDictionaryDoesNotChangeTheSource)
{
    const std::string text = "a { x 1; }\nb $a;\nc { $a; }\n";
    for (const std::string path : {"b/x", "c/x"})
    {
        try
        {
            const gf::Dictionary d = parse(gf::setEntryInText(text, "pivDict", path, "2"));
            EXPECT_EQ(d.subDict("a").lookup<int>("x"), 1) << path;
            EXPECT_EQ(d.findPath(path)->tokens.at(0).text, "2") << path;
        }
        catch (const gf::Error&)
        {
            // refusing to edit a copied entry is fine
        }
    }
    try
    {
        const gf::Dictionary d = parse(gf::setEntryInText(text, "pivDict", "b/y", "3"));
        EXPECT_FALSE(d.found("y"));
        EXPECT_NE(d.findPath("b/y"), nullptr);
    }
    catch (const gf::Error&)
    {
    }
}

// LIBRARY BUG (kept failing on purpose, see the report): with repeated sub-dictionaries
// merging, the usual "defaults, then override" layout cannot be edited: every path
// under 'passes' is refused because the merged 'passes' entry is the included one, even
// where the entry (or the block to add to) is written in the file being edited.
TEST(DictionaryEdit, OverrideBlockAfterAnIncludeCanBeEdited)
{
    const fs::path dir = testDir();
    const std::string main = (dir / "pivDict").string();
    const std::string inc = (dir / "defaults").string();
    const std::string mainText = "#include \"defaults\"\npasses\n{\n    windowSize 32;\n}\n";
    writeFile(main, mainText);
    writeFile(inc, "passes { windowSize 64; overlap 0.5; }\n");
    ASSERT_EQ(gf::Dictionary::read(main).subDict("passes").lookup<int>("windowSize"), 32);
    ASSERT_DOUBLE_EQ(gf::Dictionary::read(main).subDict("passes").lookup<double>("overlap"), 0.5);

    std::string edited, added;
    EXPECT_NO_THROW(edited = gf::setEntryInText(mainText, main, "passes/windowSize", "16"));
    EXPECT_EQ(edited, "#include \"defaults\"\npasses\n{\n    windowSize 16;\n}\n");
    EXPECT_NO_THROW(added = gf::setEntryInText(mainText, main, "passes/deformation", "yes"));
    EXPECT_EQ(added, "#include \"defaults\"\npasses\n{\n    windowSize 32;\n    deformation yes;\n}\n");
    // an entry that exists only in the included file is still refused
    EXPECT_GF_ERROR(gf::setEntryInText(mainText, main, "passes/overlap", "0.75"),
                    HasSubstr("entry 'passes/overlap' comes from the included file " + inc));
}

// LIBRARY BUG (kept failing on purpose, see the report): a block written in the file
// that merges into a $variable copy is refused as a whole, although its own entries
// have their spans in this text.
TEST(DictionaryEdit, EntryWrittenInTheFileInsideACopiedDictionaryCanBeEdited)
{
    const std::string text = "defaults { validation { threshold 2; } }\n"
                             "pass { $defaults; validation { epsilon 0.1; } }\n";
    std::string edited;
    EXPECT_NO_THROW(edited = gf::setEntryInText(text, "pivDict", "pass/validation/epsilon", "0.2"));
    EXPECT_EQ(edited, "defaults { validation { threshold 2; } }\n"
                      "pass { $defaults; validation { epsilon 0.2; } }\n");
    // the copied entry itself stays refused
    EXPECT_GF_ERROR(gf::setEntryInText(text, "pivDict", "pass/validation/threshold", "3"),
                    HasSubstr("is a copy made by a $variable"));
}

TEST(DictionaryEdit, CopiedEntriesAreRefusedWithAClearMessage)
{
    const std::string text = "a { x 1; }\nb $a;\nc { $a; y 2; }\n";
    EXPECT_GF_ERROR(gf::setEntryInText(text, "pivDict", "b/x", "2"),
                    Eq("file: pivDict at line 1: entry 'b/x' is a copy made by a $variable; edit the"
                       " original or set the whole dictionary"));
    EXPECT_GF_ERROR(gf::setEntryInText(text, "pivDict", "b/z", "2"),
                    HasSubstr("dictionary 'pivDict/b' has no block in this file (it comes from an"
                              " #include or a $variable)"));
    EXPECT_GF_ERROR(gf::removeEntryInText(text, "pivDict", "c/x"),
                    HasSubstr("entry 'c/x' is a copy made by a $variable; edit the original"));
    // entries written in the block itself, and the whole copy, can be edited
    EXPECT_EQ(gf::setEntryInText(text, "pivDict", "c/y", "3"), "a { x 1; }\nb $a;\nc { $a; y 3; }\n");
    EXPECT_EQ(gf::setEntryInText(text, "pivDict", "b", "{ x 5; }"), "a { x 1; }\nb\n{ x 5; }\nc { $a; y 2; }\n");
    const gf::Dictionary added = parse(gf::setEntryInText(text, "pivDict", "c/z", "4"));
    EXPECT_EQ(added.subDict("c").lookup<int>("z"), 4);
    EXPECT_EQ(added.subDict("a").keywords(), std::vector<std::string>{"x"});
}

TEST(DictionarySyntax, RepeatedSubDictionariesMergeRecursively)
{
    const gf::Dictionary d = parse("a { b { x 1; y 2; } c 1; }\na { b { y 3; z 4; } c 5; }\n");
    const gf::Dictionary& b = d.subDict("a").subDict("b");
    EXPECT_EQ(b.keywords(), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(b.lookup<int>("y"), 3);
    EXPECT_EQ(b.path(), "pivDict/a/b");
    EXPECT_EQ(d.subDict("a").lookup<int>("c"), 5);
    // a value replaces a dictionary and the other way round
    const gf::Dictionary e = parse("a { x 1; }\na 3;\nb 2;\nb { y 1; }\n");
    EXPECT_EQ(e.lookup<int>("a"), 3);
    EXPECT_TRUE(e.isDict("b"));
}

TEST(Units, IntegerLookupsThroughUnits)
{
    const gf::Dictionary d = parse("a 0.04 [m];\nb 32.5 [px];\nc 2 [d43];\n");
    EXPECT_EQ(d.lookup<int>("a", "mm"), 40);
    EXPECT_GF_ERROR(d.lookup<int>("b", "px"), HasSubstr("at line 2: keyword 'b' expects an integer"));
    EXPECT_GF_ERROR(d.lookup<int>("c", "px"), HasSubstr("at line 3: keyword 'c': [d43] (m) cannot be converted to [px] (px)"));
    EXPECT_GF_ERROR(d.lookup<int>("a"), HasSubstr("keyword 'a'"));
}

TEST(Dictionary, RequireRangeNamesFileLineKeywordValueAndRange)
{
    const gf::Dictionary d = gf::Dictionary::parse("a 1;\nendTime 1e308 [s];\nn 0;\n", "system/controlDict");
    EXPECT_EQ(d.requireRange("a", 1.0, 0, 1), 1.0);                      // (0, 1]
    expectErrorMatching([&] { d.requireRange("endTime", 1e308, 0, 1e4, false, "s"); },
        "^file: system/controlDict at line 2: 'endTime' = 1e\\+308 s is outside \\(0, 10000\\] s$");
    expectErrorMatching([&] { d.requireRange("n", 0, 0, 5); }, "line 3: .*'n' = 0 is outside \\(0, 5\\]");
    EXPECT_EQ(d.requireRange("n", 0, 0, 5, true), 0.0);                  // [0, 5]
    expectErrorMatching([&] { d.requireRange("a", 1.0, 0, 1, false, "", true); }, "'a' = 1 is outside \\(0, 1\\)");
    expectErrorMatching([&] { d.requireRange("a", std::nan(""), 0, 1); }, "'a' = nan is outside");
}
