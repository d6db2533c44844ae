#ifndef OSGRT_OPTIONS_RAYTRACEOPTIONS_H
#define OSGRT_OPTIONS_RAYTRACEOPTIONS_H

#include "options/ReflectRule.h"

#include <string>
#include <vector>

namespace osgrt
{

// The enumerations and their option values are listed once, in options/OptionValues.def, which
// also says what each value does; an enumerator's underlying value is its position there, the
// code its uniform carries to the shaders (shaderCode()).

/// Lighting by the fixed pipeline or the shader, the shader on mirrors only or on all objects.
enum class RenderMode
{
#define OSGRT_RENDER_MODE(enumerator, name) enumerator,
#include "options/OptionValues.def"
};

/// The ray/triangle tests of shaders/intersection.glsl.
enum class IntersectionMethod
{
#define OSGRT_INTERSECTION_METHOD(enumerator, name, glslFunction, readsRows, watertight) enumerator,
#include "options/OptionValues.def"
};

/// How a reflected ray finds its closest hit (shaders/scene_trace.glsl).
enum class AccelerationStructure
{
#define OSGRT_ACCELERATION_STRUCTURE(enumerator, name) enumerator,
#include "options/OptionValues.def"
};

/// What pass 2 writes: the reflection (Off), or per mirror pixel a description of its first
/// reflection ray for checking other tracers against the GPU (shaders/debug_output.glsl).
enum class DebugOutput
{
#define OSGRT_DEBUG_OUTPUT(enumerator, name) enumerator,
#include "options/OptionValues.def"
};

/// A speed-up of the tracer that `disable=` can switch off, to measure it (OptionValues.def).
enum class TracerSpeedUp
{
#define OSGRT_TRACER_SPEEDUP(enumerator, name) enumerator,
#include "options/OptionValues.def"
};

/// The surface of the ground plane floor= adds (OptionValues.def, floor/GroundPlane.h).
enum class FloorPattern
{
#define OSGRT_FLOOR_PATTERN(enumerator, name) enumerator,
#include "options/OptionValues.def"
};

/// `floor=COEF[:PATTERN]`: a reflective ground plane under the model's bounding box, which the
/// loader adds to the model before stage 1 (floor/GroundPlane.h) and osgrt-reference adds to the
/// scene it traces. `floor=off` (the default) adds none; `floor=0` adds one that reflects nothing.
struct FloorOption
{
    bool present = false;
    /// Its ReflectionCoefficient, in [0,1].
    float coefficient = 0.0f;
    FloorPattern pattern = FloorPattern::Checker;
};

/// How reflected rays pick the texture level they sample (lod=).
enum class TextureLod
{
#define OSGRT_TEXTURE_LOD(enumerator, name) enumerator,
#include "options/OptionValues.def"
};

/// Everything the pseudo-loader accepts, with its defaults.
struct RaytraceOptions
{
    /// Reflection bounces (docs/shading-model.md §5: 0 shows no reflections).
    int depth = 4;
    RenderMode mode = RenderMode::FixedReflective;
    /// Watertight: the one test under which no ray slips between two triangles sharing an edge
    /// (plugin/options/README.md).
    IntersectionMethod method = IntersectionMethod::Watertight;
    AccelerationStructure accel = AccelerationStructure::Bvh;
    std::vector<ReflectRule> reflectRules;
    /// Print the packing statistics (PackStats::report), one notice per line, stage "pack".
    bool stats = false;
    DebugOutput debug = DebugOutput::Off;
    /// Speed-ups compiled out (disable=), each once, in allTracerSpeedUps() order.
    std::vector<TracerSpeedUp> disabled;
    FloorOption floor;
    /// Off until the ray cones are measured against the 64-spp references (issue 16).
    TextureLod lod = TextureLod::Off;
};

constexpr int minimumDepth = 0;
/// The bound of the shader's bounce loop, which GLSL needs constant: OSGRT_MAX_BOUNCES in the
/// generated shared_values.glsl (options/SharedGlslConstants.h).
constexpr int maximumDepth = 8;

/// The option values (OptionValues.def), for parsing, supportsOption() and messages.
const char* renderModeName(RenderMode mode);
const char* intersectionMethodName(IntersectionMethod method);
const char* debugOutputName(DebugOutput output);
const char* accelerationStructureName(AccelerationStructure accel);
const char* tracerSpeedUpName(TracerSpeedUp speedUp);
const char* textureLodName(TextureLod lod);
const char* floorPatternName(FloorPattern pattern);
/// Every value, in OptionValues.def order: the runtime keys cycle modes and methods in it.
const std::vector<RenderMode>& allRenderModes();
const std::vector<IntersectionMethod>& allIntersectionMethods();
const std::vector<AccelerationStructure>& allAccelerationStructures();
const std::vector<DebugOutput>& allDebugOutputs();
const std::vector<TracerSpeedUp>& allTracerSpeedUps();
const std::vector<FloorPattern>& allFloorPatterns();
const std::vector<TextureLod>& allTextureLods();
/// The values joined by `separator`, e.g. "bvh|spheres" or "bvh, spheres".
std::string joinedNames(const std::vector<RenderMode>& values, const std::string& separator);
std::string joinedNames(const std::vector<IntersectionMethod>& values,
                        const std::string& separator);
std::string joinedNames(const std::vector<AccelerationStructure>& values,
                        const std::string& separator);
std::string joinedNames(const std::vector<DebugOutput>& values, const std::string& separator);
std::string joinedNames(const std::vector<TracerSpeedUp>& values, const std::string& separator);
std::string joinedNames(const std::vector<FloorPattern>& values, const std::string& separator);
std::string joinedNames(const std::vector<TextureLod>& values, const std::string& separator);

/// The int a value's uniform carries to the shaders: its position in OptionValues.def.
constexpr int shaderCode(RenderMode mode)
{
    return static_cast<int>(mode);
}
constexpr int shaderCode(IntersectionMethod method)
{
    return static_cast<int>(method);
}
constexpr int shaderCode(AccelerationStructure accel)
{
    return static_cast<int>(accel);
}
constexpr int shaderCode(DebugOutput output)
{
    return static_cast<int>(output);
}

/// The function of shaders/intersection.glsl implementing `method`.
const char* intersectionGlslFunction(IntersectionMethod method);
/// True for the method that reads Baldwin-Weber rows instead of vertices: the scene must be
/// packed for it (pack/TriangleLayout.h), so switching to or from it needs a reload.
bool readsPrecomputedRows(IntersectionMethod method);

/// True when `disable=` names `speedUp` in `options`.
bool isDisabled(const RaytraceOptions& options, TracerSpeedUp speedUp);
/// True for a method that never lets a ray pass between triangles sharing an edge or vertex
/// (the stability suite, tests/intersection, requires it of these only).
bool guaranteesWatertightness(IntersectionMethod method);
/// The methods a loaded graph can switch between: those reading the same packed data as
/// `method`, in allIntersectionMethods() order.
std::vector<IntersectionMethod> methodsSharingPackedData(IntersectionMethod method);

/// The one parser of the option string, used by the plugin (file-name parameters, then the
/// reader options), osgrt-reference (-O) and osgrt-bench (--options): applies every whitespace-
/// or comma-separated `key=value` (or `stats`) token of `text` to `options`, later tokens winning
/// (reflect= tokens accumulate). On the first unknown or malformed token returns false with
/// `error` naming the token and what is accepted; `options` may then be partly updated, so the
/// caller must not use it.
bool applyRaytraceOptions(const std::string& text, RaytraceOptions& options, std::string& error);

/// Every setting spelled as an option string that applyRaytraceOptions parses back to the same
/// settings: "depth=4 mode=fixed-reflective method=watertight accel=bvh debug=off lod=off", then
/// disable=NAME for each speed-up compiled out, then each reflect= rule in order (the coefficient
/// as the shortest decimal that reads back to the same float), then floor=COEF (":plain" added
/// for that pattern) when a floor is present, then "stats" when set. The tools print it, so that
/// their settings can be compared.
std::string describeRaytraceOptions(const RaytraceOptions& options);

/// True when `text` looks like raytrace parameters rather than a file extension: every
/// comma-separated item is `word=value` (word: letters and '_') or `stats`. Used to tell
/// `model.osgt.depth=2.raytrace` from `model.osgt.raytrace`; unknown words are parameters too,
/// so that applyRaytraceOptions reports them instead of the model failing to load.
bool looksLikeParameters(const std::string& text);

} // namespace osgrt

#endif
