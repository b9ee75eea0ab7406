/*---------------------------------------------------------------------------*\
Description
    Shared by the unit tests: text matchers in the spirit of gmock's (Debian's
    libgtest-dev has no gmock), EXPECT_TEXT, EXPECT_GF_ERROR (run a statement,
    require a gf::Error, match its one-line message), and a fresh scratch folder
    per test under GF_TEST_TMP.

Usage
    EXPECT_GF_ERROR(dict.lookup<double>("x", "m"), HasSubstr("at line 3: keyword 'x'"));
    const fs::path dir = gf::test::testDir("caseDict");   // GF_TEST_TMP/caseDict/<suite.test>
    gf::test::writeFile(dir / "system" / "pivDict", text);
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseDict/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace gf
{
namespace test
{

// Text matchers in the spirit of gmock's (gmock is not installed with libgtest-dev)
struct TextMatcher
{
    std::function<bool(const std::string&)> matches;
    std::string description;
};

inline TextMatcher Eq(const std::string& expected)
{
    return {[=](const std::string& s) { return s == expected; }, "is \"" + expected + "\""};
}

inline TextMatcher HasSubstr(const std::string& part)
{
    return {[=](const std::string& s) { return s.find(part) != std::string::npos; },
            "contains \"" + part + "\""};
}

inline TextMatcher ContainsRegex(const std::string& pattern)
{
    return {[=](const std::string& s) { return std::regex_search(s, std::regex(pattern)); },
            "matches /" + pattern + "/"};
}

inline TextMatcher MatchesRegex(const std::string& pattern)
{
    return {[=](const std::string& s) { return std::regex_match(s, std::regex(pattern)); },
            "matches /" + pattern + "/ entirely"};
}

inline TextMatcher AllOf(const TextMatcher& a, const TextMatcher& b)
{
    return {[=](const std::string& s) { return a.matches(s) && b.matches(s); },
            a.description + " and " + b.description};
}

template<class... More>
inline TextMatcher AllOf(const TextMatcher& a, const TextMatcher& b, const More&... more)
{
    return AllOf(AllOf(a, b), more...);
}

} // namespace test
} // namespace gf

#define EXPECT_TEXT(text, matcher)                                                   \
    do                                                                               \
    {                                                                                \
        const std::string text_ = (text);                                            \
        const ::gf::test::TextMatcher matcher_ = (matcher);                          \
        EXPECT_TRUE(matcher_.matches(text_))                                         \
            << "text:     " << text_ << "\nexpected: " << matcher_.description;      \
    } while (false)

//- Run `statement`, require a gf::Error and match its what() against `matcher`
#define EXPECT_GF_ERROR(statement, matcher)                                          \
    do                                                                               \
    {                                                                                \
        bool thrown_ = false;                                                        \
        std::string what_;                                                           \
        try { statement; }                                                           \
        catch (const gf::Error& error_) { thrown_ = true; what_ = error_.what(); }   \
        EXPECT_TRUE(thrown_) << "no gf::Error from: " #statement;                    \
        if (thrown_) { EXPECT_TEXT(what_, matcher); }                                \
    } while (false)


namespace gf
{
namespace test
{

//- A fresh, empty folder for the running test: GF_TEST_TMP/<library>/<suite>.<test>
inline std::filesystem::path testDir(const std::string& library)
{
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = std::filesystem::path(GF_TEST_TMP) / library
        / (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

//- Run `f`, require a gf::Error whose one-line message matches the regex `pattern`
inline void expectErrorMatching(const std::function<void()>& f, const std::string& pattern)
{
    try
    {
        f();
        ADD_FAILURE() << "no gf::Error thrown (expected /" << pattern << "/)";
    }
    catch (const gf::Error& e)
    {
        EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(pattern)))
            << "message:  " << e.what() << "\nexpected: /" << pattern << "/";
    }
}

inline void writeFile(const std::filesystem::path& path, const std::string& text)
{
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << text;
}

//- Every file below `dir` as "relative/path=its text", sorted (nothing for a missing dir): a
//  whole tree to compare before and after
inline std::vector<std::string> filesWithText(const std::filesystem::path& dir)
{
    std::vector<std::string> files;
    if (!std::filesystem::exists(dir)) return files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    {
        if (!e.is_regular_file()) continue;
        std::ifstream in(e.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        files.push_back(std::filesystem::relative(e.path(), dir).string() + "=" + text);
    }
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace test
} // namespace gf
