#include "options/SharedGlslConstants.h"

#include <cctype>

namespace osgrt
{
namespace
{

std::string constantName(const char* prefix, const char* value)
{
    std::string name = prefix;
    for (const char* c = value; *c; ++c)
        name += *c == '-' ? '_' : char(std::toupper(static_cast<unsigned char>(*c)));
    return name;
}

template <typename Value>
void append(const std::vector<Value>& values, std::vector<SharedGlslConstant>& constants)
{
    for (Value value : values)
        constants.push_back({glslConstantName(value), shaderCode(value)});
}

} // namespace

std::string glslConstantName(RenderMode mode)
{
    return constantName("OSGRT_MODE_", renderModeName(mode));
}

std::string glslConstantName(IntersectionMethod method)
{
    return constantName("OSGRT_METHOD_", intersectionMethodName(method));
}

std::string glslConstantName(AccelerationStructure accel)
{
    return constantName("OSGRT_ACCELERATION_", accelerationStructureName(accel));
}

std::string glslConstantName(DebugOutput output)
{
    return constantName("OSGRT_DEBUG_", debugOutputName(output));
}

std::string glslDisableDefine(TracerSpeedUp speedUp)
{
    return constantName("OSGRT_DISABLE_", tracerSpeedUpName(speedUp));
}

std::string glslTextureLodDefine(TextureLod lod)
{
    return constantName("OSGRT_LOD_", textureLodName(lod));
}

std::vector<std::string> shaderDefineNames()
{
    std::vector<std::string> names = {traversalCountersDefine, sceneHasTexturesDefine,
                                      sceneHasVertexColorsDefine, sceneHasSpotLightsDefine,
                                      sceneLightCountDefine};
    for (TracerSpeedUp speedUp : allTracerSpeedUps())
        names.push_back(glslDisableDefine(speedUp));
    for (TextureLod lod : allTextureLods())
        if (lod != TextureLod::Off) names.push_back(glslTextureLodDefine(lod));
    return names;
}

const std::vector<SharedGlslConstant>& sharedGlslConstants()
{
    static const std::vector<SharedGlslConstant> constants = []
    {
        std::vector<SharedGlslConstant> all;
        append(allRenderModes(), all);
        append(allIntersectionMethods(), all);
        append(allAccelerationStructures(), all);
        append(allDebugOutputs(), all);
        all.push_back({maxBouncesGlslName, maximumDepth});
        return all;
    }();
    return constants;
}

} // namespace osgrt
