#ifndef OSGRT_GRAPH_REBASEDVIEWCALLBACK_H
#define OSGRT_GRAPH_REBASEDVIEWCALLBACK_H

#include <osg/NodeCallback>
#include <osg/Uniform>
#include <osg/Vec3d>
#include <osg/ref_ptr>

namespace osgrt
{

/// A cull callback that sets the osgrt_rebasedInverseViewMatrix uniform: eye space to the
/// packer's rebased world (world minus PackedScene::origin), composed in double from the
/// model-view of the node it is attached to. The shaders take the eye position, eye-relative
/// lights and eye directions from it. OSG's own osg_ViewMatrixInverse is a float matrix of the
/// unrebased world: far from the origin its translation, minus a float origin, loses the eye's
/// position to float rounding of the world coordinates (0.06 units at 1e6), which turns into a
/// visible error of every primary reflection direction.
class RebasedViewCallback : public osg::NodeCallback
{
public:
    RebasedViewCallback(osg::Uniform* rebasedInverseView, const osg::Vec3d& origin)
        : _rebasedInverseView(rebasedInverseView), _origin(origin)
    {
    }

    void operator()(osg::Node* node, osg::NodeVisitor* visitor) override;

private:
    osg::ref_ptr<osg::Uniform> _rebasedInverseView;
    osg::Vec3d _origin;
};

} // namespace osgrt

#endif
