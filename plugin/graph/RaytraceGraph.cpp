#include "graph/RaytraceGraph.h"

#include "graph/BackgroundColorCallback.h"
#include "graph/ContextSupportCallback.h"
#include "graph/DrawableMotionCallback.h"
#include "graph/ModelBoundCallback.h"
#include "graph/PackedSceneBinding.h"
#include "graph/PassTwoCopy.h"
#include "graph/RebasedViewCallback.h"
#include "graph/SceneFeatureDefines.h"
#include "graph/ShaderUniformNames.h"
#include "options/SharedGlslConstants.h"

#include <osg/BlendEquation>
#include <osg/BlendFunc>
#include <osg/Depth>

#include <algorithm>

namespace osgrt
{
namespace
{

/// The eight buffer textures start here: unit 0 stays free for a shared drawable's own texture.
constexpr unsigned int firstPackedSceneUnit = 1;

/// osgViewer's default clear colour until the first cull replaces it with the camera's.
const osg::Vec4 defaultClearColor(0.2f, 0.2f, 0.4f, 1.0f);

const osg::StateAttribute::GLModeValue forced =
    osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE;

/// Pass 2's state except its program and buffer textures, which ContextSupportCallback attaches.
void setReflectionPassState(osg::StateSet& state, const PackedScene& packed)
{
    state.setRenderBinDetails(reflectionPassBinNumber, "RenderBin",
                              osg::StateSet::OVERRIDE_RENDERBIN_DETAILS);
    // LEQUAL: pass 2 survives exactly where pass 1 left the same depth; no write, the depth is
    // pass 1's already.
    state.setAttributeAndModes(new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, false), forced);
    state.setAttributeAndModes(new osg::BlendEquation(osg::BlendEquation::FUNC_ADD), forced);
    state.setAttributeAndModes(
        new osg::BlendFunc(osg::BlendFunc::SRC_ALPHA, osg::BlendFunc::ONE_MINUS_SRC_ALPHA), forced);
    bindPackedSceneUniforms(packed, state, firstPackedSceneUnit);
}

/// Debug values are data, not colours: they replace what pass 1 wrote instead of blending.
void setDebugOutputState(osg::StateSet& state, DebugOutput output)
{
    state.addUniform(new osg::Uniform(uniformName::debugOutput, shaderCode(output)));
    if (output != DebugOutput::Off)
        state.setMode(GL_BLEND, osg::StateAttribute::OFF | osg::StateAttribute::OVERRIDE);
    // The counters cost registers and adds on every step: only this output's program has them
    // (`#pragma import_defines` in shaders/traversal_counters.glsl).
    if (output == DebugOutput::TraversalCounts) state.setDefine(traversalCountersDefine);
}

/// Each disabled speed-up's define: OSG compiles the program variant that lacks it. The
/// shared-vertex define follows the packed layout, not the option: the hot path reads a
/// triangle's vertices as the define says (shaders/scene_layout.glsl, fetchTriangle), so it must
/// say what the packer wrote (the pseudo-loader packs as the option says; other callers may
/// pack either way).
void setDisabledSpeedUps(osg::StateSet& state, const std::vector<TracerSpeedUp>& disabled,
                         TriangleLayout packedLayout)
{
    for (TracerSpeedUp speedUp : disabled)
        if (speedUp != TracerSpeedUp::SharedVertices) state.setDefine(glslDisableDefine(speedUp));
    if (packedLayout == TriangleLayout::Vertices)
        state.setDefine(glslDisableDefine(TracerSpeedUp::SharedVertices));
}

} // namespace

RaytraceGraph buildRaytraceGraph(osg::Node& model, const CollectedScene& collected,
                                 const PackedScene& packed, osg::Program& program,
                                 const RaytraceOptions& options, const std::string& fileName)
{
    osg::ref_ptr<osg::Group> firstPass = new osg::Group;
    firstPass->setName("raytrace pass 1: the model");
    firstPass->getOrCreateStateSet()->setRenderBinDetails(modelPassBinNumber, "RenderBin");
    firstPass->addChild(&model);

    osg::ref_ptr<osg::Group> reflective = new osg::Group;
    reflective->setName("raytrace pass 2: reflective copies");
    osg::ref_ptr<osg::Group> nonReflective = new osg::Group;
    nonReflective->setName("raytrace pass 2: non-reflective copies (all-object modes)");
    std::vector<osg::ref_ptr<osg::MatrixTransform>> copies;
    for (std::size_t i = 0; i < collected.drawables.size(); ++i)
    {
        const CollectedDrawable& drawable = collected.drawables[i];
        osg::ref_ptr<osg::MatrixTransform> copy =
            createPassTwoCopy(drawable, int(i), packed.origin);
        (drawable.reflectionCoefficient > 0.0f ? reflective : nonReflective)->addChild(copy.get());
        copies.push_back(copy);
    }

    osg::ref_ptr<osg::Group> secondPass = new osg::Group;
    secondPass->setName("raytrace pass 2");
    secondPass->addChild(reflective.get());
    secondPass->addChild(nonReflective.get());

    RaytraceGraph graph;
    graph.controls = new RaytraceControls(options, nonReflective.get());
    osg::StateSet* state = secondPass->getOrCreateStateSet();
    setReflectionPassState(*state, packed);
    secondPass->setCullCallback(new ContextSupportCallback(state, &program, forced, packed,
                                                           firstPackedSceneUnit, fileName));
    for (osg::Uniform* control :
         {graph.controls->modeUniform(), graph.controls->methodUniform(),
          graph.controls->depthUniform(), graph.controls->accelerationUniform()})
    {
        control->setDataVariance(osg::Object::DYNAMIC);
        state->addUniform(control);
    }
    setDebugOutputState(*state, options.debug);
    setDisabledSpeedUps(*state, options.disabled, packed.triangleLayout);
    // lod= is compiled in like disable=: lod=off carries no cone code at all.
    if (options.lod != TextureLod::Off) state->setDefine(glslTextureLodDefine(options.lod));
    const bool specialize = !isDisabled(options, TracerSpeedUp::SceneFeatures);
    setSceneFeatureDefines(*state, sceneFeatures(collected, packed), specialize);
    osg::ref_ptr<osg::Uniform> background =
        new osg::Uniform(uniformName::backgroundColor, defaultClearColor);
    background->setDataVariance(osg::Object::DYNAMIC);
    state->addUniform(background.get());
    osg::ref_ptr<osg::Uniform> rebasedInverseView =
        new osg::Uniform(uniformName::rebasedInverseViewMatrix, osg::Matrixf());
    rebasedInverseView->setDataVariance(osg::Object::DYNAMIC);
    state->addUniform(rebasedInverseView.get());

    graph.root = new osg::Group;
    graph.root->setName("raytrace root");
    graph.root->addChild(firstPass.get());
    graph.root->addChild(secondPass.get());
    graph.root->setCullCallback(new BackgroundColorCallback(background.get()));
    graph.root->addCullCallback(new RebasedViewCallback(rebasedInverseView.get(), packed.origin));
    graph.root->setComputeBoundingSphereCallback(new ModelBoundCallback(firstPass.get()));
    if (hasMovableDrawables(collected))
    {
        graph.root->setUpdateCallback(
            new DrawableMotionCallback(collected, packed, copies, fileName));
        // The callback rewrites the instances buffer this StateSet binds: a multithreaded viewer
        // must finish drawing with it before the next update.
        state->setDataVariance(osg::Object::DYNAMIC);
    }
    return graph;
}

} // namespace osgrt
