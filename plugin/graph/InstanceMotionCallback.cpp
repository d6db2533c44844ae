#include "graph/InstanceMotionCallback.h"

#include "graph/DrawableInstance.h"
#include "pack/LayoutWriters.h"

#include <osg/Notify>

#include <algorithm>

namespace osgrt
{

InstanceMotionCallback::InstanceMotionCallback(
    const CollectedScene& collected, const PackedScene& packed,
    const std::vector<osg::ref_ptr<osg::MatrixTransform>>& passTwoInstances)
    : _table(packed.instanceTable), _topLevelNodesStart(packed.topLevelNodesStart),
      _instances(packed.instances)
{
    for (std::size_t d = 0; d < collected.drawables.size(); ++d)
    {
        const CollectedDrawable& drawable = collected.drawables[d];
        if (!drawable.movable) continue;
        MovableDrawable movable;
        movable.index = d;
        movable.path.setNodePath(drawable.nodePath);
        movable.worldMatrix = drawable.worldMatrix;
        movable.passTwoInstance = passTwoInstances[d].get();
        _movable.push_back(movable);
    }
    // Written in the update traversal while a draw thread may still read the last frame's.
    _instances.image->setDataVariance(osg::Object::DYNAMIC);
    _instances.texture->setDataVariance(osg::Object::DYNAMIC);
}

void InstanceMotionCallback::operator()(osg::Node* node, osg::NodeVisitor* visitor)
{
    traverse(node, visitor);

    bool moved = false;
    for (MovableDrawable& movable : _movable)
    {
        osg::NodePath path;
        // A path whose nodes were removed from the graph keeps its last matrix.
        if (!movable.path.getNodePath(path)) continue;
        const osg::Matrixd worldMatrix = osg::computeLocalToWorld(path);
        if (worldMatrix == movable.worldMatrix) continue;
        movable.worldMatrix = worldMatrix;
        _table.setWorldMatrix(movable.index, worldMatrix);
        osg::ref_ptr<osg::MatrixTransform> instance;
        if (movable.passTwoInstance.lock(instance))
            placeDrawableInstance(*instance, worldMatrix, _table.sceneOrigin());
        moved = true;
    }
    if (!moved) return;
    _table.refitTopLevel();
    writeInstances(_table, _topLevelNodesStart, _instances);
    _instances.image->dirty();
    ++_rewrites;
}

bool hasMovableDrawables(const CollectedScene& collected)
{
    return std::any_of(collected.drawables.begin(), collected.drawables.end(),
                       [](const CollectedDrawable& drawable) { return drawable.movable; });
}

} // namespace osgrt
