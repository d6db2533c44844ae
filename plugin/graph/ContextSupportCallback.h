#ifndef OSGRT_GRAPH_CONTEXTSUPPORTCALLBACK_H
#define OSGRT_GRAPH_CONTEXTSUPPORTCALLBACK_H

#include <OpenThreads/Mutex>
#include <osg/NodeCallback>
#include <osg/Program>
#include <osg/StateSet>
#include <osg/ref_ptr>

#include <string>

namespace osg
{
class GLExtensions;
}

namespace osgrt
{

/// Cull callback on pass 2 that gives it its program only in a context that can run it: pass 2
/// needs buffer textures (GL 3.1 or GL_ARB_texture_buffer_object) and GLSL 3.30
/// (floatBitsToInt, `#version 330 compatibility`). Elsewhere pass 2 is switched off (node mask
/// 0) with one OSG_WARN saying why, and the model shows without reflections.
///
/// Why in the cull and not when the graph is built: only then is the context known (realize has
/// made it current, which sets up its GLExtensions). And why the program is attached here rather
/// than just skipped: osgViewer compiles every StateSet of the scene at realize, before any
/// cull; with the program there, an unsupported context would report a failed link and a GL
/// error per uniform. Until the first cull decides, pass 2 draws nothing.
///
/// The decision is the node's: with several contexts, one unsupported context turns pass 2 off
/// in all of them (a mutex makes concurrent culls safe).
class ContextSupportCallback : public osg::NodeCallback
{
public:
    ContextSupportCallback(osg::StateSet* passState, osg::Program* program,
                           osg::StateAttribute::OverrideValue programValue);

    void operator()(osg::Node* node, osg::NodeVisitor* visitor) override;

    /// Empty when a context with these extensions can run pass 2, else the reason.
    static std::string unsupportedReason(const osg::GLExtensions& extensions,
                                         unsigned int contextID);

private:
    osg::ref_ptr<osg::StateSet> _passState;
    osg::ref_ptr<osg::Program> _program;
    osg::StateAttribute::OverrideValue _programValue;
    OpenThreads::Mutex _mutex;
    bool _programAttached = false;
};

} // namespace osgrt

#endif
