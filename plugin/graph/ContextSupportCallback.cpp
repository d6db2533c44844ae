#include "graph/ContextSupportCallback.h"

#include <OpenThreads/ScopedLock>
#include <osg/GLExtensions>
#include <osg/Notify>
#include <osg/State>
#include <osgUtil/CullVisitor>

#include <sstream>

namespace osgrt
{

ContextSupportCallback::ContextSupportCallback(osg::StateSet* passState, osg::Program* program,
                                               osg::StateAttribute::OverrideValue programValue)
    : _passState(passState), _program(program), _programValue(programValue)
{
}

std::string ContextSupportCallback::unsupportedReason(const osg::GLExtensions& extensions,
                                                      unsigned int contextID)
{
    std::ostringstream reason;
    const bool bufferTextures =
        extensions.glVersion >= 3.1f ||
        osg::isGLExtensionSupported(contextID, "GL_ARB_texture_buffer_object");
    if (!bufferTextures)
        reason << "OpenGL " << extensions.glVersion << " has no buffer textures (needs 3.1 or "
               << "GL_ARB_texture_buffer_object)";
    if (!extensions.isGlslSupported || extensions.glslLanguageVersion < 3.3f)
        reason << (bufferTextures ? "" : "; ") << "GLSL " << extensions.glslLanguageVersion
               << " is older than the 3.30 the reflection shaders need";
    return reason.str();
}

void ContextSupportCallback::operator()(osg::Node* node, osg::NodeVisitor* visitor)
{
    osgUtil::CullVisitor* cull = visitor ? visitor->asCullVisitor() : nullptr;
    if (!cull)
    {
        traverse(node, visitor);
        return;
    }
    osg::State* state = cull->getState();
    const osg::GLExtensions* extensions = state ? state->get<osg::GLExtensions>() : nullptr;
    // Without extensions the context's abilities are unknown: draw nothing this frame.
    if (!extensions) return;
    const std::string reason = unsupportedReason(*extensions, state->getContextID());
    {
        OpenThreads::ScopedLock<OpenThreads::Mutex> lock(_mutex);
        if (!reason.empty())
        {
            OSG_WARN << "raytrace: reflections switched off: " << reason << std::endl;
            node->setNodeMask(0);
            return;
        }
        if (!_programAttached)
        {
            _passState->setAttributeAndModes(_program.get(), _programValue);
            _programAttached = true;
        }
    }
    traverse(node, visitor);
}

} // namespace osgrt
