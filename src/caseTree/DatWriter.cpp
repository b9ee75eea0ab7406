#include "caseTree/DatWriter.hpp"

#include "caseDict/Error.hpp"
#include "caseTree/CaseTree.hpp"

#include <cctype>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace gf
{

namespace
{

//- "name [units] name [units with spaces] name" -> columns
std::vector<DatColumn> parseColumnHeader(const std::string& line)
{
    std::vector<DatColumn> columns;
    std::size_t i = 0;
    const auto skipSpace = [&] { while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i; };
    while (true)
    {
        skipSpace();
        if (i >= line.size()) break;
        std::size_t j = i;
        while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j])) && line[j] != '[') ++j;
        DatColumn column{line.substr(i, j - i), ""};
        i = j;
        skipSpace();
        if (i < line.size() && line[i] == '[')
        {
            const std::size_t close = line.find(']', i);
            const std::size_t end = close == std::string::npos ? line.size() : close;
            column.units = line.substr(i + 1, end - i - 1);
            i = close == std::string::npos ? line.size() : close + 1;
        }
        if (!column.name.empty()) columns.push_back(column);
    }
    return columns;
}

} // namespace


DatTable::DatTable(std::vector<DatColumn> columns)
:
    columns_(std::move(columns))
{}

void DatTable::addComment(const std::string& line)
{
    comments_.push_back(line);
}

void DatTable::addRow(const std::vector<double>& values)
{
    if (values.size() != columns_.size())
    {
        throw Error("row of " + std::to_string(values.size()) + " values for a table of "
                    + std::to_string(columns_.size()) + " columns");
    }
    rows_.push_back(values);
}

bool DatTable::hasColumn(const std::string& name) const
{
    for (const DatColumn& c : columns_)
    {
        if (c.name == name) return true;
    }
    return false;
}

std::vector<double> DatTable::column(const std::string& name) const
{
    for (std::size_t k = 0; k < columns_.size(); ++k)
    {
        if (columns_[k].name == name)
        {
            std::vector<double> values;
            values.reserve(rows_.size());
            for (const auto& row : rows_) values.push_back(row[k]);
            return values;
        }
    }
    std::string names;
    for (const DatColumn& c : columns_) names += (names.empty() ? "" : ", ") + c.name;
    throw Error("table has no column '" + name + "' (columns: " + names + ")").at(source_);
}

std::string DatTable::commentValue(const std::string& key) const
{
    for (const std::string& c : comments_)
    {
        if (c.rfind(key + " ", 0) == 0) return c.substr(key.size() + 1);
    }
    return "";
}

std::string DatTable::str() const
{
    std::ostringstream out;
    for (const std::string& c : comments_) out << "# " << c << "\n";
    out << "#";
    for (const DatColumn& c : columns_)
    {
        out << ' ' << c.name << " [" << c.units << "]";
    }
    out << "\n";
    out << std::setprecision(12);   // times of ~10 s at 18 kHz need more than 8 digits
    for (const auto& row : rows_)
    {
        for (std::size_t k = 0; k < row.size(); ++k)
        {
            if (k) out << ' ';
            if (std::isnan(row[k])) out << "nan";
            else out << row[k];
        }
        out << "\n";
    }
    return out.str();
}

void DatTable::write(const std::filesystem::path& path) const
{
    atomicWriteText(path, str());
}

DatTable DatTable::read(const std::filesystem::path& path)
{
    const std::string text = readTextFile(path);
    std::istringstream in(text);
    std::string line;
    std::vector<std::string> headerLines;
    DatTable table;
    table.source_ = path.string();
    int lineNo = 0;
    bool haveColumns = false;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (line.empty()) continue;
        if (line[0] == '#')
        {
            headerLines.push_back(line.substr(line.size() > 1 && line[1] == ' ' ? 2 : 1));
            continue;
        }
        if (!haveColumns)
        {
            if (headerLines.empty())
            {
                throw Error("table has no '#' header naming its columns").at(path.string(), lineNo);
            }
            // the last header line names the columns: "name [units] name [units] ..."
            table.columns_ = parseColumnHeader(headerLines.back());
            headerLines.pop_back();
            table.comments_ = headerLines;
            haveColumns = true;
        }
        std::istringstream values(line);
        std::vector<double> row;
        std::string token;
        while (values >> token)
        {
            if (token == "nan" || token == "NaN" || token == "-nan")
            {
                row.push_back(std::numeric_limits<double>::quiet_NaN());
                continue;
            }
            try
            {
                std::size_t used = 0;
                row.push_back(std::stod(token, &used));
                if (used != token.size()) throw std::invalid_argument(token);
            }
            catch (const std::exception&)
            {
                throw Error("'" + token + "' is not a number").at(path.string(), lineNo);
            }
        }
        if (row.size() != table.columns_.size())
        {
            throw Error("row has " + std::to_string(row.size()) + " values but the header names "
                        + std::to_string(table.columns_.size()) + " columns").at(path.string(), lineNo);
        }
        table.rows_.push_back(row);
    }
    if (!haveColumns && !headerLines.empty())
    {
        // header only, no rows
        table.columns_ = parseColumnHeader(headerLines.back());
        headerLines.pop_back();
        table.comments_ = headerLines;
    }
    return table;
}

} // namespace gf
