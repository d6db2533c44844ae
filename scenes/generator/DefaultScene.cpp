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

    root->addChild(makeCeilingLight(*root->getOrCreateStateSet()));

    addCornellRoom(*root, true);

    root->addChild(makeBackWallMirror());
    root->addChild(makeChromeSphere(osg::Vec3(0.45f, -0.2f, 0.35f), 0.35f));

    root->addChild(makeObject(
        "block", makeBox(osg::Vec3(-0.75f, -0.1f, 0.0f), osg::Vec3(0.45f, 0.45f, 0.9f)),
        makeMaterial(osg::Vec4(0.8f, 0.7f, 0.35f, 1), osg::Vec4(0.2f, 0.2f, 0.2f, 1), 16)));
    return root;
}

} // namespace osgrt::scenes
