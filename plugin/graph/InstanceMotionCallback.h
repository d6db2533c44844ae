#ifndef OSGRT_GRAPH_INSTANCEMOTIONCALLBACK_H
#define OSGRT_GRAPH_INSTANCEMOTIONCALLBACK_H

#include "collect/CollectedScene.h"
#include "pack/InstanceTable.h"
#include "pack/PackedScene.h"

#include <osg/Callback>
#include <osg/MatrixTransform>
#include <osg/ObserverNodePath>
#include <osg/observer_ptr>

#include <vector>

namespace osgrt
{

/// Makes reflections follow moving transforms in the frame they move on screen. An update
/// callback for the raytrace root: it first traverses the root, so the model's own update
/// callbacks (osg::AnimationPathCallback, a user's callback changing a MatrixTransform or a
/// PositionAttitudeTransform) have run; then it recomputes the world matrix of every movable
/// drawable (CollectedDrawable::movable) from its NodePath with osg::computeLocalToWorld. When
/// any changed, it moves pass 2's copy of that drawable (DrawableInstance.h), updates the
/// instance table, refits the top-level BVH and rewrites the osgrt_instances buffer, dirtying
/// that buffer's image alone: no bottom-level rebuild, no other upload. Installed only for a
/// scene with a movable drawable, so static scenes do no work per frame.
class InstanceMotionCallback : public osg::NodeCallback
{
public:
    /// `passTwoInstances[d]` is pass 2's MatrixTransform for drawable d.
    InstanceMotionCallback(const CollectedScene& collected, const PackedScene& packed,
                           const std::vector<osg::ref_ptr<osg::MatrixTransform>>& passTwoInstances);

    void operator()(osg::Node* node, osg::NodeVisitor* visitor) override;

    /// Frames in which some instance moved (the buffer was rewritten), for tests and logs.
    unsigned int rewrites() const { return _rewrites; }

private:
    struct MovableDrawable
    {
        std::size_t index = 0;
        osg::ObserverNodePath path;
        osg::Matrixd worldMatrix;
        osg::observer_ptr<osg::MatrixTransform> passTwoInstance;
    };

    std::vector<MovableDrawable> _movable;
    InstanceTable _table;
    int _topLevelNodesStart = 0;
    PackedBuffer _instances;
    unsigned int _rewrites = 0;
};

/// True when some drawable of `collected` is movable.
bool hasMovableDrawables(const CollectedScene& collected);

} // namespace osgrt

#endif
