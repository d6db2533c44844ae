#include "options/Coefficient.h"

#include <charconv>
#include <cmath>

namespace osgrt
{

bool parseCoefficient(const std::string& number, float& value, std::string& reason)
{
    // std::from_chars is locale-independent (strtod would read "0,5" under a German locale) and
    // reports where it stopped, so "0.5x" is rejected rather than read as 0.5.
    double parsed = 0.0;
    const char* begin = number.data();
    const char* end = begin + number.size();
    const std::from_chars_result result = std::from_chars(begin, end, parsed);
    if (result.ec != std::errc() || result.ptr != end)
    {
        reason = "COEF '" + number + "' is not a number";
        return false;
    }
    if (!std::isfinite(parsed) || parsed < 0.0 || parsed > 1.0)
    {
        reason = "COEF " + number + " is outside [0,1]";
        return false;
    }
    value = static_cast<float>(parsed);
    return true;
}

std::string coefficientText(float value)
{
    // The float's own shortest ("0.9"), unless the double rounding on the way back would change
    // it; then the shortest of its exact double value, which reads back exactly.
    char number[64];
    std::to_chars_result written = std::to_chars(number, number + sizeof(number), value);
    double back = 0.0;
    std::from_chars(number, written.ptr, back);
    if (float(back) != value)
        written = std::to_chars(number, number + sizeof(number), double(value));
    return std::string(number, written.ptr);
}

} // namespace osgrt
