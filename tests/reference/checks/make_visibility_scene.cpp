// make_visibility_scene OUT.osgt: writes the scene of the rasterizer-visibility test. Unlit
// throughout (GL_LIGHTING off at the root), so fixed-function GL and the per-fragment model
// give each surface the same constant colour and the images can only differ where coverage or
// depth order differ:
// - a 6 x 4 grid of 1.6-unit quads in z = 0, 0.4 apart, each its own colour (many edges: a
//   camera, projection or pixel-centre error shifts a lot of pixels);
// - a sphere in front of the grid (curved silhouettes, depth order);
// - a quad at z = 1 wound to face away from a camera on +z (back faces are drawn by both),
//   partly covering the grid and partly covered by the sphere.

#include "SceneBuilding.h"
#include "TestScenes.h"

#include <osgDB/WriteFile>

#include <iostream>

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: " << argv[0] << " OUT.osgt" << std::endl;
        return 2;
    }
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::OFF);

    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 6; ++i)
        {
            const osg::Vec4 colour(0.1f + 0.15f * i, 0.2f + 0.2f * j, 0.9f - 0.12f * i, 1.0f);
            root->addChild(osgrt_test::makeUnlitObject(
                "cell " + std::to_string(i) + "," + std::to_string(j),
                osgrt::scenes::makeQuad(osg::Vec3(-6.0f + 2.0f * i, -4.0f + 2.0f * j, 0.0f),
                                        osg::Vec3(1.6f, 0, 0), osg::Vec3(0, 1.6f, 0))
                    .get(),
                colour));
        }
    root->addChild(osgrt_test::makeUnlitObject(
        "sphere", osgrt::scenes::makeSphere(osg::Vec3(1.0f, 0.5f, 2.0f), 1.5f, 64, 32).get(),
        osg::Vec4(0.95f, 0.85f, 0.2f, 1.0f)));
    // (0, 3, 0) x (4.5, 0, 0) points along -z: its front faces away from the camera.
    root->addChild(osgrt_test::makeUnlitObject(
        "back-facing quad",
        osgrt::scenes::makeQuad(osg::Vec3(-3.5f, -2.5f, 1.0f), osg::Vec3(0, 3.0f, 0),
                                osg::Vec3(4.5f, 0, 0))
            .get(),
        osg::Vec4(0.3f, 0.9f, 0.4f, 1.0f)));

    if (!osgDB::writeNodeFile(*root, argv[1]))
    {
        std::cerr << "cannot write " << argv[1] << std::endl;
        return 1;
    }
    return 0;
}
