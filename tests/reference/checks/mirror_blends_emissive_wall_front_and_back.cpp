// A mirror (coefficient k, its own unlit colour m) in the plane z = 0, facing +z, between two
// unlit walls in the plane y = 3: colour w above the mirror's plane, w2 below it.
//
// From the front (eye (0,-5,5), looking at the origin) every reflected ray climbs to the upper
// wall (a mirror point (x, y, 0) reflects towards y = 3 at height 5 (3 - y) / (y + 5) >= 0.7),
// so every mirror pixel must be exactly (1 - k) m + k w: docs/shading-model.md, section 5, at
// depth 0 with one bounce. With --depth 0 the mirror shows m alone. The pass-2 image
// (--reflection) holds w with alpha k, and the final alpha is k k + (1 - k) 1.
//
// From behind (eye (0,-5,-5)) the rays hit the mirror's back face. Mirrors are two-sided
// (section 5.1: the normal is turned towards the incoming ray), so the centre pixel must show
// (1 - k) m + k w2, the lower wall.

#include "ReferenceChecks.h"
#include "SceneBuilding.h"
#include "TestScenes.h"

namespace
{

const float k = 0.6f; // stored as a float, as the collector reads it
const osg::Vec4 mirrorColour(0.2f, 0.3f, 0.1f, 1.0f);
const osg::Vec4 upperWallColour(0.9f, 0.5f, 0.1f, 1.0f);
const osg::Vec4 lowerWallColour(0.1f, 0.4f, 0.8f, 1.0f);

osg::ref_ptr<osg::Group> makeScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Geode> mirror = osgrt_test::makeUnlitObject(
        "mirror",
        osgrt::scenes::makeQuad(osg::Vec3(-2, -2, 0), osg::Vec3(4, 0, 0), osg::Vec3(0, 4, 0)).get(),
        mirrorColour);
    osgrt::scenes::setReflectionCoefficient(*mirror, float(k));
    root->addChild(mirror);
    // Both walls face -y (u x v = (20,0,0) x (0,0,20) points along -y), towards the mirror.
    root->addChild(osgrt_test::makeUnlitObject(
        "upper wall",
        osgrt::scenes::makeQuad(osg::Vec3(-10, 3, 0), osg::Vec3(20, 0, 0), osg::Vec3(0, 0, 20))
            .get(),
        upperWallColour));
    root->addChild(osgrt_test::makeUnlitObject(
        "lower wall",
        osgrt::scenes::makeQuad(osg::Vec3(-10, 3, -20), osg::Vec3(20, 0, 0), osg::Vec3(0, 0, 20))
            .get(),
        lowerWallColour));
    return root;
}

osg::Vec4d blend(const osg::Vec4& local, const osg::Vec4& reflected)
{
    osg::Vec4d colour = osg::Vec4d(local) * (1.0 - k) + osg::Vec4d(reflected) * k;
    colour[3] = k * k + (1.0 - k) * 1.0;
    return colour;
}

} // namespace

int main()
{
    const double tolerance = 1e-6;
    osg::ref_ptr<osg::Group> scene = makeScene();
    const osgrt::reference::CameraRequest front =
        osgrt_test::lookAt(osg::Vec3d(0, -5, 5), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1), 41, 41);

    {
        const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(*scene, front, 1);
        int mirrorPixels = 0;
        for (int row = 0; row < 41; ++row)
            for (int x = 0; x < 41; ++x)
            {
                if (render.images.reflectiveMask.at(x, row, 0) != 1.0f) continue;
                ++mirrorPixels;
                CHECK_COLOUR(osgrt_test::pixel(render.images.colour, x, row),
                             blend(mirrorColour, upperWallColour), tolerance);
            }
        CHECK(mirrorPixels > 100);
        // The centre pixel sees the origin, which is on the mirror.
        CHECK(render.images.reflectiveMask.at(20, 20, 0) == 1.0f);
        osg::Vec4d pass2(upperWallColour);
        pass2[3] = k;
        CHECK_COLOUR(osgrt_test::pixel(render.images.reflection, 20, 20), pass2, tolerance);
        // Pixels off the mirror carry no pass-2 contribution.
        CHECK(render.images.reflectiveMask.at(0, 0, 0) == 0.0f);
        CHECK_COLOUR(osgrt_test::pixel(render.images.reflection, 0, 0), osg::Vec4d(0, 0, 0, 0),
                     0.0);
    }
    {
        const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(*scene, front, 0);
        CHECK_COLOUR(osgrt_test::pixel(render.images.colour, 20, 20), osg::Vec4d(mirrorColour),
                     1e-7);
    }
    {
        const osgrt::reference::CameraRequest behind = osgrt_test::lookAt(
            osg::Vec3d(0, -5, -5), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1), 41, 41);
        const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(*scene, behind, 1);
        CHECK(render.images.reflectiveMask.at(20, 20, 0) == 1.0f);
        CHECK_COLOUR(osgrt_test::pixel(render.images.colour, 20, 20),
                     blend(mirrorColour, lowerWallColour), tolerance);
    }
    return osgrt_test::finishChecks("mirror_blends_emissive_wall_front_and_back");
}
