#include "graph/ModelBoundCallback.h"

namespace osgrt
{

osg::BoundingSphere ModelBoundCallback::computeBound(const osg::Node&) const
{
    osg::ref_ptr<osg::Node> model;
    return _model.lock(model) ? model->getBound() : osg::BoundingSphere();
}

} // namespace osgrt
