/*---------------------------------------------------------------------------*\
Description
    Whitespace-separated .dat tables with a '#' header naming columns and units,
    as OpenFOAM function objects write them, and a reader for the same format.

        # granularProfiles: DEM truth, view SV1
        # steadyWindow 1.25 4.25 [s]
        # z [m]   u [m/s]   T2D [m^2/s^2]
        1.0e-03   0.512     3.2e-04

    NaN is written as "nan" and read back as NaN (a bin with no data).

Usage
    gf::DatTable t({{"z", "m"}, {"u", "m/s"}});
    t.addComment("steadyWindow 1.25 4.25 [s]");
    t.addRow({z, u});
    t.write(path);                              // atomic
    gf::DatTable r = gf::DatTable::read(path);  // columns by name: r.column("u")
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gf
{

struct DatColumn
{
    std::string name;
    std::string units;   //!< "" for dimensionless or counts
};

class DatTable
{
public:
    DatTable() = default;
    explicit DatTable(std::vector<DatColumn> columns);

    void addComment(const std::string& line);
    void addRow(const std::vector<double>& values);

    const std::vector<DatColumn>& columns() const { return columns_; }
    const std::vector<std::string>& comments() const { return comments_; }
    std::size_t rows() const { return rows_.size(); }
    const std::vector<double>& row(std::size_t i) const { return rows_[i]; }
    //- Column by name; throws gf::Error naming the file and the missing column
    std::vector<double> column(const std::string& name) const;
    bool hasColumn(const std::string& name) const;
    //- Value of a "# key v1 v2 ..." comment line, or "" when absent
    std::string commentValue(const std::string& key) const;

    std::string str() const;
    void write(const std::filesystem::path& path) const;
    static DatTable read(const std::filesystem::path& path);

private:
    std::vector<DatColumn> columns_;
    std::vector<std::string> comments_;
    std::vector<std::vector<double>> rows_;
    std::string source_;
};

} // namespace gf
