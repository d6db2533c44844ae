#include "graph/BackgroundColorCallback.h"

#include <osgUtil/CullVisitor>

namespace osgrt
{

void BackgroundColorCallback::operator()(osg::Node* node, osg::NodeVisitor* visitor)
{
    osgUtil::CullVisitor* cull = visitor ? visitor->asCullVisitor() : nullptr;
    if (cull && cull->getCurrentCamera())
        _background->set(cull->getCurrentCamera()->getClearColor());
    traverse(node, visitor);
}

} // namespace osgrt
