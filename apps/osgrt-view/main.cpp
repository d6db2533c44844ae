// osgrt-view: osgviewer in a GLFW window (X11 or Wayland, whichever libglfw.so.3 the system
// has), on osgViewer::GraphicsWindowEmbedded. See viewUsage() in ViewOptions.cpp.

#include "DropHandler.h"
#include "EmbeddedViewer.h"
#include "FullscreenKeyHandler.h"
#include "GLEntryPoints.h"
#include "GlfwEventBridge.h"
#include "GlfwWindow.h"
#include "ViewOptions.h"

#include "cli/ArgumentCursor.h"
#include "cli/SceneLoader.h"
#include "cli/ToolVersion.h"
#include "headless/FramebufferCapture.h"
#include "headless/GLErrorCounter.h"
#include "headless/GLInfo.h"
#include "osgrt-render/ExitCodes.h"
#include "osgrt-render/ImageOutput.h"

#include <GLFW/glfw3.h>
#include <osg/Group>

#include <exception>
#include <iostream>

namespace
{

const char* const program = "osgrt-view";

int fail(int exitCode, const std::string& message)
{
    std::cerr << program << ": " << message << std::endl;
    return exitCode;
}

// Loads every file; several become children of one group, as osgviewer shows them.
int loadScenes(const osgrt::ViewOptions& options, osg::ref_ptr<osg::Node>& scene)
{
    osg::ref_ptr<osg::Group> group = new osg::Group;
    for (const std::string& file : options.sceneFiles)
    {
        const osgrt::SceneLoadResult loaded = osgrt::loadScene(file, options.readerOptions);
        if (loaded.status != osgrt::SceneLoadStatus::Loaded)
            return fail(loaded.status == osgrt::SceneLoadStatus::NotFound
                            ? osgrt::RENDER_SCENE_NOT_FOUND
                            : osgrt::RENDER_SCENE_UNREADABLE,
                        loaded.error);
        group->addChild(loaded.scene.get());
    }
    scene = group->getNumChildren() == 1 ? group->getChild(0) : group.get();
    return osgrt::RENDER_OK;
}

bool anyRaytraced(const std::vector<std::string>& files)
{
    for (const std::string& file : files)
        if (osgrt::isRaytraceName(file)) return true;
    return false;
}

int view(const osgrt::ViewOptions& options)
{
    osg::ref_ptr<osgrt::GLErrorCounter> glErrors = osgrt::installGLErrorCounter();
    std::string error;
    if (!options.screenshotFile.empty() && !osgrt::canWriteImageFile(options.screenshotFile, error))
        return fail(osgrt::RENDER_OUTPUT_FAILED, error);

    osg::ref_ptr<osg::Node> scene;
    if (const int status = loadScenes(options, scene)) return status;

    osgrt::WindowSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.fullscreen = options.fullscreen;
    settings.samples = options.samples;
    settings.vsync = options.vsync;
    settings.title = std::string(program) + ": " + options.sceneFiles.front();
    std::unique_ptr<osgrt::GlfwWindow> window = osgrt::GlfwWindow::create(settings, error);
    if (!window) return fail(osgrt::RENDER_CONTEXT_FAILED, error);

    int width = 0, height = 0;
    window->framebufferSize(width, height);
    osgViewer::Viewer viewer;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> osgWindow =
        osgrt::setUpEmbeddedViewer(viewer, width, height, options.samples);
    osgrt::addOsgviewerHandlers(viewer);
    osgrt::GlfwWindow* windowPointer = window.get();
    viewer.addEventHandler(
        new osgrt::FullscreenKeyHandler([windowPointer] { windowPointer->toggleFullscreen(); }));
    viewer.setSceneData(scene.get());

    osgrt::DropHandler dropHandler(
        anyRaytraced(options.sceneFiles),
        [&options](const std::string& name, std::string& loadError) -> osg::ref_ptr<osg::Node>
        {
            osgrt::SceneLoadResult loaded = osgrt::loadScene(name, options.readerOptions);
            loadError = loaded.error;
            return loaded.status == osgrt::SceneLoadStatus::Loaded ? loaded.scene : nullptr;
        },
        [&viewer](osg::Node& dropped)
        {
            viewer.setSceneData(&dropped);
            viewer.home();
        });
    osgrt::GlfwEventBridge bridge(window->handle(), *osgWindow,
                                  [&dropHandler](const std::vector<std::string>& paths)
                                  {
                                      std::string dropError;
                                      if (dropHandler.drop(paths, dropError))
                                          std::cout << program << ": loaded dropped "
                                                    << dropHandler.currentSceneName() << std::endl;
                                      else
                                          std::cerr << program << ": " << dropError
                                                    << " (the scene shown stays)" << std::endl;
                                  });

    viewer.realize();
    if (!viewer.isRealized())
        return fail(osgrt::RENDER_CONTEXT_FAILED, "the viewer did not realize");
    std::cout << program << ": window: " << window->describe() << ", framebuffer " << width << "x"
              << height << std::endl;
    osgrt::printGLInfo(std::cout, program, osgrt::queryCurrentGLInfo());
    std::cout << program << ": GL entry points: " << osgrt::glEntryPointLibrary()
              << ", libOSMesa loaded: " << (osgrt::osmesaLoaded() ? "yes" : "no") << std::endl;

    int status = osgrt::RENDER_OK;
    unsigned int frames = 0;
    while (!viewer.done())
    {
        glfwPollEvents();
        viewer.frame();
        ++frames;
        if (!options.screenshotFile.empty() && frames >= options.frames)
        {
            // Before the swap: the frame is in the back buffer, which the camera reads.
            osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*viewer.getCamera(), error);
            if (!image)
                status =
                    fail(osgrt::RENDER_READBACK_FAILED, "cannot read the frame back: " + error);
            else if (!osgrt::writeImage(*image, options.screenshotFile, error))
                status = fail(osgrt::RENDER_OUTPUT_FAILED, error);
            else
                std::cout << program << ": wrote " << options.screenshotFile << " (" << image->s()
                          << "x" << image->t() << ", after " << frames << " frame(s))" << std::endl;
            viewer.setDone(true);
        }
        glfwSwapBuffers(window->handle());
        // Tests send input once this is printed: a drawn frame, not just a mapped window.
        if (frames == 1) std::cout << program << ": first frame shown" << std::endl;
    }

