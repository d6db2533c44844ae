#ifndef OSGRT_GRAPH_CONTEXTPROBE_H
#define OSGRT_GRAPH_CONTEXTPROBE_H

#include <OpenThreads/Mutex>
#include <osg/GL>
#include <osg/GraphicsThread>
#include <osg/Program>
#include <osg/State>
#include <osg/ref_ptr>

#include <string>

namespace osgrt
{

/// What pass 2 must know of a context before it draws, and can only learn with the context
/// current: its GL_MAX_TEXTURE_BUFFER_SIZE and whether pass 2's program compiles and links there.
struct ContextFindings
{
    /// 0 where the context has no buffer textures.
    GLint maxTextureBufferTexels = 0;
    /// Free video memory for buffer objects as the driver reports it (KiB), where an extension
    /// reports it: GL_NVX_gpu_memory_info's currently available memory, or GL_ATI_meminfo's
    /// free VBO memory. 0 and empty elsewhere.
    GLint freeVideoMemoryKiB = 0;
    std::string videoMemoryExtension;
    bool programLinked = false;
    /// When it does not link: the failing shader's name and the first line of its log (or of the
    /// program's link log).
    std::string programProblem;
};

/// Reads the findings from the context current in this thread, whose osg::State is `state`.
/// Compiling and linking `program` here, before any draw uses it, is what lets a shader that
/// does not build switch pass 2 off instead of drawing with no program and a GL error per uniform.
ContextFindings probeCurrentContext(osg::State& state, osg::Program& program);

/// probeCurrentContext as an operation for a context that is not current in the cull thread
/// (osgViewer's threaded models): add it to the context (GraphicsContext::add), which runs it in
/// its own thread with the context current, then poll done().
class ContextProbeOperation : public osg::GraphicsOperation
{
public:
    explicit ContextProbeOperation(osg::Program* program);

    void operator()(osg::GraphicsContext* context) override;

    bool done() const;
    ContextFindings findings() const;

private:
    osg::ref_ptr<osg::Program> _program;
    mutable OpenThreads::Mutex _mutex;
    bool _done = false;
    ContextFindings _findings;
};

} // namespace osgrt

#endif
