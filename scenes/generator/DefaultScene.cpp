#include "Scenes.h"

#include "SceneBuilding.h"

namespace osgrt::scenes
{

// A Cornell-style box, open towards -y where osgviewer's home camera looks from:
// red and green side walls, a checkered floor, a flat mirror on the back wall, a
// chrome sphere and a diffuse block, lit by one attenuated point light under the
// ceiling. It shows what the product is for: mirrors that see the whole room.
osg::ref_ptr<osg::Node> makeDefaultScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("default");
    root->addDescription(
        "osgRaytrace default scene: a Cornell-style box (open towards -y) with a flat mirror "
        "on the back wall (ReflectionCoefficient 0.85), a chrome sphere (0.7), a diffuse "
        "block and a checkered floor, lit by one point light with attenuation.");

    const osg::Vec4 white(0.75f, 0.75f, 0.75f, 1.0f);
    const osg::Vec4 red(0.7f, 0.12f, 0.1f, 1.0f);
    const osg::Vec4 green(0.15f, 0.6f, 0.15f, 1.0f);
    const osg::Vec4 noSpecular(0, 0, 0, 1);

    root->addChild(makePointLight(0, osg::Vec3(0.0f, 0.0f, 1.85f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.05f, 0.02f, *root->getOrCreateStateSet()));

    // Walls face inwards (makeQuad faces along u x v). The box spans x,y in [-1,1] and z in [0,2].
    osg::ref_ptr<osg::Geode> floor = makeObject(
        "floor", makeQuad(osg::Vec3(-1, -1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 2, 0), true, 16),
        makeMaterial(osg::Vec4(1, 1, 1, 1), noSpecular, 0));
    floor->getOrCreateStateSet()->setTextureAttributeAndModes(
        0, makeCheckerTexture("floor-checker", 128, 8, osg::Vec3(0.85f, 0.85f, 0.8f),
                              osg::Vec3(0.25f, 0.25f, 0.3f)));
    root->addChild(floor);
    root->addChild(makeObject(
        "ceiling",
        makeQuad(osg::Vec3(-1, -1, 2), osg::Vec3(0, 2, 0), osg::Vec3(2, 0, 0), false, 16),
        makeMaterial(white, noSpecular, 0)));
    root->addChild(
        makeObject("back-wall",
                   makeQuad(osg::Vec3(-1, 1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 0, 2), false, 16),
                   makeMaterial(white, noSpecular, 0)));
    root->addChild(makeObject(
        "left-wall",
        makeQuad(osg::Vec3(-1, -1, 0), osg::Vec3(0, 2, 0), osg::Vec3(0, 0, 2), false, 16),
        makeMaterial(red, noSpecular, 0)));
    root->addChild(
        makeObject("right-wall",
                   makeQuad(osg::Vec3(1, -1, 0), osg::Vec3(0, 0, 2), osg::Vec3(0, 2, 0), false, 16),
                   makeMaterial(green, noSpecular, 0)));

    // The mirror sits just in front of the back wall so the two never share depth.
    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-0.8f, 0.98f, 0.3f), osg::Vec3(1.1f, 0, 0), osg::Vec3(0, 0, 1.4f)),
        makeMaterial(osg::Vec4(0.1f, 0.1f, 0.1f, 1), osg::Vec4(0.8f, 0.8f, 0.8f, 1), 96));
    setReflectionCoefficient(*mirror, 0.85f);
    root->addChild(mirror);

    osg::ref_ptr<osg::Geode> sphere =
        makeObject("chrome-sphere", makeSphere(osg::Vec3(0.45f, -0.2f, 0.35f), 0.35f, 48, 24),
                   makeMaterial(osg::Vec4(0.2f, 0.2f, 0.22f, 1), osg::Vec4(1, 1, 1, 1), 128));
    setReflectionCoefficient(*sphere, 0.7f);
    root->addChild(sphere);

    root->addChild(makeObject(
        "block", makeBox(osg::Vec3(-0.75f, -0.1f, 0.0f), osg::Vec3(0.45f, 0.45f, 0.9f)),
        makeMaterial(osg::Vec4(0.8f, 0.7f, 0.35f, 1), osg::Vec4(0.2f, 0.2f, 0.2f, 1), 16)));
    return root;
}

} // namespace osgrt::scenes
