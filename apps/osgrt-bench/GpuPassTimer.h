#ifndef OSGRT_BENCH_GPUPASSTIMER_H
#define OSGRT_BENCH_GPUPASSTIMER_H

#include <osg/Camera>
#include <osg/Node>
#include <osg/Referenced>

#include <chrono>
#include <vector>

namespace osgrt::bench
{

/// Time to complete the GL work of one frame and of its reflection pass, in milliseconds.
struct GpuFrameTime
{
    /// From the camera's initial draw callback (before the clear) to its final draw callback.
    double frameMs = 0.0;
    /// The draw of the reflection pass's render bin; negative when the frame had none (a scene
    /// without `.raytrace`).
    double reflectionPassMs = -1.0;
};

/// Times every frame of one camera, and render bin `binNumber` in it (the raytrace graph's
/// reflection pass), by glFinish fences read on the steady clock: at the frame's start, before
/// and after the bin, at the frame's end.
///
/// Not GL timer queries: on llvmpipe (Mesa 22.3) they do not measure this. It bins a frame's
/// draws and shades fragments later on its rasterizer threads; GL_TIMESTAMP put whole frames at
/// a few microseconds, and GL_TIME_ELAPSED gave microseconds for some scenes and twice the wall
/// time for others. A glFinish drains the pipeline, so each interval is the completion time of
/// its own commands on any driver, at the cost of three drains a frame: fine for measuring,
/// not for a frame-rate-critical application.
///
/// The bin is bracketed by an osgUtil::RenderBin DrawCallback around
/// RenderBin::drawImplementation, so the pass's state changes (program, buffer textures) count
/// towards it; render bins are rebuilt by every cull, so a cull callback on the timed subgraph
/// puts the draw callback on the new bin each frame.
class GpuPassTimer : public osg::Referenced
{
public:
    explicit GpuPassTimer(int binNumber);

    /// Installs the draw callbacks on `camera` (replacing its initial and final draw callbacks)
    /// and the cull callback on `timedSubgraph`, the node whose cull creates the bin.
    void install(osg::Camera& camera, osg::Node& timedSubgraph);

    /// One entry per drawn frame, in order.
    const std::vector<GpuFrameTime>& frames() const { return _frames; }
    void clear() { _frames.clear(); }

private:
    friend struct FrameStartCallback;
    friend struct FrameEndCallback;
    friend struct BinDrawCallback;
    friend struct BinCallbackInstaller;

    /// glFinish, then the steady clock in milliseconds since construction.
    double finishAndRead();

    int _binNumber;
    std::chrono::steady_clock::time_point _epoch;
    double _frameStart = 0.0;
    double _passStart = 0.0;
    double _passEnd = 0.0;
    bool _passDrawn = false;
    std::vector<GpuFrameTime> _frames;
};

} // namespace osgrt::bench

#endif
