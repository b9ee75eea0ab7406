#include "caseTree/Gnuplot.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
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
    const auto started = fs::file_time_type::clock::now() - std::chrono::seconds(1);
    std::string output;
    const int status = capture("cd " + quoted(dir) + " && gnuplot " + quoted(script.filename()) + " 2>&1", output);
    for (const fs::path& name : gnuplotOutputs(script))
    {
        const fs::path file = name.is_absolute() ? name : dir / name;
        std::error_code ec;
        if (fs::exists(file, ec) && fs::last_write_time(file, ec) >= started)
        {
            r.images.push_back(file);
        }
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
