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

osg::ref_ptr<osg::LightSource> makeCeilingLight(osg::StateSet& stateRoot)
{
    return makePointLight(0, osg::Vec3(0.0f, 0.0f, 1.85f), osg::Vec4(1, 1, 1, 1), 1.0f, 0.05f,
                          0.02f, stateRoot);
}

osg::ref_ptr<osg::Geode> makeBackWallMirror()
{
    // Just in front of the back wall, so the two never share depth.
    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-0.8f, 0.98f, 0.3f), osg::Vec3(1.1f, 0, 0), osg::Vec3(0, 0, 1.4f)),
        makeMaterial(osg::Vec4(0.1f, 0.1f, 0.1f, 1), osg::Vec4(0.8f, 0.8f, 0.8f, 1), 96));
    setReflectionCoefficient(*mirror, 0.85f);
    return mirror;
}

osg::ref_ptr<osg::Geode> makeChromeSphere(const osg::Vec3& centre, float radius)
{
    osg::ref_ptr<osg::Geode> sphere =
        makeObject("chrome-sphere", makeSphere(centre, radius, 48, 24),
                   makeMaterial(osg::Vec4(0.2f, 0.2f, 0.22f, 1), osg::Vec4(1, 1, 1, 1), 128));
    setReflectionCoefficient(*sphere, 0.7f);
    return sphere;
}

} // namespace osgrt::scenes
