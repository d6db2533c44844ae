#include "Scenes.h"

#include "SceneBuilding.h"

namespace osgrt::scenes
{

// Two parallel mirrors facing each other across a floor with a block between them: every
// reflection ray that misses the block bounces between the mirrors until the depth limit,
// so each extra level of depth adds one more nested image and the limit is visible.
osg::ref_ptr<osg::Node> makeFacingMirrorsScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("facing-mirrors");
    root->addDescription(
        "osgRaytrace facing-mirrors scene: two parallel mirrors (y = +-0.98, facing each other, "
        "ReflectionCoefficient 0.9) with an orange block between them on a grey floor, lit by "
        "one point light. The reflections regress until the depth limit.");

    root->addChild(makePointLight(0, osg::Vec3(0.0f, 0.0f, 1.6f), osg::Vec4(1, 1, 1, 1), 1.0f, 0.1f,
                                  0.05f, *root->getOrCreateStateSet()));

    const osg::Vec4 noSpecular(0, 0, 0, 1);
    root->addChild(makeObject(
        "floor", makeQuad(osg::Vec3(-1, -1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 2, 0), false, 16),
        makeMaterial(osg::Vec4(0.55f, 0.55f, 0.6f, 1), noSpecular, 0)));

    // makeQuad faces along u x v: (x, z) faces -y, (z, x) faces +y.
    const osg::Vec4 mirrorColour(0.08f, 0.08f, 0.1f, 1);
    const osg::Vec4 mirrorSpecular(0.6f, 0.6f, 0.6f, 1);
    osg::ref_ptr<osg::Geode> north = makeObject(
        "mirror-north",
        makeQuad(osg::Vec3(-0.9f, 0.98f, 0.1f), osg::Vec3(1.8f, 0, 0), osg::Vec3(0, 0, 1.2f)),
        makeMaterial(mirrorColour, mirrorSpecular, 96));
    setReflectionCoefficient(*north, 0.9f);
    root->addChild(north);
    osg::ref_ptr<osg::Geode> south = makeObject(
        "mirror-south",
        makeQuad(osg::Vec3(-0.9f, -0.98f, 0.1f), osg::Vec3(0, 0, 1.2f), osg::Vec3(1.8f, 0, 0)),
        makeMaterial(mirrorColour, mirrorSpecular, 96));
    setReflectionCoefficient(*south, 0.9f);
    root->addChild(south);

    // Off the centre line so successive images in the regress do not overlap exactly.
    root->addChild(makeObject(
        "block", makeBox(osg::Vec3(0.15f, -0.15f, 0.0f), osg::Vec3(0.3f, 0.3f, 0.6f)),
        makeMaterial(osg::Vec4(0.9f, 0.5f, 0.15f, 1), osg::Vec4(0.2f, 0.2f, 0.2f, 1), 16)));
    return root;
}

} // namespace osgrt::scenes
