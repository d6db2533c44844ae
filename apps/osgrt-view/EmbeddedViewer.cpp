#include "EmbeddedViewer.h"

#include <osg/DisplaySettings>
#include <osg/State>
#include <osg/Viewport>
#include <osgGA/DriveManipulator>
#include <osgGA/FirstPersonManipulator>
#include <osgGA/FlightManipulator>
#include <osgGA/KeySwitchMatrixManipulator>
#include <osgGA/OrbitManipulator>
#include <osgGA/SphericalManipulator>
#include <osgGA/StateSetManipulator>
#include <osgGA/TerrainManipulator>
#include <osgGA/TrackballManipulator>
#include <osgViewer/ViewerEventHandlers>

namespace osgrt
{

osg::ref_ptr<osgViewer::GraphicsWindowEmbedded>
setUpEmbeddedViewer(osgViewer::Viewer& viewer, int width, int height, int samples)
{
    osg::ref_ptr<osg::GraphicsContext::Traits> traits =
        new osg::GraphicsContext::Traits(osg::DisplaySettings::instance().get());
    traits->x = 0;
    traits->y = 0;
    traits->width = width;
    traits->height = height;
    traits->doubleBuffer = true; // ScreenCaptureHandler reads GL_BACK because of it
    traits->red = traits->green = traits->blue = traits->alpha = 8;
    traits->depth = 24;
    traits->stencil = 8;
    traits->samples = samples;
    traits->sampleBuffers = samples > 0 ? 1 : 0;

    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window =
        new osgViewer::GraphicsWindowEmbedded(traits.get());
    window->getState()->setCheckForGLErrors(osg::State::ONCE_PER_ATTRIBUTE);

    // The GLFW context belongs to the main thread; OSG must draw there too.
    viewer.setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    osg::Camera* camera = viewer.getCamera();
    camera->setGraphicsContext(window.get());

    // What osgViewer's SingleWindow::configure() does once its window exists (the same as
    // headless/HeadlessViewer.cpp, so both start from one projection).
    double fovy = 0.0, aspectRatio = 0.0, zNear = 0.0, zFar = 0.0;
    if (camera->getProjectionMatrixAsPerspective(fovy, aspectRatio, zNear, zFar) &&
        aspectRatio > 0.0)
    {
        const double aspectRatioChange = (double(width) / double(height)) / aspectRatio;
        if (aspectRatioChange != 1.0)
            camera->getProjectionMatrix() *= osg::Matrix::scale(1.0 / aspectRatioChange, 1.0, 1.0);
    }
    camera->setViewport(new osg::Viewport(0, 0, width, height));
    camera->setDrawBuffer(GL_BACK);
    camera->setReadBuffer(GL_BACK);
    window->getEventQueue()->windowResize(0, 0, width, height);
    return window;
}

void addOsgviewerHandlers(osgViewer::Viewer& viewer)
{
    // osgviewer's manipulators, trackball first (key 1), so the start view is the trackball's
    // home, the same as osgrt-render --home.
    osg::ref_ptr<osgGA::KeySwitchMatrixManipulator> manipulators =
        new osgGA::KeySwitchMatrixManipulator;
    manipulators->addMatrixManipulator('1', "Trackball", new osgGA::TrackballManipulator);
    manipulators->addMatrixManipulator('2', "Flight", new osgGA::FlightManipulator);
    manipulators->addMatrixManipulator('3', "Drive", new osgGA::DriveManipulator);
    manipulators->addMatrixManipulator('4', "Terrain", new osgGA::TerrainManipulator);
    manipulators->addMatrixManipulator('5', "Orbit", new osgGA::OrbitManipulator);
    manipulators->addMatrixManipulator('6', "FirstPerson", new osgGA::FirstPersonManipulator);
    manipulators->addMatrixManipulator('7', "Spherical", new osgGA::SphericalManipulator);
    viewer.setCameraManipulator(manipulators.get());

    viewer.addEventHandler(
        new osgGA::StateSetManipulator(viewer.getCamera()->getOrCreateStateSet()));
    viewer.addEventHandler(new osgViewer::StatsHandler);
    viewer.addEventHandler(new osgViewer::HelpHandler);
    viewer.addEventHandler(new osgViewer::RecordCameraPathHandler);
    viewer.addEventHandler(new osgViewer::LODScaleHandler);
    // 'c'; the fork's ScreenCaptureHandler saves to OSG_SCREEN_CAPTURE_FILE when it is set
    // (osg-patches/0004).
    viewer.addEventHandler(new osgViewer::ScreenCaptureHandler);
}

} // namespace osgrt
