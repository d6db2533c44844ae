#include "TimedRender.h"

#include "cli/SceneLoader.h"
#include "graph/RaytraceGraph.h"
#include "headless/FramebufferCapture.h"
#include "headless/HeadlessViewer.h"

#include <osg/Group>
#include <osg/Switch>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include <chrono>
#include <iostream>

namespace osgrt::bench
{
namespace
{

/// The viewer of a timed render: `root` as its scene, the request's size and camera, the pass
/// timer on `timed` (whose cull creates the reflection bin), realized; null (error set) when no
/// context could be made current. The context is released again.
osg::ref_ptr<HeadlessGraphicsContext> setUpTimedViewer(osgViewer::Viewer& viewer,
                                                       const RenderRequest& request,
                                                       osg::Node& root, GpuPassTimer& timer,
                                                       GLInfo& gl, std::string& error)
{
    if (request.homeCamera) viewer.setCameraManipulator(new osgGA::TrackballManipulator);
    viewer.setSceneData(&root);
    HeadlessSettings settings;
    settings.width = request.width;
    settings.height = request.height;
    osg::ref_ptr<HeadlessGraphicsContext> context = setUpHeadlessViewer(viewer, settings, error);
    if (!context) return nullptr;
    if (!request.homeCamera)
        viewer.getCamera()->setViewMatrixAsLookAt(request.eye, request.center, request.up);
    timer.install(*viewer.getCamera(), root);
    viewer.realize();
    if (!viewer.isRealized() || !context->makeCurrent())
    {
        error = "cannot use the offscreen OpenGL context: " + context->getError();
        return nullptr;
    }
    gl = queryCurrentGLInfo();
    // Once per run, as osgrt-render prints them: every render of a run uses the same backend.
    static bool printed = false;
    if (!printed)
    {
        printBackend(std::cout, "osgrt-bench", *context);
        printGLInfo(std::cout, "osgrt-bench", gl);
        printed = true;
    }
    context->releaseContext();
    return context;
}

} // namespace

RenderResult renderTimed(const RenderRequest& request)
{
    RenderResult result;
    const SceneLoadResult loaded = loadScene(request.sceneFile, request.readerOptions);
    if (loaded.status != SceneLoadStatus::Loaded)
    {
        result.error = loaded.error;
        return result;
    }

    // The timer's cull callback goes on a group of our own, not on the loaded root, whose
    // callbacks belong to the plugin.
    osg::ref_ptr<osg::Group> timed = new osg::Group;
    timed->addChild(loaded.scene.get());

    osgViewer::Viewer viewer;
    osg::ref_ptr<GpuPassTimer> timer = new GpuPassTimer(reflectionPassBinNumber);
    if (!setUpTimedViewer(viewer, request, *timed, *timer, result.gl, result.error)) return result;

    // Every frame at simulation time 0: animated scenes hold the pose the CPU reference is
    // collected in (placeAnimationsAtTimeZero), so accuracy compares the same scene.
    viewer.frame(0.0);
    timer->clear();
    for (unsigned int frame = 0; frame < request.frames; ++frame)
    {
        const auto start = std::chrono::steady_clock::now();
        viewer.frame(0.0);
        const std::chrono::duration<double, std::milli> wall =
            std::chrono::steady_clock::now() - start;
        result.wallMs.push_back(wall.count());
    }
    result.gpuTimes = timer->frames();

    result.image = captureFramebuffer(*viewer.getCamera(), result.error);
    if (!result.image)
    {
        result.error = "'" + request.sceneFile + "': cannot read the frame back: " + result.error;
        return result;
    }
    result.ok = true;
    return result;
}

std::vector<RenderResult> renderAlternating(const RenderRequest& request,
                                            const std::vector<std::string>& variants)
{
    std::vector<RenderResult> results(variants.size());
    auto failAll = [&results](const std::string& error)
    {
        for (RenderResult& result : results)
        {
            result.ok = false;
            result.error = error;
        }
        return results;
    };
    // The timer's cull callback goes on the switch, which culls only the variant shown: each
    // frame's reflection bin is that variant's.
    osg::ref_ptr<osg::Switch> shown = new osg::Switch;
    for (const std::string& options : variants)
    {
        const SceneLoadResult loaded = loadScene(request.sceneFile, options);
        if (loaded.status != SceneLoadStatus::Loaded) return failAll(loaded.error);
        shown->addChild(loaded.scene.get(), false);
    }
    if (variants.empty()) return results;

    osgViewer::Viewer viewer;
    osg::ref_ptr<GpuPassTimer> timer = new GpuPassTimer(reflectionPassBinNumber);
    GLInfo gl;
    std::string error;
    if (!setUpTimedViewer(viewer, request, *shown, *timer, gl, error)) return failAll(error);

    // The untimed round compiles every variant's program and uploads its scene.
    for (unsigned int round = 0; round <= request.frames; ++round)
        for (std::size_t v = 0; v < variants.size(); ++v)
        {
            shown->setSingleChildOn(unsigned(v));
            timer->clear();
            const auto start = std::chrono::steady_clock::now();
            viewer.frame(0.0);
            const std::chrono::duration<double, std::milli> wall =
                std::chrono::steady_clock::now() - start;
            if (round == 0) continue;
            results[v].wallMs.push_back(wall.count());
            for (const GpuFrameTime& time : timer->frames())
                results[v].gpuTimes.push_back(time);
        }
    for (RenderResult& result : results)
    {
        result.gl = gl;
        result.ok = true;
    }
    return results;
}

} // namespace osgrt::bench
