#include "CameraPath.h"

#include <osg/Quat>

#include <cmath>

namespace osgrt::reference
{

std::vector<LookAt> panPath(const ViewerCamera& start, double distance, int frames,
                            double pixelsPerFrame)
{
    const osg::Vec3d eye = start.eyePosition();
    osg::Vec3d forward = start.eyeDirectionToWorld(osg::Vec3d(0.0, 0.0, -1.0));
    osg::Vec3d up = start.eyeDirectionToWorld(osg::Vec3d(0.0, 1.0, 0.0));
    forward.normalize();
    up.normalize();
    const double xScale = start.projectionMatrix()(0, 0);

    std::vector<LookAt> path;
    for (int i = 0; i < frames; ++i)
    {
        // Turning right (negative angle about up) moves the scene left in the picture.
        const double angle = std::atan(2.0 * i * pixelsPerFrame / (start.width() * xScale));
        const osg::Quat turn(-angle, up);
        LookAt camera;
        camera.eye = eye;
        camera.center = eye + (turn * forward) * distance;
        camera.up = up;
        path.push_back(camera);
    }
    return path;
}

} // namespace osgrt::reference
