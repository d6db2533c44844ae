#include "ReportFormat.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace osgrt::bench
{

Cell number(double value)
{
    if (!std::isfinite(value)) return {Cell::Undefined, std::string()};
    std::ostringstream out;
    out << std::setprecision(6) << value;
    return {Cell::Number, out.str()};
}

Cell text(const std::string& value)
{
    return {Cell::Text, value};
}

std::string jsonValue(const Cell& cell)
{
    return cell.kind == Cell::Text     ? jsonString(cell.text)
           : cell.kind == Cell::Number ? cell.text
                                       : std::string("null");
}

void writeJsonEnvironment(std::ostream& out, const EnvironmentFields& environment)
{
    out << "{\n  \"environment\": {";
    bool first = true;
    for (const auto& field : environment)
    {
        out << (first ? "\n" : ",\n") << "    " << jsonString(field.first) << ": "
            << jsonString(field.second);
        first = false;
    }
    out << "\n  }";
}

std::string csvField(const std::string& value)
{
    if (value.find_first_of(",\"\n") == std::string::npos) return value;
    std::string quoted = "\"";
    for (char c : value)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string jsonString(const std::string& value)
{
    std::string quoted = "\"";
    for (char c : value)
    {
        if (c == '"' || c == '\\')
            quoted += std::string("\\") + c;
        else if (static_cast<unsigned char>(c) < 0x20)
        {
            std::ostringstream escape;
            escape << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c);
            quoted += escape.str();
        }
        else
            quoted += c;
    }
    return quoted + "\"";
}

} // namespace osgrt::bench
