#include "CornellRoom.h"

#include "SceneBuilding.h"

namespace osgrt::scenes
{

void addCornellRoom(osg::Group& root, bool checkeredFloor)
{
    const osg::Vec4 white(0.75f, 0.75f, 0.75f, 1.0f);
    const osg::Vec4 red(0.7f, 0.12f, 0.1f, 1.0f);
    const osg::Vec4 green(0.15f, 0.6f, 0.15f, 1.0f);
    const osg::Vec4 noSpecular(0, 0, 0, 1);

    // Walls face inwards (makeQuad faces along u x v); 16x16 subdivisions so the
    // fixed-function (per-vertex) lighting of pass 1 shows a point light's falloff.
    osg::ref_ptr<osg::Geode> floor = makeObject(
        "floor",
        makeQuad(osg::Vec3(-1, -1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 2, 0), checkeredFloor, 16),
        makeMaterial(checkeredFloor ? osg::Vec4(1, 1, 1, 1) : white, noSpecular, 0));
    if (checkeredFloor)
        floor->getOrCreateStateSet()->setTextureAttributeAndModes(
            0, makeCheckerTexture("floor-checker", 128, 8, osg::Vec3(0.85f, 0.85f, 0.8f),
                                  osg::Vec3(0.25f, 0.25f, 0.3f)));
    root.addChild(floor);
    root.addChild(makeObject(
        "ceiling",
        makeQuad(osg::Vec3(-1, -1, 2), osg::Vec3(0, 2, 0), osg::Vec3(2, 0, 0), false, 16),
        makeMaterial(white, noSpecular, 0)));
    root.addChild(
        makeObject("back-wall",
                   makeQuad(osg::Vec3(-1, 1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 0, 2), false, 16),
                   makeMaterial(white, noSpecular, 0)));
    root.addChild(makeObject(
        "left-wall",
        makeQuad(osg::Vec3(-1, -1, 0), osg::Vec3(0, 2, 0), osg::Vec3(0, 0, 2), false, 16),
        makeMaterial(red, noSpecular, 0)));
    root.addChild(
        makeObject("right-wall",
                   makeQuad(osg::Vec3(1, -1, 0), osg::Vec3(0, 0, 2), osg::Vec3(0, 2, 0), false, 16),
                   makeMaterial(green, noSpecular, 0)));
}

} // namespace osgrt::scenes
