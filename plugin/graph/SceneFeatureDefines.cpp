#include "graph/SceneFeatureDefines.h"

#include "options/SharedGlslConstants.h"

#include <algorithm>

namespace osgrt
{

SceneFeatures sceneFeatures(const CollectedScene& collected, const PackedScene& packed)
{
    SceneFeatures features;
    features.textures = std::any_of(packed.drawableTexture.begin(), packed.drawableTexture.end(),
                                    [](int texture) { return texture >= 0; });
    // Packing stores a drawable's colours (and gives its record a colour offset) exactly when
    // collect gave it some (accel/SharedGeometry.cpp: GeometryPlan::colored).
    features.vertexColors =
        std::any_of(collected.drawables.begin(), collected.drawables.end(),
                    [](const CollectedDrawable& drawable) { return !drawable.colors.empty(); });
    features.spotLights =
        std::any_of(collected.lights.begin(), collected.lights.end(),
                    [](const CollectedLight& light) { return light.spotCutoff != 180.0f; });
    features.lightCount = packed.lightCount;
    return features;
}

std::vector<std::pair<std::string, std::string>> sceneFeatureDefines(const SceneFeatures& features,
                                                                     bool specialize)
{
    std::vector<std::pair<std::string, std::string>> defines;
    if (!specialize) return defines;
    if (features.textures) defines.push_back({sceneHasTexturesDefine, ""});
    if (features.vertexColors) defines.push_back({sceneHasVertexColorsDefine, ""});
    if (features.spotLights) defines.push_back({sceneHasSpotLightsDefine, ""});
    defines.push_back({sceneLightCountDefine, std::to_string(features.lightCount)});
    return defines;
}

void setSceneFeatureDefines(osg::StateSet& state, const SceneFeatures& features, bool specialize)
{
    for (const auto& define : sceneFeatureDefines(features, specialize))
        state.setDefine(define.first, define.second);
}

} // namespace osgrt
