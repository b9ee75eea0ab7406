#include "caseTree/Gnuplot.hpp"

#include "caseTree/CaseTree.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

namespace gf
{

namespace
{

std::string quoted(const fs::path& p)
{
    std::string s = "'";
    for (char c : p.string())
    {
        if (c == '\'')
        {
            s += "'\\''";
        }
        else
        {
            s += c;
        }
    }
    return s + "'";
}

//- Run a shell command; its combined output and exit status
int capture(const std::string& command, std::string& output)
{
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe)
    {
        output = "cannot start a shell";
        return -1;
    }
    std::array<char, 4096> buffer{};
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    {
        output.append(buffer.data(), n);
    }
    const int status = ::pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string firstErrorLine(const std::string& output)
{
    std::string line, last;
    std::size_t start = 0;
    while (start < output.size())
    {
        const std::size_t end = std::min(output.find('\n', start), output.size());
        line = output.substr(start, end - start);
        start = end + 1;
        if (line.find_first_not_of(" \t^") == std::string::npos)
        {
            continue;
        }
        if (line.find("error") != std::string::npos || line.find("rror:") != std::string::npos
         || line.find("line ") != std::string::npos)
        {
            return line;
        }
        last = line;
    }
    return last;
}

//- A copy of a script (a hidden temporary beside it) whose `set output` names are temporaries
struct DrawScript
{
    fs::path script;
    std::vector<std::pair<fs::path, fs::path>> outputs;   //!< (final, temporary)
};

DrawScript temporaryOutputs(const fs::path& script)
{
    static const std::regex output(R"(^(\s*set\s+(?:o|ou|out|outp|outpu|output)\s+['"])([^'"]+)(['"].*)$)");
    const fs::path dir = script.has_parent_path() ? script.parent_path() : fs::path(".");
    DrawScript d;
    d.script = temporaryPathFor(dir / script.filename());
    std::ifstream in(script);
    std::ostringstream text;
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
    {
        if (std::regex_match(line, m, output))
        {
            const fs::path name = m[2].str();
            const fs::path final = name.is_absolute() ? name : dir / name;
            const fs::path temp = temporaryPathFor(final);
            d.outputs.emplace_back(final, temp);
            // the temporary relative to the script's folder, where gnuplot runs
            line = m[1].str() + (name.is_absolute() ? temp : name.parent_path() / temp.filename()).string()
                 + m[3].str();
        }
        text << line << '\n';
    }
    atomicWriteText(d.script, text.str());
    return d;
}

} // namespace

std::vector<fs::path> gnuplotOutputs(const fs::path& script)
{
    std::vector<fs::path> outputs;
    std::ifstream in(script);
    static const std::regex output(R"(^\s*set\s+(?:o|ou|out|outp|outpu|output)\s+['"]([^'"]+)['"])");
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
    {
        if (std::regex_search(line, m, output))
        {
            outputs.emplace_back(m[1].str());
        }
    }
    return outputs;
}

bool haveGnuplot()
{
    std::string ignored;
    return capture("command -v gnuplot", ignored) == 0;
}

GnuplotRun runGnuplot(const fs::path& script)
{
    GnuplotRun r;
    if (!fs::is_regular_file(script))
    {
        r.message = "no gnuplot script " + script.string();
        return r;
    }
    if (!haveGnuplot())
    {
        r.message = "gnuplot is not installed: " + script.filename().string() + " not drawn (data are written; "
                    "install gnuplot-nox and run plotCase)";
        return r;
    }
    const fs::path dir = script.has_parent_path() ? script.parent_path() : fs::path(".");
    // gnuplot draws into temporaries (caseTree's names, removed as stale when this process is
    // killed), renamed when it succeeds: a killed or failed plot leaves the earlier PNG or none
    const DrawScript draw = temporaryOutputs(script);
    std::string output;
    const int status = capture("cd " + quoted(dir) + " && gnuplot " + quoted(draw.script.filename()) + " 2>&1",
                               output);
    std::error_code ec;
    fs::remove(draw.script, ec);
    // gnuplot's messages name the script it ran: the user's
    const std::string ran = draw.script.filename().string();
    for (std::size_t at = output.find(ran); at != std::string::npos; at = output.find(ran, at))
    {
        output.replace(at, ran.size(), script.filename().string());
    }
    for (const auto& [final, temp] : draw.outputs)
    {
        if (status == 0 && fs::exists(temp, ec))
        {
            fs::rename(temp, final, ec);
            if (!ec) r.images.push_back(final);
        }
        fs::remove(temp, ec);
    }
    r.ok = status == 0;
    if (!r.ok)
    {
        r.message = "gnuplot failed on " + script.string() + ": " + firstErrorLine(output);
    }
    return r;
}

std::vector<fs::path> findGnuplotScripts(const fs::path& dir)
{
    std::vector<fs::path> scripts;
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
    {
        return scripts;
    }
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
    {
        if (ec)
        {
            break;
        }
        const fs::path& p = it->path();
        if (it->is_regular_file() && p.extension() == ".gp" && p.filename().string().front() != '.')
        {
            scripts.push_back(p);
        }
    }
    std::sort(scripts.begin(), scripts.end());
    return scripts;
}

} // namespace gf
