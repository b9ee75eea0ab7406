/*---------------------------------------------------------------------------*\
Description
    The shared command line of every granularFoam executable, as OpenFOAM's
    argList: -case DIR (default .), -help, -version, -parallel where the
    executable allows it, plus the executable's own options and arguments.
    Unknown options and wrong argument counts throw gf::Error.

Usage
    gf::ArgSpec spec("pivFoam", "Multi-pass window-deformation PIV of a case's images");
    spec.addOption("view", "NAME", "process only this view (default: all)");
    spec.addBoolOption("overwrite", "recompute pairs whose output exists");
    spec.addDictionary("system/pivDict");
    spec.addExample("pivFoam -case cases/chuteFixed38 -view SV1");
    gf::ArgList args(spec, argc, argv);
    if (args.found("view")) view = args.option("view");
\*---------------------------------------------------------------------------*/
#pragma once

#include <map>
#include <string>
#include <vector>

namespace gf
{

class ArgSpec
{
public:
    ArgSpec(std::string executable, std::string description);

    void addOption(const std::string& name, const std::string& metavar, const std::string& help);
    void addBoolOption(const std::string& name, const std::string& help);
    void addArgument(const std::string& name, const std::string& help);  //!< positional, required
    //- Any number (none too) of positional arguments after the required ones
    void addRemainingArguments(const std::string& name, const std::string& help);
    void addDictionary(const std::string& relativePath);  //!< listed under -help
    void addExample(const std::string& commandLine);
    void allowParallel() { parallel_ = true; }
    void noCase() { caseOption_ = false; }

    const std::string& executable() const { return executable_; }
    bool hasCaseOption() const { return caseOption_; }
    std::string usage() const;

private:
    friend class ArgList;
    struct Option { std::string name, metavar, help; bool takesValue; };

    std::string executable_, description_;
    std::vector<Option> options_;
    std::vector<std::pair<std::string, std::string>> arguments_;
    std::pair<std::string, std::string> remaining_;   //!< name empty: none
    std::vector<std::string> dictionaries_, examples_;
    bool parallel_ = false;
    bool caseOption_ = true;
};

class ArgList
{
public:
    ArgList(const ArgSpec& spec, int argc, char** argv);

    bool helpRequested() const { return help_; }
    bool versionRequested() const { return version_; }
    bool parallel() const { return found("parallel"); }
    const std::string& caseDir() const { return caseDir_; }

    bool found(const std::string& option) const;
    const std::string& option(const std::string& option) const;
    std::string optionOrDefault(const std::string& option, const std::string& deflt) const;
    double optionDouble(const std::string& option) const;
    int optionInt(const std::string& option) const;
    const std::vector<std::string>& arguments() const { return arguments_; }
    const ArgSpec& spec() const { return spec_; }
    //- The command line as typed, for logs
    const std::string& commandLine() const { return commandLine_; }

private:
    const ArgSpec& spec_;
    std::string caseDir_ = ".";
    std::map<std::string, std::string> options_;
    std::vector<std::string> arguments_;
    bool help_ = false, version_ = false;
    std::string commandLine_;
};

} // namespace gf
