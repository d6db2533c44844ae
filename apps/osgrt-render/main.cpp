// osgrt-render: renders a scene offscreen as osgviewer would show it and writes the float
// framebuffer. See renderUsage() in RenderOptions.cpp for the command line.

#include "ExitCodes.h"
#include "ImageOutput.h"
#include "RenderOptions.h"

#include "cli/ArgumentCursor.h"
#include "cli/SceneLoader.h"
#include "cli/ToolVersion.h"
#include "headless/FramebufferCapture.h"
#include "headless/GLErrorCounter.h"
#include "headless/GLInfo.h"
#include "headless/HeadlessViewer.h"

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include <exception>
#include <iostream>

namespace
{

const char* const program = "osgrt-render";

int fail(int exitCode, const std::string& message)
{
    std::cerr << program << ": " << message << std::endl;
    return exitCode;
}

int render(const osgrt::RenderOptions& options)
{
    osg::ref_ptr<osgrt::GLErrorCounter> glErrors = osgrt::installGLErrorCounter();
    std::string error;

    // Fail before a possibly long render when an output could never be written.
    for (const std::string* output : {&options.outputFile, &options.previewFile})
        if (!output->empty() && !osgrt::canWriteImageFile(*output, error))
            return fail(osgrt::RENDER_OUTPUT_FAILED, error);

    const osgrt::SceneLoadResult loaded =
        osgrt::loadScene(options.sceneFile, options.readerOptions);
    if (loaded.status != osgrt::SceneLoadStatus::Loaded)
        return fail(loaded.status == osgrt::SceneLoadStatus::NotFound
                        ? osgrt::RENDER_SCENE_NOT_FOUND
                        : osgrt::RENDER_SCENE_UNREADABLE,
                    loaded.error);

    // Same order as osgviewer: manipulator, scene, then the window (here the offscreen context).
    osgViewer::Viewer viewer;
    if (options.homeCamera) viewer.setCameraManipulator(new osgGA::TrackballManipulator);
    viewer.setSceneData(loaded.scene.get());

    osgrt::HeadlessSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.glVersion = options.glVersion;
    osg::ref_ptr<osgrt::HeadlessGraphicsContext> context =
        osgrt::setUpHeadlessViewer(viewer, settings, error);
    if (!context)
        return fail(osgrt::RENDER_CONTEXT_FAILED,
                    "cannot create the offscreen OpenGL context: " + error);
    if (!options.homeCamera)
        viewer.getCamera()->setViewMatrixAsLookAt(options.eye, options.center, options.up);

    viewer.realize();
    if (!viewer.isRealized() || !context->makeCurrent())
        return fail(osgrt::RENDER_CONTEXT_FAILED, "cannot use the offscreen OpenGL " +
                                                      options.glVersion +
                                                      " context: " + context->getError());
    osgrt::printBackend(std::cout, program, *context);
    osgrt::printGLInfo(std::cout, program, osgrt::queryCurrentGLInfo());
    context->releaseContext();
    std::cout << program << ": colour buffer: "
              << (context->getColorBufferType() == GL_FLOAT ? "32-bit float" : "8-bit (fallback)")
              << std::endl;

    for (unsigned int frame = 0; frame < options.frames; ++frame)
    {
        if (options.frameTime >= 0.0)
            viewer.frame(frame * options.frameTime);
        else
            viewer.frame();
    }

    osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*viewer.getCamera(), error);
    if (!image) return fail(osgrt::RENDER_READBACK_FAILED, "cannot read the frame back: " + error);

    if (!options.outputFile.empty() && !osgrt::writeImage(*image, options.outputFile, error))
        return fail(osgrt::RENDER_OUTPUT_FAILED, error);
    if (!options.previewFile.empty() &&
        !osgrt::writeImage(*osgrt::makePreview(*image), options.previewFile, error))
        return fail(osgrt::RENDER_OUTPUT_FAILED, error);

    const unsigned int errorCount = glErrors->getCount();
    std::cout << program << ": GL errors detected: " << errorCount << std::endl;
    glErrors->uninstall();
    if (options.strict && errorCount > 0)
        return fail(osgrt::RENDER_GL_ERRORS,
                    "--strict: OSG detected " + std::to_string(errorCount) + " OpenGL error(s)");
    return osgrt::RENDER_OK;
}

} // namespace

int main(int argc, char** argv)
{
    osgrt::RenderOptions options;
    std::string error;
    switch (osgrt::parseRenderOptions(argc, argv, options, error))
    {
    case osgrt::ParseResult::ShowHelp:
        std::cout << osgrt::renderUsage();
        return osgrt::RENDER_OK;
    case osgrt::ParseResult::ShowVersion:
        std::cout << osgrt::cli::versionText(program);
        return osgrt::RENDER_OK;
    case osgrt::ParseResult::Invalid:
        return osgrt::cli::reportUsageError(program, error);
    case osgrt::ParseResult::Run:
        break;
    }

    try
    {
        return render(options);
    }
    catch (const std::exception& exception)
    {
        return fail(osgrt::RENDER_READBACK_FAILED, std::string("rendering '") + options.sceneFile +
                                                       "' failed: " + exception.what());
    }
}
