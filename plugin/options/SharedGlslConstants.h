#ifndef OSGRT_OPTIONS_SHAREDGLSLCONSTANTS_H
#define OSGRT_OPTIONS_SHAREDGLSLCONSTANTS_H

#include "options/RaytraceOptions.h"

#include <string>
#include <vector>

namespace osgrt
{

/// An int the shaders compare a uniform with, or bound a loop by.
struct SharedGlslConstant
{
    /// The GLSL name, e.g. "OSGRT_METHOD_WATERTIGHT".
    std::string name;
    int value = 0;
};

/// The GLSL constant of an option value: OSGRT_MODE_, OSGRT_METHOD_, OSGRT_ACCELERATION_ or
/// OSGRT_DEBUG_ and the option value in capitals with '-' as '_'; its value is shaderCode().
std::string glslConstantName(RenderMode mode);
std::string glslConstantName(IntersectionMethod method);
std::string glslConstantName(AccelerationStructure accel);
std::string glslConstantName(DebugOutput output);

/// The preprocessor name that compiles a speed-up out of pass 2's program: OSGRT_DISABLE_ and
/// the option value in capitals with '-' as '_' (OSGRT_DISABLE_STACK_LINKS).
std::string glslDisableDefine(TracerSpeedUp speedUp);

/// The preprocessor name that compiles a texture level-of-detail method into pass 2's program:
/// OSGRT_LOD_ and the option value in capitals (OSGRT_LOD_CONES); lod=off sets none.
std::string glslTextureLodDefine(TextureLod lod);

/// The preprocessor name that compiles shaders/traversal_counters.glsl's counters in, for
/// debug=traversal-counts only.
constexpr const char* traversalCountersDefine = "OSGRT_TRAVERSAL_COUNTERS";

/// The preprocessor names that compile pass 2's program for the packed scene's features
/// (graph/SceneFeatureDefines.h), set unless `disable=scene-features`. Each HAS name is set
/// only when some drawable or light of the scene has the feature, so a program without it
/// carries none of its code; the light count is the scene's number of lights, the light loop's
/// compile-time bound.
constexpr const char* sceneHasTexturesDefine = "OSGRT_SCENE_HAS_TEXTURES";
constexpr const char* sceneHasVertexColorsDefine = "OSGRT_SCENE_HAS_VERTEX_COLORS";
constexpr const char* sceneHasSpotLightsDefine = "OSGRT_SCENE_HAS_SPOT_LIGHTS";
constexpr const char* sceneLightCountDefine = "OSGRT_SCENE_LIGHT_COUNT";

/// Every preprocessor name the graph may set on pass 2's StateSet (osg::StateSet::setDefine),
/// each of which a shader must import with `#pragma import_defines` or OSG does not pass it on
/// (raytrace.program_uniforms_match_graph checks that).
std::vector<std::string> shaderDefineNames();

/// The bounce loop's bound, maximumDepth.
constexpr const char* maxBouncesGlslName = "OSGRT_MAX_BOUNCES";

/// Every value shared by C++ and GLSL outside the packed layout (pack/SceneLayout.h): the code
/// of each value of OptionValues.def and the bounce limit, in that order. The build writes them
/// into shared_values.glsl (shadersource/GenerateSharedGlsl.cpp), so the shaders declare none
/// of them by hand.
const std::vector<SharedGlslConstant>& sharedGlslConstants();

} // namespace osgrt

#endif
