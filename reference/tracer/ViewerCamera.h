#ifndef OSGRT_REFERENCE_VIEWERCAMERA_H
#define OSGRT_REFERENCE_VIEWERCAMERA_H

#include "Ray.h"

#include <osg/Matrixd>
#include <osg/Node>
#include <osg/Vec4>

#include <string>

namespace osgrt::reference
{

/// The camera osgrt-render would use: --size, and --home or --camera.
struct CameraRequest
{
    int width = 640;
    int height = 480;
    /// The TrackballManipulator's home view, as osgviewer starts; otherwise eye/center/up.
    bool home = true;
    osg::Vec3d eye, center, up;
};

/// The view and projection matrices osgrt-render renders with, and the primary rays through its
/// pixel centres.
///
/// The matrices are not re-derived: create() builds them with the same OSG objects and in the
/// same order as apps/osgrt-render/main.cpp and headless/HeadlessViewer.cpp, so that what
/// osg::View's constructor (vertical fov from osg::DisplaySettings, 2 atan(0.13 / 0.5) =
/// 29.148 degrees by default, aspect 1.25), the TrackballManipulator's home position (computed
/// from that projection when the scene is set) and osgViewer's SingleWindow aspect rescale do is
/// what the reference sees too, environment variables (OSG_SCREEN_*) included. Near and far do
/// not matter: the cull traversal only moves them so that nothing is clipped.
class ViewerCamera
{
public:
    /// Fails (error set) for a projection that is not a perspective one.
    static bool create(osg::Node& scene, const CameraRequest& request, ViewerCamera& camera,
                       std::string& error);

    int width() const { return _width; }
    int height() const { return _height; }
    const osg::Matrixd& viewMatrix() const { return _view; }
    const osg::Matrixd& projectionMatrix() const { return _projection; }
    /// osg::View's clear colour: what a ray that hits nothing returns.
    const osg::Vec4& clearColour() const { return _clearColour; }

    /// World position of the eye (the view matrix's inverse applied to the eye-space origin).
    osg::Vec3d eyePosition() const;
    /// An eye-space point or direction in world coordinates (OSG row vectors: p_world =
    /// p_eye * V^-1).
    osg::Vec3d eyePointToWorld(const osg::Vec3d& eyePoint) const;
    osg::Vec3d eyeDirectionToWorld(const osg::Vec3d& eyeDirection) const;

    /// The ray from the eye through the centre of pixel (column, row), row 0 being the TOP row of
    /// the image (as in the EXR files). In GL window coordinates that centre is
    /// (column + 1/2, height - row - 1/2); its normalised device coordinates are
    ///   x_ndc = 2 (column + 1/2) / width - 1,  y_ndc = 1 - 2 (row + 1/2) / height,
    /// and P^-1 maps the clip-space point (x_ndc, y_ndc, -1, 1) to the eye-space point on the
    /// near plane it projects from; for a perspective projection the ray from the eye-space origin
    /// through it is the line of points that rasterize at that pixel centre.
    Ray primaryRay(int column, int row) const;
    /// The same for any point of the image: (imageX, imageY) in pixels from the image's top-left
    /// corner, x right and y down, so that primaryRay(c, r) = primaryRayAt(c + 1/2, r + 1/2).
    /// Sub-pixel samples (SubPixelPattern) go through here.
    Ray primaryRayAt(double imageX, double imageY) const;

private:
    int _width = 0;
    int _height = 0;
    osg::Matrixd _view, _inverseView, _projection, _inverseProjection;
    osg::Vec4 _clearColour;
};

} // namespace osgrt::reference

#endif
