#include "floor/ModelBox.h"

#include "collect/ArrayAccess.h"

#include <osg/Camera>
#include <osg/Geometry>
#include <osg/NodeVisitor>

namespace osgrt
{
namespace
{

class WorldVertexBoxVisitor : public osg::NodeVisitor
{
public:
    WorldVertexBoxVisitor() : osg::NodeVisitor(TRAVERSE_ACTIVE_CHILDREN) {}

    void apply(osg::Camera&) override {}

    void apply(osg::Geometry& geometry) override
    {
        const osg::Array* vertices = geometry.getVertexArray();
        if (!vertices) return;
        const osg::Matrixd world = osg::computeLocalToWorld(getNodePath());
        osg::Vec3d position;
        for (unsigned int i = 0; i < vertices->getNumElements(); ++i)
            if (readPosition(*vertices, i, position)) box.expandBy(position * world);
    }

    osg::BoundingBoxd box;
};

} // namespace

osg::BoundingBoxd worldVertexBox(osg::Node& model)
{
    WorldVertexBoxVisitor visitor;
    model.accept(visitor);
    return visitor.box;
}

} // namespace osgrt
