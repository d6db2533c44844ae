// The pseudo-loader's text inputs: the option string (applyRaytraceOptions), the file name with
// parameters in it (splitFileNameParameters, looksLikeParameters), reflect= rules
// (parseReflectRule), floor= and the name glob. Nothing may crash, and:
// - parsing is deterministic and an accepted option string round-trips: its canonical spelling
//   (describeRaytraceOptions, what the tools print) parses to the same options;
// - a refusal always comes with a message;
// - a file name splits into exactly "model.parameters", the parameters looking like parameters;
// - matchesGlob agrees with an independent dynamic-programming matcher.

#include "FuzzCheck.h"

#include <collect/NameGlob.h>
#include <options/FileNameParameters.h>
#include <options/RaytraceOptions.h>
#include <options/ReflectRule.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace
{

bool sameOptions(const osgrt::RaytraceOptions& a, const osgrt::RaytraceOptions& b)
{
    if (a.depth != b.depth || a.mode != b.mode || a.method != b.method || a.accel != b.accel ||
        a.debug != b.debug || a.stats != b.stats || a.disabled != b.disabled ||
        a.floor.present != b.floor.present || a.floor.coefficient != b.floor.coefficient ||
        a.floor.pattern != b.floor.pattern || a.reflectRules.size() != b.reflectRules.size())
        return false;
    for (std::size_t i = 0; i < a.reflectRules.size(); ++i)
        if (a.reflectRules[i].nameGlob != b.reflectRules[i].nameGlob ||
            a.reflectRules[i].coefficient != b.reflectRules[i].coefficient)
            return false;
    return true;
}

void checkOptionString(const std::string& text)
{
    osgrt::RaytraceOptions first, second;
    std::string firstError, secondError;
    const bool accepted = osgrt::applyRaytraceOptions(text, first, firstError);
    const bool acceptedAgain = osgrt::applyRaytraceOptions(text, second, secondError);
    osgrt_fuzz::require(accepted == acceptedAgain && firstError == secondError,
                        "applyRaytraceOptions is deterministic");
    if (!accepted)
    {
        osgrt_fuzz::require(!firstError.empty(), "a refused option string has a message");
        return;
    }
    osgrt_fuzz::require(sameOptions(first, second), "applyRaytraceOptions is deterministic");
    osgrt_fuzz::require(first.depth >= osgrt::minimumDepth && first.depth <= osgrt::maximumDepth,
                        "accepted depth lies in range");
    for (const osgrt::ReflectRule& rule : first.reflectRules)
        osgrt_fuzz::require(!rule.nameGlob.empty() && rule.coefficient >= 0.0f &&
                                rule.coefficient <= 1.0f,
                            "accepted reflect= rule has a glob and a coefficient in [0,1]");
    osgrt_fuzz::require(!first.floor.present ||
                            (first.floor.coefficient >= 0.0f && first.floor.coefficient <= 1.0f),
                        "an accepted floor= has a coefficient in [0,1]");

    const std::string canonical = osgrt::describeRaytraceOptions(first);
    osgrt::RaytraceOptions reparsed;
    std::string reparseError;
    osgrt_fuzz::require(osgrt::applyRaytraceOptions(canonical, reparsed, reparseError),
                        "the canonical spelling of accepted options is accepted: " + canonical +
                            " (" + reparseError + ")");
    osgrt_fuzz::require(sameOptions(first, reparsed),
                        "accepted options round-trip through " + canonical);
}

void checkFileName(const std::string& name)
{
    std::string model, parameters;
    if (osgrt::splitFileNameParameters(name, model, parameters))
    {
        osgrt_fuzz::require(model + "." + parameters == name, "model.parameters is the name");
        osgrt_fuzz::require(osgrt::looksLikeParameters(parameters),
                            "split-off parameters look like parameters");
    }
    else
        osgrt_fuzz::require(model == name && parameters.empty(),
                            "a name without parameters is the model file");
}

void checkReflectRule(const std::string& text)
{
    osgrt::ReflectRule rule;
    std::string error;
    if (osgrt::parseReflectRule(text, rule, error))
    {
        osgrt_fuzz::require(!rule.nameGlob.empty() && rule.coefficient >= 0.0f &&
                                rule.coefficient <= 1.0f,
                            "accepted reflect= rule has a glob and a coefficient in [0,1]");
        osgrt_fuzz::require(text.compare(0, rule.nameGlob.size(), rule.nameGlob) == 0,
                            "the glob is the text before the coefficient");
    }
    else
        osgrt_fuzz::require(!error.empty(), "a refused reflect= rule has a message");
}

/// Whole-string glob match by dynamic programming over (glob prefix, name prefix): independent
/// of NameGlob.cpp's greedy backtracking.
bool referenceGlobMatch(const std::string& glob, const std::string& name)
{
    std::vector<std::vector<bool>> matches(glob.size() + 1,
                                           std::vector<bool>(name.size() + 1, false));
    matches[0][0] = true;
    for (std::size_t g = 1; g <= glob.size(); ++g)
        for (std::size_t n = 0; n <= name.size(); ++n)
        {
            const char c = glob[g - 1];
            if (c == '*')
                matches[g][n] = matches[g - 1][n] || (n > 0 && matches[g][n - 1]);
            else if (n > 0)
                matches[g][n] = matches[g - 1][n - 1] && (c == '?' || c == name[n - 1]);
        }
    return matches[glob.size()][name.size()];
}

void checkGlob(const std::string& text)
{
    // The first newline separates glob and name; long inputs keep the reference cheap.
    const std::string::size_type split = text.find('\n');
    if (split == std::string::npos) return;
    const std::string glob = text.substr(0, std::min<std::size_t>(split, 200));
    const std::string name = text.substr(split + 1, 200);
    osgrt_fuzz::require(osgrt::matchesGlob(glob, name) == referenceGlobMatch(glob, name),
                        "matchesGlob('" + glob + "', '" + name + "') agrees with the reference");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    checkOptionString(text);
    checkFileName(text);
    checkReflectRule(text);
    checkGlob(text);
    return 0;
}