    const unsigned int errorCount = glErrors->getCount();
    std::cout << program << ": GL errors detected: " << errorCount << std::endl;
    glErrors->uninstall();
    if (status == osgrt::RENDER_OK && options.strict && errorCount > 0)
        return fail(osgrt::RENDER_GL_ERRORS,
                    "--strict: OSG detected " + std::to_string(errorCount) + " OpenGL error(s)");
    return status;
}

} // namespace

int main(int argc, char** argv)
{
    osgrt::ViewOptions options;
    std::string error;
    switch (osgrt::parseViewOptions(argc, argv, options, error))
    {
    case osgrt::ViewParseResult::ShowHelp:
        std::cout << osgrt::viewUsage();
        return osgrt::RENDER_OK;
    case osgrt::ViewParseResult::ShowVersion:
        std::cout << osgrt::cli::versionText(program);
        return osgrt::RENDER_OK;
    case osgrt::ViewParseResult::Invalid:
        return osgrt::cli::reportUsageError(program, error);
    case osgrt::ViewParseResult::Run:
        break;
    }
    try
    {
        return view(options);
    }
    catch (const std::exception& exception)
    {
        return fail(osgrt::RENDER_READBACK_FAILED, std::string("viewing '") +
                                                       options.sceneFiles.front() +
                                                       "' failed: " + exception.what());
    }
}
