#ifndef OSGRT_BENCH_REPORTFORMAT_H
#define OSGRT_BENCH_REPORTFORMAT_H

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace osgrt::bench
{

/// A cell is text (quoted in JSON), a number, or a number that is undefined (a ratio over
/// zero): "nan" in CSV, null in JSON, which has no NaN.
struct Cell
{
    enum Kind
    {
        Text,
        Number,
        Undefined
    };
    Kind kind;
    std::string text;

    std::string csv() const { return kind == Undefined ? std::string("nan") : text; }
};

Cell number(double value);
Cell text(const std::string& value);
/// The cell as a JSON value.
std::string jsonValue(const Cell& cell);

/// A CSV field, quoted when it holds a comma, a quote or a newline.
std::string csvField(const std::string& value);
/// A JSON string literal.
std::string jsonString(const std::string& value);

/// One column of a report: its CSV header and JSON key, and its cell for a row.
template <class Row> struct ReportColumn
{
    const char* name;
    std::function<Cell(const Row&)> value;
};

/// Fields recorded once per run (machine, GL strings), as name and text.
using EnvironmentFields = std::vector<std::pair<const char*, std::string>>;

/// The CSV: a header line, then one line per row; the environment fields close every line.
template <class Row>
void writeCsvTable(std::ostream& out, const std::vector<ReportColumn<Row>>& columns,
                   const std::vector<Row>& rows, const EnvironmentFields& environment)
{
    std::string header;
    for (const ReportColumn<Row>& column : columns)
        header += (header.empty() ? "" : ",") + std::string(column.name);
    for (const auto& field : environment)
        header += std::string(",") + field.first;
    out << header << "\n";
    for (const Row& row : rows)
    {
        std::string line;
        for (const ReportColumn<Row>& column : columns)
            line += (line.empty() ? "" : ",") + csvField(column.value(row).csv());
        for (const auto& field : environment)
            line += "," + csvField(field.second);
        out << line << "\n";
    }
}

/// `{` and the "environment" object of a JSON report, up to its closing brace.
void writeJsonEnvironment(std::ostream& out, const EnvironmentFields& environment);

/// The rows of a JSON report as an array of objects keyed by the column names, one per line.
template <class Row>
void writeJsonRows(std::ostream& out, const std::vector<ReportColumn<Row>>& columns,
                   const std::vector<Row>& rows)
{
    out << "[";
    for (std::size_t r = 0; r < rows.size(); ++r)
    {
        out << (r ? ",\n" : "\n") << "    {";
        bool firstCell = true;
        for (const ReportColumn<Row>& column : columns)
        {
            out << (firstCell ? "" : ", ") << jsonString(column.name) << ": "
                << jsonValue(column.value(rows[r]));
            firstCell = false;
        }
        out << "}";
    }
    out << "\n  ]";
}

} // namespace osgrt::bench

#endif
