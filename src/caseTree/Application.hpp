/*---------------------------------------------------------------------------*\
Description
    The top of every executable: parse the command line, answer -help and
    -version, run the body, and turn any gf::Error (or other exception) into
    one message on stderr and exit status 1. This is the one place where
    granularFoam prints on behalf of its libraries. Before the body, the
    temporaries that killed runs left in the case (-case) are removed and
    logged (caseTree removeStaleTemporaries).

Usage
    int main(int argc, char** argv)
    {
        gf::ArgSpec spec("pivFoam", "...");
        ...
        return gf::runApplication(spec, argc, argv, [](const gf::ArgList& args, gf::Log& log)
        {
            log.info("processing " + std::to_string(n) + " pairs");
            gf::Progress progress("SV1", n, log.progressSink());
            ...
            return 0;
        });
    }
\*---------------------------------------------------------------------------*/
#pragma once

#include "caseTree/ArgList.hpp"
#include "caseTree/Progress.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gf
{

//- Messages of an executable: info to stdout, warnings to stderr
class Log
{
public:
    explicit Log(std::string executable);
    void info(const std::string& line) const;
    void warning(const std::string& line) const;
    //- A bar with rate and ETA on a terminal, a line every few seconds in a log file
    Progress::Sink progressSink() const;
    bool quiet = false;

private:
    std::string executable_;
};

class CaseTree;
class RunLock;

//- One run of a stage per case and output at a time: a gf::RunLock on
//  <case>/.<stage>.lock, or one on <case>/.<stage>.<part>.lock per part (a view, a
//  source: outputs that two runs may write side by side), taken in the order given. A
//  second run stops with an error naming the holder; the lock a killed run left is
//  taken over with a warning. Take it once the options and dictionaries are checked,
//  before the first write
class StageLock
{
public:
    //- The takeover warning to `warn` (a stage that reports through its own messages)
    StageLock(const CaseTree& tree, const std::string& stage, const std::vector<std::string>& parts,
              const std::function<void(const std::string&)>& warn);
    StageLock(const CaseTree& tree, const std::string& stage, const std::vector<std::string>& parts,
              const Log& log)
    : StageLock(tree, stage, parts, [&log](const std::string& w) { log.warning(w); }) {}
    StageLock(const CaseTree& tree, const std::string& stage, const Log& log)
    : StageLock(tree, stage, {""}, log) {}
    ~StageLock();

    //- <case>/.<stage>.lock, or <case>/.<stage>.<part>.lock
    static std::filesystem::path file(const CaseTree& tree, const std::string& stage,
                                      const std::string& part = "");

private:
    std::vector<std::unique_ptr<RunLock>> locks_;
};

int runApplication(const ArgSpec& spec, int argc, char** argv,
                   const std::function<int(const ArgList&, Log&)>& body);

std::string versionString();

} // namespace gf
