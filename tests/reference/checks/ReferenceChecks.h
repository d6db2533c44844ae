#ifndef OSGRT_TESTS_REFERENCE_REFERENCECHECKS_H
#define OSGRT_TESTS_REFERENCE_REFERENCECHECKS_H

// Shared by the reference renderer's tests: render a scene graph in process, read pixels, and
// the primary ray of a pixel worked out by hand (not from OSG's matrices). The CHECK macros
// are the collect tests' (tests/collect/CollectTestSupport.h).

#include "CollectTestSupport.h"

#include "image/FloatImage.h"
#include "tracer/ReferenceRenderer.h"
#include "tracer/ViewerCamera.h"

#include "collect/CollectedScene.h"

#include <osg/Node>
#include <osg/Vec3d>
#include <osg/Vec4d>

namespace osgrt_test
{

/// osgviewer's clear colour (osg::View's constructor), in float as osg::Camera stores it.
const osg::Vec4d clearColour(osg::Vec4(0.2f, 0.2f, 0.4f, 1.0f));

/// A --camera request: look from eye at center, `up` up, width x height pixels.
osgrt::reference::CameraRequest lookAt(const osg::Vec3d& eye, const osg::Vec3d& center,
                                       const osg::Vec3d& up, int width, int height);

/// Collects `root` with osgviewer's defaults and renders it as osgrt-reference would.
struct InProcessRender
{
    osgrt::CollectedScene collected;
    osgrt::reference::ViewerCamera camera;
    osgrt::reference::ReferenceImages images;
};
InProcessRender renderInProcess(osg::Node& root, const osgrt::reference::CameraRequest& request,
                                int maxDepth, int samplesPerPixel = 1);

/// Channels 0..3 of pixel (x, row), row 0 on top.
osg::Vec4d pixel(const osgrt::reference::FloatImage& image, int x, int row);

/// The unit direction of the primary ray through pixel (column, row) (row 0 on top) of a
/// look-at camera, by hand from osgviewer's documented defaults rather than from OSG's
/// matrices: osg::DisplaySettings' screen is 0.26 high at distance 0.5, so the vertical
/// half-angle has tangent 0.13 / 0.5 = 0.26, and osgViewer stretches the horizontal one to the
/// window's aspect ratio, width / height. With f the unit view direction, s = f x up and
/// u = s x f (gluLookAt's frame, normalised):
///   d = normalize(f + s * x_ndc * 0.26 * width / height + u * y_ndc * 0.26),
///   x_ndc = 2 (column + 1/2) / width - 1,  y_ndc = 1 - 2 (row + 1/2) / height.
osg::Vec3d handRayDirection(const osgrt::reference::CameraRequest& request, int column, int row);

/// Where that ray meets the plane z = planeZ (the eye must not lie in it).
osg::Vec3d handHitOnPlaneZ(const osgrt::reference::CameraRequest& request, int column, int row,
                           double planeZ);

/// Every component within tolerance (NaN fails).
bool nearColour(const osg::Vec4d& a, const osg::Vec4d& b, double tolerance);

} // namespace osgrt_test

/// CHECK that two colours agree within a tolerance, printing both on failure.
#define CHECK_COLOUR(actual, expected, tolerance)                                                  \
    osgrt_test::report(osgrt_test::nearColour((actual), (expected), (tolerance)), __FILE__,        \
                       __LINE__,                                                                   \
                       std::string(#actual " ~ " #expected ": got ") + osgrt_test::show(actual) +  \
                           ", expected " + osgrt_test::show(expected))

#endif
