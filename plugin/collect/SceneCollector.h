#ifndef OSGRT_COLLECT_SCENECOLLECTOR_H
#define OSGRT_COLLECT_SCENECOLLECTOR_H

#include "CollectedScene.h"
#include "ReflectionMarking.h"
#include "StateAccumulator.h"
#include "ViewerDefaults.h"
#include "options/ReflectRule.h"

#include <osg/NodeVisitor>

#include <vector>

namespace osgrt
{

struct CollectOptions
{
    /// reflect=NAME_GLOB:COEF rules (ReflectRule.h); later rules win.
    std::vector<ReflectRule> reflectRules;
    /// State the root inherits, as from osgviewer's camera; null means GL's defaults.
    osg::ref_ptr<const osg::StateSet> baseStateSet = createViewerGlobalStateSet();
    /// Add osgviewer's headlight (View::HEADLIGHT, the default lighting mode).
    bool viewerHeadlight = true;
    /// TRAVERSE_ACTIVE_CHILDREN by default, so the collector sees what the cull traversal can
    /// draw: the active children of a Switch, the current Sequence frame, and of an LOD the
    /// child for distance 0 (a plain NodeVisitor reports distance 0 to the viewpoint), i.e. the
    /// most detailed one. TRAVERSE_ALL_CHILDREN would collect every LOD level on top of each
    /// other and hidden Switch children, which the raster pass never shows.
    osg::NodeVisitor::TraversalMode traversalMode = osg::NodeVisitor::TRAVERSE_ACTIVE_CHILDREN;
};

/// Stage 1 of the pipeline: walks a scene graph and collects, per drawable, its world-space
/// triangles with normals, texcoords and colours, its effective state and reflection
/// coefficient, and the scene's lights (CollectedScene.h). The graph is only read.
///
/// Along the NodePath it keeps three stacks:
/// - the local-to-world matrix: each osg::Transform applies its own
///   computeLocalToWorldMatrix() to the parent's, the step osg::computeLocalToWorld() takes, so
///   MatrixTransform, PositionAttitudeTransform and ABSOLUTE_RF transforms (which replace the
///   inherited matrix) are all exact; AutoTransform gives the matrix it last computed in a cull;
///   with it, whether the matrix may change later (CollectedDrawable::movable);
/// - the effective state (StateAccumulator.h, osg::State's OVERRIDE/PROTECTED rule), starting
///   from CollectOptions::baseStateSet;
/// - the reflection coefficient (ReflectionMarking.h): own value or the parent's.
///
/// Nodes whose node mask fails the visitor's traversal mask (0xffffffff) are not visited, as in
/// the cull. Nested osg::Camera subgraphs are skipped (other views: HUDs, render to texture);
/// the root itself may be a Camera and is then treated as a Group. osg::Billboard drawables
/// are skipped: their orientation depends on the eye.
///
/// Lights: every LightSource gives a CollectedLight. RELATIVE_RF ones are placed by their path's
/// matrix; ABSOLUTE_RF ones are eye-relative, because CullVisitor::apply(LightSource&) adds
/// them with a null matrix, which PositionalStateContainer::draw applies as an identity
/// modelview. Lights are applied in traversal order and a light number holds one set of GL
/// light parameters, so a later LightSource with the same number replaces an earlier one
/// (stats.lightsReplaced).
///
/// The headlight follows osgviewer exactly rather than "only when the scene has no light":
/// SceneView adds it as light 0 before the scene's lights, so it shines unless a scene light
/// takes number 0 and overwrites GL_LIGHT0; a scene with only light 1 shows both.
class SceneCollector : public osg::NodeVisitor
{
public:
    explicit SceneCollector(const CollectOptions& options = CollectOptions());

    using osg::NodeVisitor::apply;
    void apply(osg::Node& node) override;
    void apply(osg::Transform& transform) override;
    void apply(osg::Camera& camera) override;
    void apply(osg::Billboard& billboard) override;
    void apply(osg::LightSource& lightSource) override;
    void apply(osg::Drawable& drawable) override;

    /// Adds the headlight (when due), logs the summary, and hands over the result; the
    /// collector is empty afterwards.
    CollectedScene finish();

private:
    void enter(osg::Node& node);
    void leave();
    /// osg::NodeVisitor::traverse, except into a node that is already on the path above
    /// (a cycle), where every traversal would recurse until the stack overflows.
    void traverse(osg::Node& node);
    void collectDrawable(osg::Drawable& drawable);

    CollectOptions _options;
    ReflectionMarking _marking;
    StateAccumulator _state;
    std::vector<osg::Matrixd> _matrices;
    /// Per matrix: whether it may change after collection (CollectedDrawable::movable).
    std::vector<bool> _matricesMovable;
    /// Per node on the path: it or a node above it has an update callback.
    std::vector<bool> _updateCallbackAbove;
    std::vector<float> _coefficients;
    CollectedScene _scene;
};

/// Convenience: runs a SceneCollector over `root` and returns its result.
CollectedScene collectScene(osg::Node& root, const CollectOptions& options = CollectOptions());

} // namespace osgrt

#endif
