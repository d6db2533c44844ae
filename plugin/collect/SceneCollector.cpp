#include "SceneCollector.h"

#include "EffectiveState.h"
#include "GeometryTriangulator.h"
#include "WorldLight.h"

#include <osg/Billboard>
#include <osg/Camera>
#include <osg/Geometry>
#include <osg/LightSource>
#include <osg/Transform>

#include <algorithm>

namespace osgrt
{

namespace
{

std::string describe(const osg::Node& node)
{
    return std::string(node.className()) + " \"" + node.getName() + "\"";
}

} // namespace

SceneCollector::SceneCollector(const CollectOptions& options)
    : osg::NodeVisitor(options.traversalMode), _options(options), _marking(options.reflectRules),
      _state(options.baseStateSet.get())
{
    _matrices.push_back(osg::Matrixd::identity());
    _matricesMovable.push_back(false);
    _updateCallbackAbove.push_back(false);
    _coefficients.push_back(0.0f);
}

void SceneCollector::enter(osg::Node& node)
{
    _updateCallbackAbove.push_back(_updateCallbackAbove.back() ||
                                   node.getUpdateCallback() != nullptr);
    _state.push(node.getStateSet());
    const std::optional<float> own = _marking.ownCoefficient(node, _scene.stats, _scene.warnings);
    _coefficients.push_back(own ? *own : _coefficients.back());
}

void SceneCollector::traverse(osg::Node& node)
{
    // The path ends with node itself (accept() pushed it); a second entry above is a cycle.
    const osg::NodePath& path = getNodePath();
    if (std::count(path.begin(), path.end(), &node) > 1)
    {
        ++_scene.stats.cyclesCut;
        _scene.warnings.push_back(
            describe(node) + " is its own descendant (a cycle in the graph): not entered again");
        return;
    }
    osg::NodeVisitor::traverse(node);
}

void SceneCollector::leave()
{
    _updateCallbackAbove.pop_back();
    _state.pop();
    _coefficients.pop_back();
}

void SceneCollector::apply(osg::Node& node)
{
    enter(node);
    traverse(node);
    leave();
}

void SceneCollector::apply(osg::Transform& transform)
{
    osg::Matrixd matrix = _matrices.back();
    transform.computeLocalToWorldMatrix(matrix, this);
    _matrices.push_back(matrix);
    enter(transform);
    // _updateCallbackAbove now includes the transform's own callback.
    _matricesMovable.push_back(_matricesMovable.back() || _updateCallbackAbove.back() ||
                               transform.getDataVariance() == osg::Object::DYNAMIC);
    traverse(transform);
    _matricesMovable.pop_back();
    leave();
    _matrices.pop_back();
}

void SceneCollector::apply(osg::Camera& camera)
{
    if (getNodePath().size() <= 1)
    {
        apply(static_cast<osg::Node&>(camera));
        return;
    }
    ++_scene.stats.camerasSkipped;
    _scene.details.push_back("skipping nested " + describe(camera) + ": it renders another view");
}

void SceneCollector::apply(osg::Billboard& billboard)
{
    _scene.stats.drawablesVisited += billboard.getNumDrawables();
    _scene.stats.skippedBillboardDrawables += billboard.getNumDrawables();
    _scene.details.push_back("skipping the drawables of " + describe(billboard) +
                             ": their orientation depends on the eye");
}

void SceneCollector::apply(osg::LightSource& lightSource)
{
    enter(lightSource);
    if (const osg::Light* light = dynamic_cast<const osg::Light*>(lightSource.getLight()))
    {
        const bool eyeRelative = lightSource.getReferenceFrame() == osg::LightSource::ABSOLUTE_RF;
        CollectedLight collected =
            makeCollectedLight(*light, eyeRelative ? osg::Matrixd::identity() : _matrices.back(),
                               CollectedLight::Source::Scene, eyeRelative, lightSource.getName());

        auto sameNumber = std::find_if(_scene.lights.begin(), _scene.lights.end(),
                                       [&](const CollectedLight& other)
                                       { return other.lightNum == collected.lightNum; });
        if (sameNumber != _scene.lights.end())
        {
            ++_scene.stats.lightsReplaced;
            _scene.notices.push_back(describe(lightSource) + " replaces light " +
                                     std::to_string(collected.lightNum) + " of LightSource \"" +
                                     sameNumber->name +
                                     "\": GL keeps one set of parameters per light number");
            *sameNumber = collected;
        }
        else
        {
            _scene.lights.push_back(collected);
        }
    }
    traverse(lightSource);
    leave();
}

void SceneCollector::apply(osg::Drawable& drawable)
{
    ++_scene.stats.drawablesVisited;
    enter(drawable);
    collectDrawable(drawable);
    leave();
}

void SceneCollector::collectDrawable(osg::Drawable& drawable)
{
    CollectStats& stats = _scene.stats;
    const osg::Geometry* geometry = drawable.asGeometry();
    if (!geometry)
    {
        ++stats.skippedNotGeometry;
        _scene.details.push_back("skipping " + describe(drawable) +
                                 ": not an osg::Geometry, no arrays to read");
        return;
    }

    CollectedDrawable collected;
    collected.name = drawable.getName();
    collected.drawable = &drawable;
    collected.worldMatrix = _matrices.back();
    collected.nodePath = getNodePath();
    collected.movable = _matricesMovable.back();
    collected.reflectionCoefficient = _coefficients.back();
    readEffectiveState(_state, collected);

    const TriangulationResult result = triangulateGeometry(
        *geometry, collected.worldMatrix, collected.texture.valid(), collected, stats);
    switch (result)
    {
    case TriangulationResult::Triangles:
        ++stats.drawablesCollected;
        if (collected.normalsGenerated) ++stats.drawablesWithGeneratedNormals;
        _scene.drawables.push_back(std::move(collected));
        return;
    case TriangulationResult::NoTriangles:
        ++stats.drawablesWithoutTriangles;
        _scene.details.push_back(
            describe(drawable) +
            " has no triangles to raytrace (points/lines only, or all dropped)");
        return;
    case TriangulationResult::SkippedNoVertices:
        ++stats.skippedNoVertices;
        _scene.details.push_back("skipping " + describe(drawable) + ": no vertices");
        return;
    case TriangulationResult::SkippedUnreadableVertices:
        ++stats.skippedUnreadableVertices;
        _scene.warnings.push_back("skipping " + describe(drawable) +
                                  ": its vertex array type holds no positions");
        return;
    case TriangulationResult::SkippedDeprecatedData:
        ++stats.skippedDeprecatedData;
        _scene.warnings.push_back("skipping " + describe(drawable) +
                                  ": deprecated bindings, which OSG 3.6 does not draw either "
                                  "(call Geometry::fixDeprecatedData())");
        return;
    }
}

CollectedScene SceneCollector::finish()
{
    if (_options.viewerHeadlight)
    {
        const bool lightZeroTaken =
            std::any_of(_scene.lights.begin(), _scene.lights.end(),
                        [](const CollectedLight& light) { return light.lightNum == 0; });
        if (!lightZeroTaken)
        {
            _scene.lights.insert(_scene.lights.begin(),
                                 makeCollectedLight(*createViewerHeadlight(),
                                                    osg::Matrixd::identity(),
                                                    CollectedLight::Source::Headlight, true, ""));
        }
    }

    // The collector prints nothing: the caller reports warnings, notices, details and the
    // summary with the name of the file they are about.
    CollectedScene result = std::move(_scene);
    _scene = CollectedScene();
    return result;
}

CollectedScene collectScene(osg::Node& root, const CollectOptions& options)
{
    SceneCollector collector(options);
    root.accept(collector);
    return collector.finish();
}

} // namespace osgrt
