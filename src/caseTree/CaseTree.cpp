#include "caseTree/CaseTree.hpp"

#include <cerrno>
#include <cstring>
#include <sstream>
#include <unistd.h>

namespace gf
{

CaseTree::CaseTree(const fs::path& caseDir)
:
    root_(caseDir)
{
    if (!fs::is_directory(root_))
    {
        throw Error("case directory does not exist").at(root_.string());
    }
}

fs::path CaseTree::postProcessing(const std::string& utility, const std::string& subset) const
{
    fs::path dir = root_ / "postProcessing" / utility;
    if (!subset.empty()) dir /= subset;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
    {
        throw Error("cannot create folder: " + ec.message()).at(dir.string());
    }
    return dir;
}

std::string CaseTree::display(const fs::path& p) const
{
    return p.lexically_normal().string();
}

bool CaseTree::has(const fs::path& relative) const
{
    return fs::exists(root_ / relative);
}

Dictionary CaseTree::readDict(const fs::path& relative) const
{
    const fs::path path = root_ / relative;
    if (!fs::exists(path))
    {
        throw Error("dictionary file does not exist").at(display(path));
    }
    return Dictionary::read(display(path));
}


// * * * * * * * * * * * * * * * Atomic writes * * * * * * * * * * * * * * * //

fs::path temporaryPathFor(const fs::path& target)
{
    // hidden (a leading '.') so that listings of finished outputs skip it, and the extension
    // kept last so that writers which choose a format by it still work
    std::ostringstream name;
    name << '.' << target.stem().string() << ".tmp." << ::getpid() << target.extension().string();
    return target.parent_path() / name.str();
}

void commitTemporary(const fs::path& temp, const fs::path& target)
{
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec)
    {
        fs::remove(temp, ec);
        throw Error("cannot move the finished file into place: " + ec.message()).at(target.string());
    }
}

AtomicFile::AtomicFile(const fs::path& target, bool binary)
:
    target_(target),
    temp_(temporaryPathFor(target))
{
    if (!target.parent_path().empty())
    {
        std::error_code ec;
        fs::create_directories(target.parent_path(), ec);
        if (ec)
        {
            throw Error("cannot create folder: " + ec.message()).at(target.parent_path().string());
        }
    }
    stream_.open(temp_, binary ? std::ios::binary | std::ios::out : std::ios::out);
    if (!stream_)
    {
        throw Error(std::string("cannot open for writing: ") + std::strerror(errno)).at(temp_.string());
    }
}

AtomicFile::~AtomicFile()
{
    if (!committed_)
    {
        stream_.close();
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void AtomicFile::commit()
{
    stream_.flush();
    const bool good = static_cast<bool>(stream_);
    stream_.close();
    if (!good)
    {
        std::error_code ec;
        fs::remove(temp_, ec);
        committed_ = true;
        throw Error("write failed (disk full?)").at(target_.string());
    }
    commitTemporary(temp_, target_);
    committed_ = true;
}

void atomicWriteText(const fs::path& target, const std::string& text)
{
    AtomicFile file(target);
    file.stream() << text;
    file.commit();
}

void atomicWriteBinary(const fs::path& target, const void* data, std::size_t bytes)
{
    AtomicFile file(target, true);
    file.stream().write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    file.commit();
}

std::string readTextFile(const fs::path& path)
{
    if (fs::is_directory(path))
    {
        throw Error("is a folder, not a file").at(path.string());
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        throw Error(fs::exists(path) ? "cannot read file" : "file does not exist").at(path.string());
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

} // namespace gf
