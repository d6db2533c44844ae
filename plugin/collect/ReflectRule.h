#ifndef OSGRT_COLLECT_REFLECTRULE_H
#define OSGRT_COLLECT_REFLECTRULE_H

#include <string>
#include <vector>

namespace osgrt
{

/// One `reflect=NAME_GLOB:COEF` option: every node or drawable whose name matches the glob gets
/// the coefficient as if it carried ReflectionCoefficient user data.
struct ReflectRule
{
    std::string nameGlob;
    float coefficient = 0.0f;
};

/// Parses the text after "reflect=". The coefficient follows the last ':' (so a glob may itself
/// contain ':'), must be a plain decimal number (no trailing characters, no nan/inf) and lie in
/// [0,1]. On failure returns false and sets `error` to a message naming the whole option, e.g.
/// "reflect=foo: expected NAME_GLOB:COEF with COEF in [0,1] (no ':' before COEF)".
bool parseReflectRule(const std::string& text, ReflectRule& rule, std::string& error);

/// Collects the rules of every whitespace-separated "reflect=" token of an osgDB option string
/// (other tokens belong to other options and are ignored), in order: later rules win.
/// Returns false with `error` set at the first malformed rule; `rules` then holds the rules
/// parsed before it.
bool parseReflectOptions(const std::string& optionString, std::vector<ReflectRule>& rules,
                         std::string& error);

} // namespace osgrt

#endif
