#include "options/ReflectRule.h"

#include "options/Coefficient.h"

namespace osgrt
{

namespace
{

const char* const optionPrefix = "reflect=";

std::string failure(const std::string& text, const std::string& reason)
{
    return std::string(optionPrefix) + text + ": expected NAME_GLOB:COEF with COEF in [0,1] (" +
           reason + ")";
}

} // namespace

bool parseReflectRule(const std::string& text, ReflectRule& rule, std::string& error)
{
    const std::size_t colon = text.rfind(':');
    if (colon == std::string::npos)
    {
        error = failure(text, "no ':' before COEF");
        return false;
    }
    const std::string glob = text.substr(0, colon);
    const std::string number = text.substr(colon + 1);
    if (glob.empty())
    {
        error = failure(text, "empty NAME_GLOB");
        return false;
    }
    if (number.empty())
    {
        error = failure(text, "empty COEF");
        return false;
    }

    float value = 0.0f;
    std::string reason;
    if (!parseCoefficient(number, value, reason))
    {
        error = failure(text, reason);
        return false;
    }

    rule.nameGlob = glob;
    rule.coefficient = value;
    return true;
}

} // namespace osgrt
