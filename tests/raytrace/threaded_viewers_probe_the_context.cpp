// In osgViewer's threaded models the cull runs where the context is not current, so pass 2's
// context probe (GL_MAX_TEXTURE_BUFFER_SIZE, the program's link) runs as an operation of the
// context and pass 2 starts a frame or two later. For each threading model, after a few frames:
//   reflections on (no argument): the image equals the single-threaded one, which differs from
//     the plain model's (the reflections are there), with no GL error and no plugin message;
//   --expect-off (run with the limit-lowering shim preloaded): the image equals the plain
//     model's, with exactly one osgdb_raytrace warning per load and no GL error.
// usage: threaded_viewers_probe_the_context MODEL [--expect-off]
//        (renders MODEL and MODEL.raytrace; needs OSG_LIBRARY_PATH to find the plugin)

#include "headless/FramebufferCapture.h"
#include "headless/HeadlessViewer.h"

#include <osg/Notify>
#include <osgDB/ReadFile>
#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

#include <atomic>
#include <cstring>
#include <iostream>
#include <string>

namespace
{

/// Counts OSG's GL error reports and the plugin's messages, and shows every message.
class MessageCounter : public osg::NotifyHandler
{
public:
    void notify(osg::NotifySeverity, const char* message) override
    {
        const std::string text = message;
        if (text.find("detected OpenGL error") != std::string::npos) ++glErrors;
        if (text.rfind("osgdb_raytrace: ", 0) == 0) ++pluginMessages;
        std::cerr << text;
    }
    std::atomic<unsigned int> glErrors{0};
    std::atomic<unsigned int> pluginMessages{0};
};

int failures = 0;

void expect(bool condition, const std::string& what)
{
    std::cout << (condition ? "ok: " : "FAIL: ") << what << std::endl;
    if (!condition) ++failures;
}

/// Renders `file` for `frames` frames under `model` and reads the last one back.
osg::ref_ptr<osg::Image> render(const std::string& file,
                                osgViewer::ViewerBase::ThreadingModel model)
{
    osg::ref_ptr<osg::Node> scene = osgDB::readRefNodeFile(file);
    if (!scene) return nullptr;
    osgViewer::Viewer viewer;
    viewer.setCameraManipulator(new osgGA::TrackballManipulator);
    viewer.setSceneData(scene.get());
    osgrt::HeadlessSettings settings;
    settings.width = 96;
    settings.height = 72;
    std::string error;
    if (!osgrt::setUpHeadlessViewer(viewer, settings, error))
    {
        std::cout << "no context: " << error << std::endl;
        return nullptr;
    }
    viewer.setThreadingModel(model);
    viewer.realize();
    // The probe runs after the first frame's draw in threaded models; the reflections show from
    // the frame after the one that reads its answer.
    const int frames = 6;
    for (int frame = 0; frame < frames; ++frame)
        viewer.frame();
    viewer.stopThreading();
    osg::ref_ptr<osg::Image> image = osgrt::captureFramebuffer(*viewer.getCamera(), error);
    if (!image) std::cout << "no image: " << error << std::endl;
    return image;
}

bool sameImage(const osg::Image& a, const osg::Image& b)
{
    return a.s() == b.s() && a.t() == b.t() && a.getTotalSizeInBytes() == b.getTotalSizeInBytes() &&
           std::memcmp(a.data(), b.data(), a.getTotalSizeInBytes()) == 0;
}

const char* name(osgViewer::ViewerBase::ThreadingModel model)
{
    switch (model)
    {
    case osgViewer::ViewerBase::SingleThreaded:
        return "SingleThreaded";
    case osgViewer::ViewerBase::CullDrawThreadPerContext:
        return "CullDrawThreadPerContext";
    case osgViewer::ViewerBase::DrawThreadPerContext:
        return "DrawThreadPerContext";
    case osgViewer::ViewerBase::CullThreadPerCameraDrawThreadPerContext:
        return "CullThreadPerCameraDrawThreadPerContext";
    default:
        return "another model";
    }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[2]) != "--expect-off"))
    {
        std::cerr << "usage: " << argv[0] << " MODEL [--expect-off]" << std::endl;
        return 2;
    }
    const std::string model = argv[1];
    const bool expectOff = argc == 3;

    osg::ref_ptr<MessageCounter> counter = new MessageCounter;
    osg::setNotifyHandler(counter.get());
    osg::setNotifyLevel(osg::NOTICE);

    osg::ref_ptr<osg::Image> plain = render(model, osgViewer::ViewerBase::SingleThreaded);
    osg::ref_ptr<osg::Image> single =
        render(model + ".raytrace", osgViewer::ViewerBase::SingleThreaded);
    if (!plain || !single)
    {
        std::cout << "FAIL: cannot render " << model << std::endl;
        return 1;
    }
    if (expectOff)
        expect(sameImage(*single, *plain), "SingleThreaded: the plain model's image");
    else
        expect(!sameImage(*single, *plain), "SingleThreaded: reflections change the image");

    unsigned int loads = 1;
    for (osgViewer::ViewerBase::ThreadingModel threading :
         {osgViewer::ViewerBase::CullDrawThreadPerContext,
          osgViewer::ViewerBase::DrawThreadPerContext,
          osgViewer::ViewerBase::CullThreadPerCameraDrawThreadPerContext})
    {
        osg::ref_ptr<osg::Image> image = render(model + ".raytrace", threading);
        ++loads;
        expect(image && sameImage(*image, expectOff ? *plain : *single),
               std::string(name(threading)) +
                   (expectOff ? ": the plain model's image" : ": the single-threaded image"));
    }
    expect(counter->glErrors == 0, std::to_string(counter->glErrors) + " GL errors");
    const unsigned int messages = counter->pluginMessages;
    expect(messages == (expectOff ? loads : 0u), std::to_string(messages) +
                                                     " osgdb_raytrace messages in " +
                                                     std::to_string(loads) + " loads");
    osg::setNotifyHandler(new osg::StandardNotifyHandler);
    return failures == 0 ? 0 : 1;
}
