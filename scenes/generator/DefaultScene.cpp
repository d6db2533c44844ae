#include "Scenes.h"

#include "CornellRoom.h"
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

    root->addChild(makePointLight(0, osg::Vec3(0.0f, 0.0f, 1.85f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.05f, 0.02f, *root->getOrCreateStateSet()));

    addCornellRoom(*root, true);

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
