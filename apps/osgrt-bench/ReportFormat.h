#ifndef OSGRT_BENCH_REPORTFORMAT_H
#define OSGRT_BENCH_REPORTFORMAT_H

#include <string>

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

} // namespace osgrt::bench

#endif
