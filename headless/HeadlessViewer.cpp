#include "headless/HeadlessViewer.h"

#include <osg/DisplaySettings>
#include <osg/State>
#include <osg/Viewport>

namespace osgrt
{

osg::ref_ptr<HeadlessGraphicsContext>
setUpHeadlessViewer(osgViewer::Viewer& viewer, const HeadlessSettings& settings, std::string& error)
{
    osg::DisplaySettings* displaySettings = viewer.getDisplaySettings()
                                                ? viewer.getDisplaySettings()
                                                : osg::DisplaySettings::instance().get();

    osg::ref_ptr<osg::GraphicsContext::Traits> traits =
        new osg::GraphicsContext::Traits(displaySettings);
    traits->x = 0;
    traits->y = 0;
    traits->width = settings.width;
    traits->height = settings.height;
    traits->windowDecoration = false;
    traits->doubleBuffer = false;
    traits->pbuffer = true;
    traits->red = traits->green = traits->blue = traits->alpha = 8;
    traits->depth = 24;
    traits->stencil = 8;
    traits->glContextVersion = settings.glVersion;

    osg::ref_ptr<HeadlessGraphicsContext> context = createHeadlessGraphicsContext(traits.get());
    if (!context->valid())
    {
        error = context->getError();
        return nullptr;
    }
    context->getState()->setCheckForGLErrors(osg::State::ONCE_PER_ATTRIBUTE);

    viewer.setThreadingModel(osgViewer::ViewerBase::SingleThreaded);

    osg::Camera* camera = viewer.getCamera();
    camera->setGraphicsContext(context.get());

    // What osgViewer's SingleWindow::configure() does once its window exists.
    double fovy = 0.0, aspectRatio = 0.0, zNear = 0.0, zFar = 0.0;
    if (camera->getProjectionMatrixAsPerspective(fovy, aspectRatio, zNear, zFar) &&
        aspectRatio > 0.0)
    {
        const double aspectRatioChange =
            (double(traits->width) / double(traits->height)) / aspectRatio;
        if (aspectRatioChange != 1.0)
            camera->getProjectionMatrix() *= osg::Matrix::scale(1.0 / aspectRatioChange, 1.0, 1.0);
    }
    camera->setViewport(new osg::Viewport(0, 0, traits->width, traits->height));
    camera->setDrawBuffer(context->getRenderBuffer());
    camera->setReadBuffer(context->getRenderBuffer());

    return context;
}

} // namespace osgrt
