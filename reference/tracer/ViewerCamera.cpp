#include "ViewerCamera.h"

#include <osgGA/TrackballManipulator>
#include <osgViewer/Viewer>

namespace osgrt::reference
{

bool ViewerCamera::create(osg::Node& scene, const CameraRequest& request, ViewerCamera& camera,
                          std::string& error)
{
    // apps/osgrt-render/main.cpp: manipulator first, then the scene (setSceneData computes the
    // manipulator's home position from the projection osg::View's constructor set up).
    osg::ref_ptr<osgViewer::Viewer> viewer = new osgViewer::Viewer;
    osg::ref_ptr<osgGA::TrackballManipulator> manipulator;
    if (request.home)
    {
        manipulator = new osgGA::TrackballManipulator;
        viewer->setCameraManipulator(manipulator.get());
    }
    viewer->setSceneData(&scene);

    // headless/HeadlessViewer.cpp, after osgViewer's SingleWindow::configure(): scale x so that
    // the projection's aspect ratio becomes the window's.
    osg::Camera* osgCamera = viewer->getCamera();
    double fovy = 0.0, aspectRatio = 0.0, zNear = 0.0, zFar = 0.0;
    if (!osgCamera->getProjectionMatrixAsPerspective(fovy, aspectRatio, zNear, zFar) ||
        aspectRatio <= 0.0)
    {
        error = "osgViewer's camera has no perspective projection (OSG_STEREO or a custom "
                "DisplaySettings?)";
        return false;
    }
    const double aspectRatioChange = (double(request.width) / double(request.height)) / aspectRatio;
    if (aspectRatioChange != 1.0)
        osgCamera->getProjectionMatrix() *= osg::Matrix::scale(1.0 / aspectRatioChange, 1.0, 1.0);

    // With a manipulator, osgViewer's update traversal sets the view matrix to its inverse
    // matrix every frame; without one osgrt-render sets a look-at view after the set-up.
    if (manipulator)
        osgCamera->setViewMatrix(manipulator->getInverseMatrix());
    else
        osgCamera->setViewMatrixAsLookAt(request.eye, request.center, request.up);

    camera._width = request.width;
    camera._height = request.height;
    camera._view = osgCamera->getViewMatrix();
    camera._inverseView = osg::Matrixd::inverse(camera._view);
    camera._projection = osgCamera->getProjectionMatrix();
    camera._inverseProjection = osg::Matrixd::inverse(camera._projection);
    camera._clearColour = osgCamera->getClearColor();
    return true;
}

osg::Vec3d ViewerCamera::eyePosition() const
{
    return eyePointToWorld(osg::Vec3d(0.0, 0.0, 0.0));
}

osg::Vec3d ViewerCamera::eyePointToWorld(const osg::Vec3d& eyePoint) const
{
    return eyePoint * _inverseView;
}

osg::Vec3d ViewerCamera::eyeDirectionToWorld(const osg::Vec3d& eyeDirection) const
{
    return osg::Matrixd::transform3x3(eyeDirection, _inverseView);
}

Ray ViewerCamera::primaryRay(int column, int row) const
{
    return primaryRayAt(column + 0.5, row + 0.5);
}

Ray ViewerCamera::primaryRayAt(double imageX, double imageY) const
{
    const double xNdc = 2.0 * imageX / _width - 1.0;
    const double yNdc = 1.0 - 2.0 * imageY / _height;
    // osg::Vec4d * Matrixd is the row-vector product; divide by w to leave clip space.
    const osg::Vec4d nearPoint = osg::Vec4d(xNdc, yNdc, -1.0, 1.0) * _inverseProjection;
    osg::Vec3d eyeDirection(nearPoint.x() / nearPoint.w(), nearPoint.y() / nearPoint.w(),
                            nearPoint.z() / nearPoint.w());
    Ray ray;
    ray.origin = eyePosition();
    ray.direction = eyeDirectionToWorld(eyeDirection);
    ray.direction.normalize();
    return ray;
}

} // namespace osgrt::reference
