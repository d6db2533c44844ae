#include "ReferenceChecks.h"

#include "collect/SceneCollector.h"

#include <cmath>
#include <stdexcept>

namespace osgrt_test
{

osgrt::reference::CameraRequest lookAt(const osg::Vec3d& eye, const osg::Vec3d& center,
                                       const osg::Vec3d& up, int width, int height)
{
    osgrt::reference::CameraRequest request;
    request.home = false;
    request.eye = eye;
    request.center = center;
    request.up = up;
    request.width = width;
    request.height = height;
    return request;
}

InProcessRender renderInProcess(osg::Node& root, const osgrt::reference::CameraRequest& request,
                                int maxDepth, int samplesPerPixel)
{
    InProcessRender render;
    std::string error;
    if (!osgrt::reference::ViewerCamera::create(root, request, render.camera, error))
        throw std::runtime_error(error);
    render.collected = osgrt::collectScene(root);
    render.images = osgrt::reference::renderReference(render.collected, render.camera, maxDepth,
                                                      samplesPerPixel);
    return render;
}

osg::Vec4d pixel(const osgrt::reference::FloatImage& image, int x, int row)
{
    osg::Vec4d value(0.0, 0.0, 0.0, 0.0);
    for (int c = 0; c < std::min(4, image.channelCount()); ++c)
        value[c] = image.at(x, row, c);
    return value;
}

osg::Vec3d handRayDirection(const osgrt::reference::CameraRequest& request, int column, int row)
{
    osg::Vec3d f = request.center - request.eye;
    f.normalize();
    osg::Vec3d s = f ^ request.up;
    s.normalize();
    const osg::Vec3d u = s ^ f;
    const double tangent = 0.13 / 0.5;
    const double aspect = double(request.width) / double(request.height);
    const double xNdc = 2.0 * (column + 0.5) / request.width - 1.0;
    const double yNdc = 1.0 - 2.0 * (row + 0.5) / request.height;
    osg::Vec3d d = f + s * (xNdc * tangent * aspect) + u * (yNdc * tangent);
    d.normalize();
    return d;
}

osg::Vec3d handHitOnPlaneZ(const osgrt::reference::CameraRequest& request, int column, int row,
                           double planeZ)
{
    const osg::Vec3d d = handRayDirection(request, column, row);
    const double t = (planeZ - request.eye.z()) / d.z();
    return request.eye + d * t;
}

bool nearColour(const osg::Vec4d& a, const osg::Vec4d& b, double tolerance)
{
    for (int c = 0; c < 4; ++c)
        if (!(std::fabs(a[c] - b[c]) <= tolerance)) return false;
    return true;
}

} // namespace osgrt_test
