// The reference's primary rays against the camera worked out by hand from osgviewer's
// documented defaults (ReferenceChecks.h, handRayDirection): for a plane z = 0 seen from
// (0,0,10) the distance to the first hit at every pixel must be 10 / |d_z| of the hand-made ray,
// and the plane is made of four quadrant drawables so that the pixel at row 0 (the top of the
// image, as stored in the EXR files) must see the quadrant with y > 0, column 0 the one with
// x < 0. Three sizes: landscape, portrait (aspect < 1 stretches the other axis), and odd.
//
// The home view: the TrackballManipulator puts the eye at centre - (0, dist, 0) of the scene's
// bounding sphere, dist = r / sin(atan(min half-tangent)), from osg::View's projection before
// the window rescale (half-tangents 0.26 vertically, 0.325 horizontally), looking along +y
// with z up (src/osgGA/StandardManipulator.cpp, computeHomePosition).

#include "ReferenceChecks.h"
#include "SceneBuilding.h"
#include "TestScenes.h"

#include <cmath>

namespace
{

/// Drawable i covers quadrant i: 0 (x<0, y>0), 1 (x>0, y>0), 2 (x<0, y<0), 3 (x>0, y<0).
osg::ref_ptr<osg::Group> makeQuadrants()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    const osg::Vec3 corners[] = {{-30, 0, 0}, {0, 0, 0}, {-30, -30, 0}, {0, -30, 0}};
    for (int i = 0; i < 4; ++i)
        root->addChild(osgrt_test::makeUnlitObject(
            "quadrant " + std::to_string(i),
            osgrt::scenes::makeQuad(corners[i], osg::Vec3(30, 0, 0), osg::Vec3(0, 30, 0)).get(),
            osg::Vec4(0.25f * i, 0.5f, 0.5f, 1.0f)));
    return root;
}

int quadrantOf(const osg::Vec3d& point)
{
    return (point.x() > 0.0 ? 1 : 0) + (point.y() < 0.0 ? 2 : 0);
}

void checkPixels(osg::Node& scene, int width, int height)
{
    const osgrt::reference::CameraRequest request = osgrt_test::lookAt(
        osg::Vec3d(0, 0, 10), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 1, 0), width, height);
    const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(scene, request, 0);
    const osgrt::reference::FloatImage& hits = render.images.firstHit;
    int wrong = 0, checked = 0;
    for (int row = 0; row < height; ++row)
        for (int x = 0; x < width; ++x)
        {
            const osg::Vec3d d = osgrt_test::handRayDirection(request, x, row);
            const osg::Vec3d point = osgrt_test::handHitOnPlaneZ(request, x, row, 0.0);
            const double t = 10.0 / std::fabs(d.z());
            // The t channel is a float: 2^-24 relative.
            const bool tMatches = std::fabs(hits.at(x, row, 2) - t) <= 1e-6 * t;
            // Centre column/row of an odd size lies on a quadrant boundary: any side will do.
            const bool onBoundary = std::fabs(point.x()) < 1e-9 || std::fabs(point.y()) < 1e-9;
            const bool quadrantMatches = onBoundary || int(hits.at(x, row, 0)) == quadrantOf(point);
            ++checked;
            if (!tMatches || !quadrantMatches)
            {
                if (++wrong <= 5)
                    std::cerr << width << "x" << height << " pixel (" << x << "," << row
                              << "): drawable " << hits.at(x, row, 0) << " t " << hits.at(x, row, 2)
                              << ", expected drawable " << quadrantOf(point) << " t " << t
                              << std::endl;
            }
        }
    CHECK_EQ(wrong, 0);
    CHECK_EQ(checked, width * height);
    // Row 0 is the top: the top-left pixel sees quadrant 0, the bottom-right quadrant 3.
    CHECK_EQ(int(hits.at(0, 0, 0)), 0);
    CHECK_EQ(int(hits.at(width - 1, height - 1, 0)), 3);
}

} // namespace

int main()
{
    osg::ref_ptr<osg::Group> quadrants = makeQuadrants();
    checkPixels(*quadrants, 64, 48);
    checkPixels(*quadrants, 48, 64);
    checkPixels(*quadrants, 33, 21);

    osg::ref_ptr<osg::Group> sphere = new osg::Group;
    sphere->addChild(osgrt_test::makeUnlitObject(
        "sphere", osgrt::scenes::makeSphere(osg::Vec3(1, 2, 3), 2.0f, 32, 16).get(),
        osg::Vec4(1, 1, 1, 1)));
    const osg::BoundingSphere bound = sphere->getBound();
    for (int width : {64, 48})
    {
        osgrt::reference::CameraRequest request;
        request.width = width;
        request.height = 112 - width;
        osgrt::reference::ViewerCamera camera;
        std::string error;
        CHECK(osgrt::reference::ViewerCamera::create(*sphere, request, camera, error));
        const double distance = bound.radius() / std::sin(std::atan(0.13 / 0.5));
        const osg::Vec3d expectedEye = osg::Vec3d(bound.center()) - osg::Vec3d(0, distance, 0);
        // osg::DisplaySettings keeps the screen size in floats: 0.26f is 0.26 to 2^-24.
        CHECK_NEAR(camera.eyePosition(), expectedEye, 1e-6 * distance);
        CHECK_NEAR(camera.eyeDirectionToWorld(osg::Vec3d(0, 0, -1)), osg::Vec3d(0, 1, 0), 1e-12);
        CHECK_NEAR(camera.eyeDirectionToWorld(osg::Vec3d(0, 1, 0)), osg::Vec3d(0, 0, 1), 1e-12);
    }
    return osgrt_test::finishChecks("primary_rays_follow_osgviewer_camera");
}
