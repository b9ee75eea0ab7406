#include "caseTree/Application.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"

#include <atomic>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace gf
{

namespace
{

// A progress bar drawn on a terminal without its newline yet: end it before other output
std::atomic<bool> barPending{false};

void endPendingBar()
{
    if (barPending.exchange(false)) std::cout << std::endl;
}

} // namespace


Log::Log(std::string executable)
:
    executable_(std::move(executable))
{}

void Log::info(const std::string& line) const
{
    if (quiet) return;
    endPendingBar();
    std::cout << line << std::endl;
}

void Log::warning(const std::string& line) const
{
    endPendingBar();
    std::cerr << executable_ << ": warning: " << line << std::endl;
}

Progress::Sink Log::progressSink() const
{
    const bool terminal = ::isatty(STDOUT_FILENO);
    const bool silent = quiet;
    return [terminal, silent](const std::string& line, bool final)
    {
        if (silent) return;
        if (terminal)
        {
            std::cout << "\r\033[K" << line << (final ? "\n" : "") << std::flush;
            barPending = !final;
        }
        else
        {
            std::cout << line << std::endl;
        }
    };
}

StageLock::StageLock
(
    const CaseTree& tree, const std::string& stage, const std::vector<std::string>& parts,
    const std::function<void(const std::string&)>& warn
)
{
    for (const std::string& part : parts)
    {
        const fs::path f = file(tree, stage, part);
        locks_.push_back(std::make_unique<RunLock>(f));
        if (!locks_.back()->takenOver().empty())
        {
            warn("took over " + tree.display(f) + " from " + locks_.back()->takenOver()
                 + ", which no longer runs (a killed run)");
        }
    }
}

StageLock::~StageLock() = default;

fs::path StageLock::file(const CaseTree& tree, const std::string& stage, const std::string& part)
{
    return tree.root() / ("." + stage + (part.empty() ? "" : "." + part) + ".lock");
}

std::string versionString()
{
    return "granularFoam 0.1.0";
}

int runApplication(const ArgSpec& spec, int argc, char** argv,
                   const std::function<int(const ArgList&, Log&)>& body)
{
    Log log(spec.executable());
    try
    {
        ArgList args(spec, argc, argv);
        if (args.helpRequested())
        {
            std::cout << spec.usage();
            return 0;
        }
        if (args.versionRequested())
        {
            std::cout << spec.executable() << " (" << versionString() << ")\n";
            return 0;
        }
        if (spec.hasCaseOption() && fs::is_directory(args.caseDir()))
        {
            // what a killed run of any stage left half written
            for (const fs::path& p : CaseTree(args.caseDir()).removeStaleTemporaries())
            {
                log.info("removed " + p.lexically_normal().string() + ", left by process "
                         + std::to_string(temporaryWriter(p)->pid) + " that no longer runs");
            }
        }
        return body(args, log);
    }
    catch (const Error& e)
    {
        endPendingBar();
        std::cerr << spec.executable() << ": " << e.what() << std::endl;
        return 1;
    }
    catch (const std::exception& e)
    {
        endPendingBar();
        std::cerr << spec.executable() << ": error: " << e.what() << std::endl;
        return 1;
    }
}

} // namespace gf
