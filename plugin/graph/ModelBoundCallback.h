#ifndef OSGRT_GRAPH_MODELBOUNDCALLBACK_H
#define OSGRT_GRAPH_MODELBOUNDCALLBACK_H

#include <osg/Node>
#include <osg/observer_ptr>

namespace osgrt
{

/// Makes the raytrace root report exactly the bounding sphere of the user's model.
///
/// Pass 2 holds the same geometry under MatrixTransforms of its own, but a Group's sphere is the
/// union of its children's spheres, each transformed separately, so a rotated model would get a
/// different (larger) sphere on the root: osgviewer's home view, computed from that sphere,
/// would move as soon as `.raytrace` is added. Pass 2's geometry lies inside the model's, so the
/// model's sphere still bounds everything the root draws, except a floor= ground plane: its group
/// reports the model's sphere alone and turns culling off above it (floor/GroundPlane.h).
class ModelBoundCallback : public osg::Node::ComputeBoundingSphereCallback
{
public:
    explicit ModelBoundCallback(osg::Node* model) : _model(model) {}

    osg::BoundingSphere computeBound(const osg::Node&) const override;

private:
    osg::observer_ptr<osg::Node> _model;
};

} // namespace osgrt

#endif
