#include "caseTree/ArgList.hpp"

#include "caseDict/Error.hpp"

#include <sstream>

namespace gf
{

ArgSpec::ArgSpec(std::string executable, std::string description)
:
    executable_(std::move(executable)),
    description_(std::move(description))
{}

void ArgSpec::addOption(const std::string& name, const std::string& metavar, const std::string& help)
{
    options_.push_back({name, metavar, help, true});
}

void ArgSpec::addBoolOption(const std::string& name, const std::string& help)
{
    options_.push_back({name, "", help, false});
}

void ArgSpec::addArgument(const std::string& name, const std::string& help)
{
    arguments_.emplace_back(name, help);
}

void ArgSpec::addRemainingArguments(const std::string& name, const std::string& help)
{
    remaining_ = {name, help};
}

void ArgSpec::addDictionary(const std::string& relativePath)
{
    dictionaries_.push_back(relativePath);
}

void ArgSpec::addExample(const std::string& commandLine)
{
    examples_.push_back(commandLine);
}

std::string ArgSpec::usage() const
{
    std::ostringstream out;
    out << "Usage: " << executable_ << " [OPTIONS]";
    for (const auto& [name, help] : arguments_) out << " <" << name << ">";
    if (!remaining_.first.empty()) out << " [<" << remaining_.first << ">...]";
    out << "\n\n" << description_ << "\n";
    auto arguments = arguments_;
    if (!remaining_.first.empty()) arguments.push_back(remaining_);
    if (!arguments.empty())
    {
        out << "\nArguments:\n";
        for (const auto& [name, help] : arguments)
        {
            out << "  <" << name << ">" << std::string(name.size() < 20 ? 20 - name.size() : 1, ' ')
                << help << "\n";
        }
    }
    out << "\nOptions:\n";
    const auto line = [&](const std::string& left, const std::string& help)
    {
        out << "  " << left << std::string(left.size() < 22 ? 22 - left.size() : 1, ' ') << help << "\n";
    };
    if (caseOption_) line("-case DIR", "case directory (default: .)");
    if (parallel_) line("-parallel", "run in parallel (under mpirun)");
    for (const Option& o : options_)
    {
        line("-" + o.name + (o.takesValue ? " " + o.metavar : ""), o.help);
    }
    line("-help", "print this usage and exit");
    line("-version", "print the version and exit");
    if (!dictionaries_.empty())
    {
        out << "\nReads (relative to the case):\n";
        for (const std::string& d : dictionaries_) out << "  " << d << "\n";
        out << "  keywords: docs/dictionaries.md\n";
    }
    if (!examples_.empty())
    {
        out << "\nExamples:\n";
        for (const std::string& e : examples_) out << "  " << e << "\n";
    }
    return out.str();
}


ArgList::ArgList(const ArgSpec& spec, int argc, char** argv)
:
    spec_(spec)
{
    for (int i = 0; i < argc; ++i)
    {
        commandLine_ += (i ? " " : "") + std::string(argv[i]);
    }
    for (int i = 1; i < argc; ++i)
    {
        std::string arg = argv[i];
        if (arg.size() > 1 && arg[0] == '-' && !(arg[1] >= '0' && arg[1] <= '9') && arg[1] != '.')
        {
            std::string name = arg.substr(arg[1] == '-' ? 2 : 1);
            if (name == "help" || name == "h") { help_ = true; continue; }
            if (name == "version") { version_ = true; continue; }
            if (name == "case" && spec.caseOption_)
            {
                if (i + 1 >= argc) throw Error("option -case needs a directory");
                caseDir_ = argv[++i];
                continue;
            }
            if (name == "parallel" && spec.parallel_)
            {
                options_["parallel"] = "";
                continue;
            }
            const ArgSpec::Option* option = nullptr;
            for (const auto& o : spec.options_)
            {
                if (o.name == name) option = &o;
            }
            if (!option)
            {
                throw Error("unknown option '" + arg + "' (see " + spec.executable_ + " -help)");
            }
            if (option->takesValue)
            {
                if (i + 1 >= argc)
                {
                    throw Error("option -" + name + " needs a value " + option->metavar);
                }
                options_[name] = argv[++i];
            }
            else
            {
                options_[name] = "";
            }
        }
        else
        {
            arguments_.push_back(arg);
        }
    }
    const bool counted = spec.remaining_.first.empty() ? arguments_.size() == spec.arguments_.size()
                                                       : arguments_.size() >= spec.arguments_.size();
    if (!help_ && !version_ && !counted)
    {
        throw Error(spec.executable_ + " takes " + (spec.remaining_.first.empty() ? "" : "at least ")
                    + std::to_string(spec.arguments_.size())
                    + " argument(s), got " + std::to_string(arguments_.size())
                    + " (see " + spec.executable_ + " -help)");
    }
}

bool ArgList::found(const std::string& option) const
{
    return options_.count(option) > 0;
}

const std::string& ArgList::option(const std::string& option) const
{
    const auto it = options_.find(option);
    if (it == options_.end())
    {
        throw Error("option -" + option + " was not given");
    }
    return it->second;
}

std::string ArgList::optionOrDefault(const std::string& option, const std::string& deflt) const
{
    return found(option) ? options_.at(option) : deflt;
}

double ArgList::optionDouble(const std::string& name) const
{
    const std::string& text = option(name);
    try
    {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size()) return value;
    }
    catch (const std::exception&) {}
    throw Error("option -" + name + " expects a number, got '" + text + "'");
}

int ArgList::optionInt(const std::string& name) const
{
    const std::string& text = option(name);
    try
    {
        std::size_t used = 0;
        const int value = std::stoi(text, &used);
        if (used == text.size()) return value;
    }
    catch (const std::exception&) {}
    throw Error("option -" + name + " expects an integer, got '" + text + "'");
}

} // namespace gf
