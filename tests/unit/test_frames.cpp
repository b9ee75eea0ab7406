/*---------------------------------------------------------------------------*\
Description
    Unit tests of the DEM frame format (src/dem/FrameFile): round trip of every
    column and the header, truncated and foreign files rejected, sorted listing.
\*---------------------------------------------------------------------------*/
#include "frames/FrameFile.hpp"

#include "caseDict/Error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace
{

fs::path tmpDir(const std::string& name)
{
    const fs::path d = fs::path(GF_TEST_TMP) / "dem_frames" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

gf::Frame sampleFrame(std::size_t n)
{
    gf::Frame f;
    f.index = 1234;
    f.time = 2.718281828459045;
    f.box = {0, 8.754e-3, 0, 8.754e-3, 0, 0.02};
    f.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        f.id[i] = float(i + 1);
        f.type[i] = i % 7 == 0 ? 2.0f : 1.0f;
        f.d[i] = 1e-3f*(0.5f + 0.001f*i);
        f.x[i] = 1e-5f*i;
        f.y[i] = 2e-5f*i;
        f.z[i] = 3e-5f*i;
        f.vx[i] = 0.1f*i;
        f.vy[i] = -0.01f*i;
        f.vz[i] = 0.001f*i;
    }
    return f;
}

} // namespace

TEST(FrameFile, roundTripKeepsHeaderAndEveryColumn)
{
    const fs::path dir = tmpDir("roundTrip");
    const gf::Frame f = sampleFrame(2500);
    const fs::path p = dir / gf::frameFileName(f.index);
    EXPECT_EQ(p.filename().string(), "frame_001234.gfr");
    gf::writeFrame(p, f);
    EXPECT_EQ(fs::file_size(p), 92u + 8u*9u + 4u*9u*2500u);
    const gf::Frame g = gf::readFrame(p);
    EXPECT_EQ(g.index, f.index);
    EXPECT_DOUBLE_EQ(g.time, f.time);
    EXPECT_EQ(g.box, f.box);
    ASSERT_EQ(g.size(), f.size());
    const auto a = f.columns();
    const auto b = g.columns();
    for (std::size_t c = 0; c < a.size(); ++c)
    {
        EXPECT_STREQ(a[c].first, b[c].first);
        EXPECT_EQ(*a[c].second, *b[c].second) << "column " << a[c].first;
    }
    const gf::Frame h = gf::readFrameHeader(p);
    EXPECT_EQ(h.index, 1234u);
    EXPECT_DOUBLE_EQ(h.time, f.time);
}

TEST(FrameFile, truncatedFileIsAnErrorNamingTheFile)
{
    const fs::path dir = tmpDir("truncated");
    const fs::path p = dir / "frame_000001.gfr";
    gf::writeFrame(p, sampleFrame(100));
    fs::resize_file(p, fs::file_size(p) - 10);
    try
    {
        gf::readFrame(p);
        FAIL() << "a truncated frame was read";
    }
    catch (const gf::Error& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("frame_000001.gfr"), std::string::npos) << what;
        EXPECT_TRUE(std::regex_search(what, std::regex("truncated"))) << what;
    }
    // a file that is not a frame at all
    std::ofstream(dir / "frame_000002.gfr") << "not a frame file, just text of some length";
    EXPECT_THROW(gf::readFrame(dir / "frame_000002.gfr"), gf::Error);
}

TEST(FrameFile, aHeaderClaimingMoreParticlesThanTheFileHoldsIsAnError)
{
    // a damaged count (2^62 particles) must not size the arrays (it threw std::length_error
    // from vector::_M_default_append, naming no file)
    const fs::path dir = tmpDir("hugeCount");
    const fs::path p = dir / "frame_000003.gfr";
    gf::writeFrame(p, sampleFrame(10));
    {
        std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
        const std::uint64_t huge = std::uint64_t(1) << 62;
        f.seekp(32);
        f.write(reinterpret_cast<const char*>(&huge), sizeof(huge));
    }
    for (auto read : {+[](const fs::path& q) { gf::readFrame(q); }, +[](const fs::path& q) { gf::readFrameHeader(q); }})
    {
        try
        {
            read(p);
            FAIL() << "a frame claiming 2^62 particles was read";
        }
        catch (const gf::Error& e)
        {
            const std::string what = e.what();
            EXPECT_NE(what.find("frame_000003.gfr"), std::string::npos) << what;
            EXPECT_NE(what.find("claims 4611686018427387904 particles"), std::string::npos) << what;
            EXPECT_NE(what.find("holds at most 10"), std::string::npos) << what;
        }
    }
}

TEST(FrameFile, listFramesSortsAndIgnoresOtherFiles)
{
    const fs::path dir = tmpDir("list");
    for (std::uint64_t i : {3u, 1u, 2u})
    {
        gf::Frame f = sampleFrame(3);
        f.index = i;
        gf::writeFrame(dir / gf::frameFileName(i), f);
    }
    std::ofstream(dir / "notes.txt") << "x";
    const auto files = gf::listFrames(dir);
    ASSERT_EQ(files.size(), 3u);
    EXPECT_EQ(files[0].filename().string(), "frame_000001.gfr");
    EXPECT_EQ(files[2].filename().string(), "frame_000003.gfr");
    EXPECT_THROW(gf::listFrames(dir / "missing"), gf::Error);
}
