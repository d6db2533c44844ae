#include "Scenes.h"

#include "CornellRoom.h"
#include "SceneBuilding.h"

namespace osgrt::scenes
{

// Three coloured lights, each attenuated by a different term, one of them a spot: every
// term of the light sum (docs/shading-model.md 4.2) contributes visibly somewhere, both
// directly and in the mirror, so a wrong term or a light left out changes the image.
osg::ref_ptr<osg::Node> makeSeveralLightsScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("several-lights");
    root->addDescription(
        "osgRaytrace several-lights scene: the default scene's room (untextured floor) with a "
        "flat mirror on the back wall (ReflectionCoefficient 0.8) and a white block, lit by a "
        "warm point light attenuated by the constant term only (1, 0, 0), a green point light "
        "by the linear term (0.2, 1.5, 0) and a blue spot light (cutoff 30 degrees, exponent 6, "
        "pointing down at the floor) by the quadratic term (0.3, 0, 0.4).");

    osg::StateSet& stateRoot = *root->getOrCreateStateSet();
    root->addChild(makePointLight(0, osg::Vec3(-0.6f, -0.4f, 1.7f),
                                  osg::Vec4(0.8f, 0.45f, 0.35f, 1), 1.0f, 0.0f, 0.0f, stateRoot));
    root->addChild(makePointLight(1, osg::Vec3(0.7f, -0.3f, 0.9f), osg::Vec4(0.3f, 0.9f, 0.4f, 1),
                                  0.2f, 1.5f, 0.0f, stateRoot));
    root->addChild(makeSpotLight(2, osg::Vec3(0.1f, 0.2f, 1.9f), osg::Vec3(0, 0, -1), 30.0f, 6.0f,
                                 osg::Vec4(0.4f, 0.5f, 1.0f, 1), 0.3f, 0.0f, 0.4f, stateRoot));

    addCornellRoom(*root, false);

    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-0.8f, 0.98f, 0.3f), osg::Vec3(1.6f, 0, 0), osg::Vec3(0, 0, 1.4f)),
        makeMaterial(osg::Vec4(0.1f, 0.1f, 0.1f, 1), osg::Vec4(0.8f, 0.8f, 0.8f, 1), 96));
    setReflectionCoefficient(*mirror, 0.8f);
    root->addChild(mirror);

    root->addChild(makeObject(
        "block", makeBox(osg::Vec3(-0.3f, -0.2f, 0.0f), osg::Vec3(0.4f, 0.4f, 0.5f)),
        makeMaterial(osg::Vec4(0.85f, 0.85f, 0.85f, 1), osg::Vec4(0.5f, 0.5f, 0.5f, 1), 32)));
    return root;
}

} // namespace osgrt::scenes
