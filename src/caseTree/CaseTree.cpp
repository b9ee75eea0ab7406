#include "caseTree/CaseTree.hpp"

#include <cctype>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <regex>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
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

fs::path CaseTree::postProcessingPath(const std::string& utility, const std::string& subset) const
{
    fs::path dir = root_ / "postProcessing" / utility;
    if (!subset.empty()) dir /= subset;
    return dir;
}

fs::path CaseTree::postProcessing(const std::string& utility, const std::string& subset) const
{
    const fs::path dir = postProcessingPath(utility, subset);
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

std::vector<fs::path> CaseTree::removeStaleTemporaries() const
{
    std::vector<fs::path> removed = gf::removeStaleTemporaries(root_, false);
    for (const char* folder : {"constant", "system", "dem", "images", "piv", "postProcessing"})
    {
        for (fs::path& p : gf::removeStaleTemporaries(root_ / folder)) removed.push_back(std::move(p));
    }
    return removed;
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

std::string shortHostName()
{
    char buffer[256] = {};
    if (::gethostname(buffer, sizeof(buffer) - 1) != 0) return "localhost";
    // up to the first dot, and only characters that cannot be mistaken for the extension
    std::string host;
    for (const char* c = buffer; *c && *c != '.'; ++c)
    {
        if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '-') host += *c;
    }
    return host.empty() ? "localhost" : host;
}

bool processAlive(long pid)
{
    if (pid <= 0) return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

fs::path temporaryPathFor(const fs::path& target)
{
    // hidden (a leading '.') so that listings of finished outputs skip it, and the extension
    // kept last so that writers which choose a format by it still work; the pid and host tell
    // a later run whether the writer still runs (removeStaleTemporaries)
    static const std::string host = shortHostName();
    std::ostringstream name;
    name << '.' << target.stem().string() << ".tmp." << ::getpid() << '@' << host
         << target.extension().string();
    return target.parent_path() / name.str();
}

std::optional<TemporaryWriter> temporaryWriter(const fs::path& path)
{
    static const std::regex pattern("\\..+\\.tmp\\.([0-9]+)(@([A-Za-z0-9-]+))?(\\.[^.]*)?");
    const std::string name = path.filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, pattern)) return std::nullopt;
    TemporaryWriter writer;
    try
    {
        writer.pid = std::stol(m[1]);
    }
    catch (const std::exception&)
    {
        return std::nullopt;
    }
    writer.host = m[3];
    return writer;
}

std::vector<fs::path> removeStaleTemporaries(const fs::path& dir, bool recursive)
{
    std::vector<fs::path> removed;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return removed;
    const std::string host = shortHostName();
    std::vector<fs::path> stale;
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    {
        std::error_code typeError;
        const auto writer = temporaryWriter(it->path());
        // a staging folder goes as a whole
        if (!recursive || (writer && it->is_directory(typeError))) it.disable_recursion_pending();
        if (writer && (writer->host.empty() || writer->host == host) && !processAlive(writer->pid))
        {
            stale.push_back(it->path());
        }
    }
    for (const fs::path& p : stale)
    {
        std::error_code removeError;
        // another stage starting at the same time may have removed it first
        if (fs::remove_all(p, removeError) > 0 && !removeError) removed.push_back(p);
    }
    return removed;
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

namespace
{

//- "pid 4711 on host node1" from a lock file's text, "" when it names no holder
std::string holderOf(const std::string& text)
{
    std::istringstream in(text);
    std::string key, value, pid, host;
    while (in >> key >> value)
    {
        if (key == "pid") pid = value;
        if (key == "host") host = value;
    }
    return pid.empty() ? std::string() : "pid " + pid + " on host " + (host.empty() ? "?" : host);
}

std::string readDescriptor(int fd)
{
    std::string text;
    char buffer[256];
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(fd, buffer, sizeof(buffer))) > 0;) text.append(buffer, static_cast<std::size_t>(n));
    return text;
}

} // namespace

RunLock::RunLock(const fs::path& lockFile)
:
    file_(lockFile)
{
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
    {
        throw Error(std::string("cannot open the lock file: ") + std::strerror(errno)).at(file_.string());
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    {
        const int error = errno;
        const std::string holder = holderOf(readDescriptor(fd_));
        ::close(fd_);
        fd_ = -1;
        if (error == EWOULDBLOCK)
        {
            throw Error
            (
                "another run holds this case (" + (holder.empty() ? std::string("starting") : holder)
              + "): wait for it to end, or stop it; a rerun then resumes"
            ).at(file_.string());
        }
        throw Error(std::string("cannot lock: ") + std::strerror(error)).at(file_.string());
    }
    // the lock is ours: a holder named in the file has ended without releasing it
    takenOver_ = holderOf(readDescriptor(fd_));
    const std::string text = "pid " + std::to_string(::getpid()) + "\nhost " + shortHostName() + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    {
        const int error = errno;
        ::close(fd_);
        fd_ = -1;
        throw Error(std::string("cannot write the lock file: ") + std::strerror(error)).at(file_.string());
    }
    held().push_back(fd_);
}

std::vector<int>& RunLock::held()
{
    // never destroyed: exit handlers registered before the first lock run after the
    // destructors of statics made later
    static auto* fds = new std::vector<int>();
    return *fds;
}

void RunLock::releaseAll()
{
    for (const int fd : held())
    {
        if (::ftruncate(fd, 0) != 0)
        {
            // released all the same
        }
        ::flock(fd, LOCK_UN);
    }
    held().clear();
}

RunLock::~RunLock()
{
    if (fd_ < 0) return;
    auto& fds = held();
    const auto it = std::find(fds.begin(), fds.end(), fd_);
    if (it == fds.end())
    {
        ::close(fd_);   // released already by releaseAll()
        return;
    }
    fds.erase(it);
    // emptied, not removed: a process that opened the file meanwhile then waits on the same
    // file instead of locking a new one beside a running holder
    if (::ftruncate(fd_, 0) != 0)
    {
        // released all the same; the next run then reports this pid as taken over
    }
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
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
