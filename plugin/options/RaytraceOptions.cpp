#include "options/RaytraceOptions.h"

#include "options/Coefficient.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <iterator>

namespace osgrt
{
namespace
{

/// Splits at whitespace and commas: osgDB option strings separate options by spaces, and the
/// file-name form `model.osgt.depth=2,mode=shader-all.raytrace` by commas. So a reflect= glob
/// cannot contain either; parseReflectRule() sees one token's value.
std::vector<std::string> tokens(const std::string& text)
{
    std::vector<std::string> result;
    std::string current;
    for (char c : text)
    {
        if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r')
        {
            if (!current.empty()) result.push_back(current);
            current.clear();
        }
        else
            current += c;
    }
    if (!current.empty()) result.push_back(current);
    return result;
}

/// The tables below hold one entry per value in OptionValues.def order, the enumerators' order:
/// entry shaderCode(value) is the value's own.
struct MethodEntry
{
    const char* name;
    const char* glslFunction;
    bool readsRows;
    bool watertight;
};

const MethodEntry methodEntries[] = {
#define OSGRT_INTERSECTION_METHOD(enumerator, name, glslFunction, readsRows, watertight)           \
    {name, #glslFunction, readsRows, watertight},
#include "options/OptionValues.def"
};

const char* const renderModeNames[] = {
#define OSGRT_RENDER_MODE(enumerator, name) name,
#include "options/OptionValues.def"
};

const char* const accelerationNames[] = {
#define OSGRT_ACCELERATION_STRUCTURE(enumerator, name) name,
#include "options/OptionValues.def"
};

const char* const debugOutputNames[] = {
#define OSGRT_DEBUG_OUTPUT(enumerator, name) name,
#include "options/OptionValues.def"
};

const char* const tracerSpeedUpNames[] = {
#define OSGRT_TRACER_SPEEDUP(enumerator, name) name,
#include "options/OptionValues.def"
};

const char* const floorPatternNames[] = {
#define OSGRT_FLOOR_PATTERN(enumerator, name) name,
#include "options/OptionValues.def"
};

const char* const textureLodNames[] = {
#define OSGRT_TEXTURE_LOD(enumerator, name) name,
#include "options/OptionValues.def"
};

template <typename Value, std::size_t count>
const char* nameIn(const char* const (&names)[count], Value value)
{
    const std::size_t at = std::size_t(shaderCode(value));
    return at < count ? names[at] : "";
}

template <typename Value>
std::string join(const std::vector<Value>& values, const char* (*name)(Value),
                 const std::string& separator)
{
    std::string text;
    for (Value value : values)
        text += (text.empty() ? "" : separator) + std::string(name(value));
    return text;
}

/// Sets `value` to the entry of `values` named `text`; false when none is.
template <typename Value>
bool findNamed(const std::vector<Value>& values, const char* (*name)(Value),
               const std::string& text, Value& value)
{
    for (Value candidate : values)
        if (text == name(candidate))
        {
            value = candidate;
            return true;
        }
    return false;
}

bool parseDepth(const std::string& value, int& depth)
{
    if (value.empty()) return false;
    errno = 0;
    char* end = nullptr;
    long parsed = std::strtol(value.c_str(), &end, 10);
    if (errno != 0 || *end != '\0') return false;
    if (parsed < minimumDepth || parsed > maximumDepth) return false;
    depth = int(parsed);
    return true;
}

/// The text after "floor=": "off", or COEF with an optional ":PATTERN". On failure `reason` says
/// what is wrong with it.
bool parseFloor(const std::string& value, FloorOption& floor, std::string& reason)
{
    if (value == "off")
    {
        floor = FloorOption();
        return true;
    }
    const std::string::size_type colon = value.find(':');
    const std::string number = value.substr(0, colon);
    FloorOption parsed;
    parsed.present = true;
    if (number.empty())
    {
        reason = "empty COEF";
        return false;
    }
    if (!parseCoefficient(number, parsed.coefficient, reason)) return false;
    if (colon != std::string::npos)
    {
        const std::string pattern = value.substr(colon + 1);
        if (!findNamed(allFloorPatterns(), floorPatternName, pattern, parsed.pattern))
        {
            reason =
                "PATTERN '" + pattern + "' is not one of " + joinedNames(allFloorPatterns(), "|");
            return false;
        }
    }
    floor = parsed;
    return true;
}

} // namespace

const char* renderModeName(RenderMode mode)
{
    return nameIn(renderModeNames, mode);
}

const char* intersectionMethodName(IntersectionMethod method)
{
    const std::size_t at = std::size_t(shaderCode(method));
    return at < std::size(methodEntries) ? methodEntries[at].name : "";
}

const char* debugOutputName(DebugOutput output)
{
    return nameIn(debugOutputNames, output);
}

const char* accelerationStructureName(AccelerationStructure accel)
{
    return nameIn(accelerationNames, accel);
}

const char* tracerSpeedUpName(TracerSpeedUp speedUp)
{
    // Not a uniform's code: only its position in the table.
    const std::size_t at = std::size_t(speedUp);
    return at < std::size(tracerSpeedUpNames) ? tracerSpeedUpNames[at] : "";
}

const char* floorPatternName(FloorPattern pattern)
{
    const std::size_t at = std::size_t(pattern);
    return at < std::size(floorPatternNames) ? floorPatternNames[at] : "";
}

const char* textureLodName(TextureLod lod)
{
    const std::size_t at = std::size_t(lod);
    return at < std::size(textureLodNames) ? textureLodNames[at] : "";
}

const std::vector<TextureLod>& allTextureLods()
{
    static const std::vector<TextureLod> lods = {
#define OSGRT_TEXTURE_LOD(enumerator, name) TextureLod::enumerator,
#include "options/OptionValues.def"
    };
    return lods;
}

std::string joinedNames(const std::vector<TextureLod>& values, const std::string& separator)
{
    return join(values, textureLodName, separator);
}

const std::vector<RenderMode>& allRenderModes()
{
    static const std::vector<RenderMode> modes = {
#define OSGRT_RENDER_MODE(enumerator, name) RenderMode::enumerator,
#include "options/OptionValues.def"
    };
    return modes;
}

const std::vector<IntersectionMethod>& allIntersectionMethods()
{
    static const std::vector<IntersectionMethod> methods = {
#define OSGRT_INTERSECTION_METHOD(enumerator, name, glslFunction, readsRows, watertight)           \
    IntersectionMethod::enumerator,
#include "options/OptionValues.def"
    };
    return methods;
}

const std::vector<AccelerationStructure>& allAccelerationStructures()
{
    static const std::vector<AccelerationStructure> structures = {
#define OSGRT_ACCELERATION_STRUCTURE(enumerator, name) AccelerationStructure::enumerator,
#include "options/OptionValues.def"
    };
    return structures;
}

const std::vector<DebugOutput>& allDebugOutputs()
{
    static const std::vector<DebugOutput> outputs = {
#define OSGRT_DEBUG_OUTPUT(enumerator, name) DebugOutput::enumerator,
#include "options/OptionValues.def"
    };
    return outputs;
}

const std::vector<TracerSpeedUp>& allTracerSpeedUps()
{
    static const std::vector<TracerSpeedUp> speedUps = {
#define OSGRT_TRACER_SPEEDUP(enumerator, name) TracerSpeedUp::enumerator,
#include "options/OptionValues.def"
    };
    return speedUps;
}

const std::vector<FloorPattern>& allFloorPatterns()
{
    static const std::vector<FloorPattern> patterns = {
#define OSGRT_FLOOR_PATTERN(enumerator, name) FloorPattern::enumerator,
#include "options/OptionValues.def"
    };
    return patterns;
}

std::string joinedNames(const std::vector<RenderMode>& values, const std::string& separator)
{
    return join(values, renderModeName, separator);
}

std::string joinedNames(const std::vector<IntersectionMethod>& values, const std::string& separator)
{
    return join(values, intersectionMethodName, separator);
}

std::string joinedNames(const std::vector<AccelerationStructure>& values,
                        const std::string& separator)
{
    return join(values, accelerationStructureName, separator);
}

std::string joinedNames(const std::vector<DebugOutput>& values, const std::string& separator)
{
    return join(values, debugOutputName, separator);
}

std::string joinedNames(const std::vector<TracerSpeedUp>& values, const std::string& separator)
{
    return join(values, tracerSpeedUpName, separator);
}

std::string joinedNames(const std::vector<FloorPattern>& values, const std::string& separator)
{
    return join(values, floorPatternName, separator);
}

const char* intersectionGlslFunction(IntersectionMethod method)
{
    const std::size_t at = std::size_t(shaderCode(method));
    return at < std::size(methodEntries) ? methodEntries[at].glslFunction : "";
}

bool readsPrecomputedRows(IntersectionMethod method)
{
    const std::size_t at = std::size_t(shaderCode(method));
    return at < std::size(methodEntries) && methodEntries[at].readsRows;
}

bool isDisabled(const RaytraceOptions& options, TracerSpeedUp speedUp)
{
    return std::find(options.disabled.begin(), options.disabled.end(), speedUp) !=
           options.disabled.end();
}

bool guaranteesWatertightness(IntersectionMethod method)
{
    const std::size_t at = std::size_t(shaderCode(method));
    return at < std::size(methodEntries) && methodEntries[at].watertight;
}

std::vector<IntersectionMethod> methodsSharingPackedData(IntersectionMethod method)
{
    std::vector<IntersectionMethod> methods;
    for (IntersectionMethod candidate : allIntersectionMethods())
        if (readsPrecomputedRows(candidate) == readsPrecomputedRows(method))
            methods.push_back(candidate);
    return methods;
}

bool applyRaytraceOptions(const std::string& text, RaytraceOptions& options, std::string& error)
{
    const std::string modes = joinedNames(allRenderModes(), "|");
    const std::string methods = joinedNames(allIntersectionMethods(), "|");
    const std::string accels = joinedNames(allAccelerationStructures(), "|");
    const std::string outputs = joinedNames(allDebugOutputs(), "|");
    const std::string speedUps = joinedNames(allTracerSpeedUps(), "|");
    const std::string floorForms = "COEF[:" + joinedNames(allFloorPatterns(), "|") + "]|off";
    const std::string lods = joinedNames(allTextureLods(), "|");
    const std::string accepted =
        "accepted: depth=" + std::to_string(minimumDepth) + ".." + std::to_string(maximumDepth) +
        ", mode=" + modes + ", method=" + methods + ", accel=" + accels +
        ", reflect=NAME_GLOB:COEF, debug=" + outputs + ", disable=" + speedUps +
        ", floor=" + floorForms + ", lod=" + lods + ", stats";
    for (const std::string& token : tokens(text))
    {
        if (token == "stats")
        {
            options.stats = true;
            continue;
        }
        std::string::size_type equals = token.find('=');
        std::string key = token.substr(0, equals);
        std::string value = equals == std::string::npos ? std::string() : token.substr(equals + 1);
        const std::string bad = "raytrace option '" + token + "': ";
        if (equals == std::string::npos)
        {
            error = "unknown raytrace option '" + token + "' (" + accepted + ")";
            return false;
        }
        if (key == "depth")
        {
            if (!parseDepth(value, options.depth))
            {
                error = bad + "depth must be an integer in " + std::to_string(minimumDepth) + ".." +
                        std::to_string(maximumDepth);
                return false;
            }
        }
        else if (key == "mode")
        {
            if (!findNamed(allRenderModes(), renderModeName, value, options.mode))
            {
                error = bad + "mode must be one of " + modes;
                return false;
            }
        }
        else if (key == "method")
        {
            if (!findNamed(allIntersectionMethods(), intersectionMethodName, value, options.method))
            {
                error = bad + "method must be one of " + methods;
                return false;
            }
        }
        else if (key == "debug")
        {
            if (!findNamed(allDebugOutputs(), debugOutputName, value, options.debug))
            {
                error = bad + "debug must be one of " + outputs;
                return false;
            }
        }
        else if (key == "accel")
        {
            if (!findNamed(allAccelerationStructures(), accelerationStructureName, value,
                           options.accel))
            {
                error = bad + "accel must be one of " + accels;
                return false;
            }
        }
        else if (key == "disable")
        {
            TracerSpeedUp speedUp;
            if (!findNamed(allTracerSpeedUps(), tracerSpeedUpName, value, speedUp))
            {
                error = bad + "disable must name one of " + speedUps;
                return false;
            }
            // Kept once each and in table order, so that equal settings describe alike.
            std::vector<TracerSpeedUp>& disabled = options.disabled;
            if (std::find(disabled.begin(), disabled.end(), speedUp) == disabled.end())
            {
                disabled.push_back(speedUp);
                std::sort(disabled.begin(), disabled.end());
            }
        }
        else if (key == "lod")
        {
            if (!findNamed(allTextureLods(), textureLodName, value, options.lod))
            {
                error = bad + "lod must be one of " + lods;
                return false;
            }
        }
        else if (key == "floor")
        {
            std::string reason;
            if (!parseFloor(value, options.floor, reason))
            {
                error =
                    bad + "floor must be " + floorForms + " with COEF in [0,1] (" + reason + ")";
                return false;
            }
        }
        else if (key == "reflect")
        {
            ReflectRule rule;
            std::string ruleError;
            if (!parseReflectRule(value, rule, ruleError))
            {
                error = "raytrace option: " + ruleError;
                return false;
            }
            options.reflectRules.push_back(rule);
        }
        else
        {
            error = "unknown raytrace option '" + token + "' (" + accepted + ")";
            return false;
        }
    }
    return true;
}

std::string describeRaytraceOptions(const RaytraceOptions& options)
{
    std::string text =
        "depth=" + std::to_string(options.depth) + " mode=" + renderModeName(options.mode) +
        " method=" + intersectionMethodName(options.method) +
        " accel=" + accelerationStructureName(options.accel) +
        " debug=" + debugOutputName(options.debug) + " lod=" + textureLodName(options.lod);
    for (TracerSpeedUp speedUp : options.disabled)
        text += std::string(" disable=") + tracerSpeedUpName(speedUp);
    for (const ReflectRule& rule : options.reflectRules)
        text += " reflect=" + rule.nameGlob + ":" + coefficientText(rule.coefficient);
    if (options.floor.present)
    {
        text += " floor=" + coefficientText(options.floor.coefficient);
        if (options.floor.pattern != FloorPattern::Checker)
            text += std::string(":") + floorPatternName(options.floor.pattern);
    }
    if (options.stats) text += " stats";
    return text;
}

bool looksLikeParameters(const std::string& text)
{
    std::vector<std::string> items = tokens(text);
    if (items.empty()) return false;
    for (const std::string& item : items)
    {
        if (item == "stats") continue;
        // A key is a plain word: "osgt.depth=2" is an extension followed by parameters.
        std::string::size_type equals = item.find('=');
        if (equals == std::string::npos || equals == 0) return false;
        for (std::string::size_type i = 0; i < equals; ++i)
            if (!std::isalpha(static_cast<unsigned char>(item[i])) && item[i] != '_') return false;
    }
    return true;
}

} // namespace osgrt
