// Pass 2's StateSet carries exactly the defines of the packed scene's features
// (graph/SceneFeatureDefines.h), built with buildRaytraceGraph from hand-made scenes:
// - every feature (pack's mixed scene: textures, vertex colours, a spot light, 2 lights):
//   OSGRT_SCENE_HAS_TEXTURES, _HAS_VERTEX_COLORS, _HAS_SPOT_LIGHTS and _LIGHT_COUNT 2;
// - the same without textures, colours and the spot light: only OSGRT_SCENE_LIGHT_COUNT 1;
// - textures alone, and colours alone: that one HAS name;
// - a texture packing rejects (no image: drawn untextured) is no texture;
// - disable=scene-features: only OSGRT_DISABLE_SCENE_FEATURES (the general program), whatever
//   the scene has.
// A define set for a feature the scene lacks costs speed only, one missing costs the feature
// (the program would carry no code for it), so both directions are checked.

#include "CollectTestSupport.h"
#include "PackTestScene.h"

#include <graph/RaytraceGraph.h>
#include <options/SharedGlslConstants.h>
#include <pack/ScenePacker.h>

#include <osg/Program>
#include <osg/Texture2D>

#include <map>
#include <string>

namespace
{

using Defines = std::map<std::string, std::string>;

std::string describe(const Defines& defines)
{
    std::string text;
    for (const auto& define : defines)
        text += (text.empty() ? "" : ", ") + define.first +
                (define.second.empty() ? "" : "=" + define.second);
    return "{" + text + "}";
}

/// The defines buildRaytraceGraph sets on pass 2's StateSet for `scene`.
Defines passTwoDefines(const osgrt::CollectedScene& scene, const std::string& options)
{
    osgrt::PackedScene packed;
    std::string error;
    if (!osgrt::packScene(scene, 1 << 20, packed, error))
    {
        FAIL("packScene: " + error);
        return {};
    }
    osgrt::RaytraceOptions settings;
    if (!osgrt::applyRaytraceOptions(options, settings, error))
    {
        FAIL("options '" + options + "': " + error);
        return {};
    }
    osg::ref_ptr<osg::Group> model = new osg::Group;
    osg::ref_ptr<osg::Program> program = new osg::Program;
    const osgrt::RaytraceGraph graph =
        osgrt::buildRaytraceGraph(*model, scene, packed, *program, settings, "features.osgt");
    Defines defines;
    for (unsigned int i = 0; i < graph.root->getNumChildren(); ++i)
    {
        const osg::StateSet* state = graph.root->getChild(i)->getStateSet();
        if (graph.root->getChild(i)->getName() != "raytrace pass 2" || !state) continue;
        for (const auto& define : state->getDefineList())
            defines[define.first] = define.second.first;
    }
    return defines;
}

void expectDefines(const std::string& what, const osgrt::CollectedScene& scene,
                   const std::string& options, const Defines& expected)
{
    const Defines actual = passTwoDefines(scene, options);
    osgrt_test::report(actual == expected, __FILE__, __LINE__,
                       what + ": pass 2 defines " + describe(actual) + ", expected " +
                           describe(expected));
}

void removeTextures(osgrt::CollectedScene& scene)
{
    for (osgrt::CollectedDrawable& drawable : scene.drawables)
    {
        drawable.texture = nullptr;
        drawable.texCoords.clear();
        drawable.texGen = nullptr;
    }
}

void removeColors(osgrt::CollectedScene& scene)
{
    for (osgrt::CollectedDrawable& drawable : scene.drawables)
        drawable.colors.clear();
}

/// Keeps the headlight, drops the spot light.
void removeSpotLight(osgrt::CollectedScene& scene)
{
    CHECK_EQ(scene.lights.size(), std::size_t(2));
    CHECK(scene.lights.back().spotCutoff != 180.0f);
    scene.lights.pop_back();
}

} // namespace

int main()
{
    const std::string textures = osgrt::sceneHasTexturesDefine;
    const std::string colors = osgrt::sceneHasVertexColorsDefine;
    const std::string spots = osgrt::sceneHasSpotLightsDefine;
    const std::string lights = osgrt::sceneLightCountDefine;
    const std::string general = osgrt::glslDisableDefine(osgrt::TracerSpeedUp::SceneFeatures);

    const osgrt::CollectedScene mixed = osgrt_test::makeMixedScene();
    expectDefines("every feature", mixed, "",
                  {{textures, ""}, {colors, ""}, {spots, ""}, {lights, "2"}});
    expectDefines("every feature, disable=scene-features", mixed, "disable=scene-features",
                  {{general, ""}});
    // Another speed-up disabled leaves the scene's defines alone.
    expectDefines("every feature, disable=stack-links", mixed, "disable=stack-links",
                  {{osgrt::glslDisableDefine(osgrt::TracerSpeedUp::StackLinks), ""},
                   {textures, ""},
                   {colors, ""},
                   {spots, ""},
                   {lights, "2"}});

    osgrt::CollectedScene plain = mixed;
    removeTextures(plain);
    removeColors(plain);
    removeSpotLight(plain);
    expectDefines("no texture, colour or spot light", plain, "", {{lights, "1"}});
    expectDefines("no texture, colour or spot light, disable=scene-features", plain,
                  "disable=scene-features", {{general, ""}});

    osgrt::CollectedScene texturedOnly = mixed;
    removeColors(texturedOnly);
    removeSpotLight(texturedOnly);
    expectDefines("textures only", texturedOnly, "", {{textures, ""}, {lights, "1"}});

    osgrt::CollectedScene coloredOnly = mixed;
    removeTextures(coloredOnly);
    removeSpotLight(coloredOnly);
    coloredOnly.lights.clear();
    expectDefines("vertex colours only, no light", coloredOnly, "", {{colors, ""}, {lights, "0"}});

    // A texture without an image cannot be packed: its drawables are drawn untextured, so the
    // scene has no texture to compile in.
    osgrt::CollectedScene rejected = plain;
    rejected.drawables[2].texture = new osg::Texture2D;
    rejected.drawables[2].texCoords = mixed.drawables[2].texCoords;
    expectDefines("a rejected texture only", rejected, "", {{lights, "1"}});

    return osgrt_test::finishChecks("scene_feature_defines_follow_scene");
}
