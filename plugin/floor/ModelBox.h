#ifndef OSGRT_FLOOR_MODELBOX_H
#define OSGRT_FLOOR_MODELBOX_H

#include <osg/BoundingBox>
#include <osg/Node>

namespace osgrt
{

/// The box of the model's vertices in world coordinates (the root's frame): every vertex of
/// every osg::Geometry on the active children (as osgviewer draws them), through its NodePath's
/// local-to-world matrix; subgraphs under an osg::Camera are left out, as stage 1 leaves them.
/// Not osg::ComputeBoundsVisitor, which transforms each drawable's local box and so, under a
/// rotation, reports a box larger than the model, whose zmin would leave the floor floating.
/// Invalid when there are no vertices.
osg::BoundingBoxd worldVertexBox(osg::Node& model);

} // namespace osgrt

#endif
