#include "FullViewportViewer.h"

namespace osgrt::test
{

osg::ref_ptr<HeadlessGraphicsContext> setUpFullViewportViewer(osgViewer::Viewer& viewer, int width,
                                                              int height, std::string& error)
{
    HeadlessSettings settings;
    settings.width = width;
    settings.height = height;
    osg::ref_ptr<HeadlessGraphicsContext> context = setUpHeadlessViewer(viewer, settings, error);
    if (!context) return nullptr;
    osg::Camera* camera = viewer.getCamera();
    camera->setProjectionMatrixAsOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    camera->setViewMatrix(osg::Matrix::identity());
    camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
    return context;
}

} // namespace osgrt::test
