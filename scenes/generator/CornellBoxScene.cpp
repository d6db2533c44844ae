#include "Scenes.h"

#include "CornellRoom.h"
#include "SceneBuilding.h"

namespace osgrt::scenes
{

// The reference comparison case: the default scene's room with nothing but the two kinds
// of mirror in it (flat and curved) and one point light, so a mismatch against
// osgrt-reference points at reflections or lighting, not at texturing or clutter.
osg::ref_ptr<osg::Node> makeCornellBoxScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("cornell-box");
    root->addDescription(
        "osgRaytrace cornell-box scene, the reference comparison case: the default scene's "
        "room (untextured floor) with only a flat mirror on the back wall (ReflectionCoefficient "
        "0.85) and a chrome sphere (0.7), lit by one attenuated point light.");

    root->addChild(makePointLight(0, osg::Vec3(0.0f, 0.0f, 1.85f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.05f, 0.02f, *root->getOrCreateStateSet()));
    addCornellRoom(*root, false);

    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-0.8f, 0.98f, 0.3f), osg::Vec3(1.1f, 0, 0), osg::Vec3(0, 0, 1.4f)),
        makeMaterial(osg::Vec4(0.1f, 0.1f, 0.1f, 1), osg::Vec4(0.8f, 0.8f, 0.8f, 1), 96));
    setReflectionCoefficient(*mirror, 0.85f);
    root->addChild(mirror);

    osg::ref_ptr<osg::Geode> sphere =
        makeObject("chrome-sphere", makeSphere(osg::Vec3(0.3f, -0.1f, 0.4f), 0.4f, 48, 24),
                   makeMaterial(osg::Vec4(0.2f, 0.2f, 0.22f, 1), osg::Vec4(1, 1, 1, 1), 128));
    setReflectionCoefficient(*sphere, 0.7f);
    root->addChild(sphere);
    return root;
}

} // namespace osgrt::scenes
