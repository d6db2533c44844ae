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

    root->addChild(makeCeilingLight(*root->getOrCreateStateSet()));
    addCornellRoom(*root, false);

    root->addChild(makeBackWallMirror());
    root->addChild(makeChromeSphere(osg::Vec3(0.3f, -0.1f, 0.4f), 0.4f));
    return root;
}

} // namespace osgrt::scenes
