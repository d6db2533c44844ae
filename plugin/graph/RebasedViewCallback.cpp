#include "graph/RebasedViewCallback.h"

#include <osgUtil/CullVisitor>

namespace osgrt
{

void RebasedViewCallback::operator()(osg::Node* node, osg::NodeVisitor* visitor)
{
    osgUtil::CullVisitor* cull = visitor ? visitor->asCullVisitor() : nullptr;
    if (cull && cull->getModelViewMatrix())
    {
        // OSG's row vectors: eye * inverse(model-view) is the node's world, then the rebasing.
        const osg::Matrixd eyeToRebased =
            osg::Matrixd::inverse(*cull->getModelViewMatrix()) * osg::Matrixd::translate(-_origin);
        _rebasedInverseView->set(osg::Matrixf(eyeToRebased));
    }
    traverse(node, visitor);
}

} // namespace osgrt
