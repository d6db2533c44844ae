#ifndef OSGRT_BENCH_TIMEDRENDER_H
#define OSGRT_BENCH_TIMEDRENDER_H

#include "GpuPassTimer.h"

#include "headless/GLInfo.h"

#include <osg/Image>
#include <osg/Vec3d>
#include <osg/ref_ptr>

#include <string>
#include <vector>

namespace osgrt::bench
{

/// One headless render of a scene file.
struct RenderRequest
{
    std::string sceneFile; ///< anything osgDB reads, e.g. "default.osgt.raytrace"
    std::string readerOptions;
    int width = 320;
    int height = 240;
    /// Timed frames; one untimed frame before them compiles the shaders and uploads the scene.
    unsigned int frames = 5;
    /// The TrackballManipulator's home view (osgviewer's start view), or eye, center, up.
    bool homeCamera = true;
    osg::Vec3d eye, center, up;
};

struct RenderResult
{
    bool ok = false;
    std::string error; ///< why it failed, naming the file
    /// One per timed frame.
    std::vector<GpuFrameTime> gpuTimes;
    /// Wall-clock time of each timed viewer.frame(): cull, draw and the timer's fences.
    std::vector<double> wallMs;
    /// The last frame's float colour buffer (rows bottom to top, as osg::Image stores them).
    osg::ref_ptr<osg::Image> image;
    GLInfo gl;
};

/// Loads request.sceneFile, renders it offscreen as osgrt-render does, with the timers of
/// GpuPassTimer on the reflection pass, and reads the last frame back unclamped. GL errors are
/// counted by whatever GLErrorCounter is installed.
RenderResult renderTimed(const RenderRequest& request);

/// request.sceneFile loaded once per option string of `variants` (each one's reader options),
/// all in one viewer under an osg::Switch that shows one per frame in turn: request.frames
/// rounds of every variant, after one untimed round. A machine's changing load then falls on
/// every variant alike, so the ratio of two variants' times is measured side by side, frame by
/// frame. One result per variant, in order; gpuTimes and wallMs hold its frames, image is
/// empty (the captures are renderTimed's). ok false (error set) when any fails to load or render.
std::vector<RenderResult> renderAlternating(const RenderRequest& request,
                                            const std::vector<std::string>& variants);

} // namespace osgrt::bench

#endif
