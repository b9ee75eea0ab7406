/*---------------------------------------------------------------------------*\
Description
    gf::CaseModel (see the header).
\*---------------------------------------------------------------------------*/
#include "discrepancy/CaseModel.hpp"
#include "caseTree/Format.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/CaseVariant.hpp"
#include "caseTree/DatWriter.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include <sys/wait.h>

namespace gf
{

namespace
{

std::string changesText(const ParameterValues& values)
{
    std::ostringstream s;
    s << "// findMissingEffect: entries changed from the model case\n";
    s << std::setprecision(17);
    for (const auto& [key, value] : values) s << "\"" << key << "\" " << value << ";\n";
    return s.str();
}

fs::path projectDirAbove(const fs::path& start)
{
    for (fs::path p = fs::absolute(start); !p.empty(); p = p.parent_path())
    {
        if (fs::exists(p / "bin" / "RunFunctions")) return p;
        if (p == p.parent_path()) break;
    }
    return {};
}

} // namespace


CaseModel::CaseModel
(
    const fs::path& modelCase, std::string kind, std::vector<std::string> profiles,
    std::string velocityColumn, std::string temperatureColumn
)
:
    modelCase_(modelCase), kind_(std::move(kind)), profiles_(std::move(profiles)),
    velocityColumn_(std::move(velocityColumn)), temperatureColumn_(std::move(temperatureColumn)),
    runs_(modelCase / "findMissingEffect" / "runs")
{
    if (!fs::exists(modelCase_ / "Allrun"))
    {
        throw Error("model case " + modelCase_.string() + " has no Allrun");
    }
    if (profiles_.empty())
    {
        throw Error("model case " + modelCase_.string() + ": no profile table to read");
    }
}


bool CaseModel::finished(const fs::path& dir) const
{
    for (const std::string& p : profiles_)
    {
        if (!fs::exists(dir / p)) return false;
    }
    return true;
}


ChuteObservables CaseModel::read(const fs::path& dir) const
{
    std::vector<ChuteObservables> views;
    for (const std::string& p : profiles_)
    {
        views.push_back(ChuteObservables::fromFile(dir / p, velocityColumn_, temperatureColumn_));
    }
    return ChuteObservables::mean(views);
}


double CaseModel::baseline(const std::string& key) const
{
    const auto [file, entry] = CaseVariant::splitKey(key);
    const Dictionary dict = Dictionary::read((modelCase_ / file).string());
    const Entry* e = dict.findPath(entry);
    if (!e || e->isDict() || e->tokens.empty() || e->tokens.front().kind != Token::Kind::number)
    {
        throw Error("model case: no number at '" + entry + "'").at((modelCase_ / file).string());
    }
    return e->tokens.front().number();
}


void CaseModel::copyCase
(
    const fs::path& source, const fs::path& target, const ParameterValues& values,
    const std::map<std::string, std::string>& units
)
{
    CaseVariant::copyInputs(source, target);
    for (const auto& [key, value] : values)
    {
        const auto [file, entry] = CaseVariant::splitKey(key);
        const auto unit = units.find(key);
        // the unit of the value: the one listed, else the one the entry is written in
        // (`width 6 [d43];` set to 12 stays in d43)
        const std::string written = unit == units.end() ? CaseVariant::writtenUnit(target / file, entry)
                                                        : unit->second;
        CaseVariant::setEntry(target, key, formatNumber(value, 17)
                                           + (written.empty() ? std::string() : " [" + written + "]"));
    }
}


std::string CaseModel::inputsText(const fs::path& modelCase)
{
    // the study's own dictionary is read by findMissingEffect, not by the model's Allrun: a
    // new modelNoise or candidate list must not make the runs stale
    return CaseVariant::inputsText(modelCase, {"system/findMissingEffectDict"});
}


ChuteObservables CaseModel::evaluate(const ParameterValues& values)
{
    const std::string changes = changesText(values);
    // the model case's own inputs when the run was made: a run of an edited model case is
    // stale, whatever its changes
    const std::string inputs = inputsText(modelCase_);
    int next = 0;
    if (fs::exists(runs_))
    {
        std::vector<fs::path> dirs;
        for (const auto& item : fs::directory_iterator(runs_)) dirs.push_back(item.path());
        std::sort(dirs.begin(), dirs.end());
        for (const fs::path& dir : dirs)
        {
            next = std::max(next, std::atoi(dir.filename().string().c_str()) + 1);
            const bool failedBefore = fs::exists(dir / "failed");
            if (!fs::exists(dir / "changes") || (!finished(dir) && !failedBefore)
             || readTextFile(dir / "changes") != changes)
            {
                continue;
            }
            if (!fs::exists(dir / "modelInputs") || readTextFile(dir / "modelInputs") != inputs)
            {
                if (log) log("run " + dir.filename().string() + " not reused: the model case's"
                             " inputs changed since it was made (its modelInputs)");
                continue;
            }
            ++reused_;
            if (failedBefore)
            {
                // the same inputs failed before (no flow there, say): not run again
                if (log) log("run " + dir.filename().string() + " reused: it failed (its file failed)");
                throw Error("model run " + dir.string() + " failed (see its log.Allrun and log.*;"
                            " delete it to run it again)");
            }
            if (log) log("run " + dir.filename().string() + " reused");
            return read(dir);
        }
    }
    std::ostringstream name;
    name << std::setw(3) << std::setfill('0') << next;
    const fs::path dir = runs_ / name.str();
    fs::remove_all(dir);
    copyCase(modelCase_, dir, values);
    atomicWriteText(dir / "changes", changes);
    atomicWriteText(dir / "modelInputs", inputs);

    std::string env;
    if (!std::getenv("GF_PROJECT_DIR"))
    {
        const fs::path project = projectDirAbove(modelCase_);
        if (!project.empty()) env = "GF_PROJECT_DIR='" + project.string() + "' ";
    }
    const std::string command = "cd '" + dir.string() + "' && " + env + "./Allrun > log.Allrun 2>&1";
    const int status = std::system(command.c_str());
    if (status != 0 || !finished(dir))
    {
        // a run that ended with an error of its own (exit 1-125) is remembered: a later study
        // does not run it again; one whose program could not be run or was not found (126,
        // 127: a binary being rebuilt) or that a signal ended (>= 128) is not
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        if (status == 0 || (code > 0 && code < 126))
        {
            atomicWriteText(dir / "failed", "exit status " + std::to_string(code) + "\n");
        }
        if (log) log("run " + name.str() + " failed");
        throw Error("model run " + dir.string() + " failed (see its log.Allrun and log.*)");
    }
    if (log) log("run " + name.str() + ": " + (values.empty() ? std::string("baseline") : [&]
    {
        std::string list;
        for (const auto& [k, v] : values) list += (list.empty() ? "" : ", ") + k + " " + formatNumber(v, 17);
        return list;
    }()));
    return read(dir);
}

} // namespace gf
