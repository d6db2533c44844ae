#include "Scenes.h"

#include "SceneBuilding.h"

#include <osg/AnimationPath>

#include <cmath>

namespace osgrt::scenes
{

// A block circling in front of a mirror on a checkered floor, moved by an AnimationPathCallback:
// a scene that changes every frame, for long runs that watch memory and GL objects
// (osgrt-soak). Only the transform moves, so the block's geometry, state and texture are the
// same objects frame after frame.
osg::ref_ptr<osg::Node> makeAnimatedMirrorScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("animated-mirror");
    root->addDescription(
        "osgRaytrace animated-mirror scene: a mirror (y = 0.9, facing -y, ReflectionCoefficient "
        "0.8) behind a checkered floor, and an orange block that an AnimationPathCallback moves "
        "round a circle of radius 0.4 every 4 seconds, lit by one point light.");

    root->addChild(makePointLight(0, osg::Vec3(0.0f, -1.0f, 1.6f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.1f, 0.05f, *root->getOrCreateStateSet()));

    const osg::Vec4 noSpecular(0, 0, 0, 1);
    osg::ref_ptr<osg::Geode> floor = makeObject(
        "floor", makeQuad(osg::Vec3(-1, -1, 0), osg::Vec3(2, 0, 0), osg::Vec3(0, 2, 0), true, 8),
        makeMaterial(osg::Vec4(0.8f, 0.8f, 0.8f, 1), noSpecular, 0));
    floor->getOrCreateStateSet()->setTextureAttributeAndModes(
        0, makeCheckerTexture("floor-checker", 64, 8, osg::Vec3(0.9f, 0.9f, 0.9f),
                              osg::Vec3(0.2f, 0.3f, 0.6f)));
    root->addChild(floor);

    // makeQuad faces along u x v: (x, z) faces -y.
    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-0.9f, 0.9f, 0.05f), osg::Vec3(1.8f, 0, 0), osg::Vec3(0, 0, 1.2f)),
        makeMaterial(osg::Vec4(0.08f, 0.08f, 0.1f, 1), osg::Vec4(0.6f, 0.6f, 0.6f, 1), 96));
    setReflectionCoefficient(*mirror, 0.8f);
    root->addChild(mirror);

    osg::ref_ptr<osg::AnimationPath> path = new osg::AnimationPath;
    path->setLoopMode(osg::AnimationPath::LOOP);
    const int steps = 8;
    const double period = 4.0;
    for (int i = 0; i <= steps; ++i)
    {
        const double angle = 2.0 * osg::PI * i / steps;
        path->insert(period * i / steps,
                     osg::AnimationPath::ControlPoint(
                         osg::Vec3d(0.4 * std::cos(angle), 0.4 * std::sin(angle) - 0.2, 0.0),
                         osg::Quat(angle, osg::Vec3d(0, 0, 1))));
    }
    osg::ref_ptr<osg::MatrixTransform> mover = new osg::MatrixTransform;
    mover->setName("block-mover");
    mover->setUpdateCallback(new osg::AnimationPathCallback(path.get()));
    mover->addChild(makeObject(
        "block", makeBox(osg::Vec3(-0.12f, -0.12f, 0.0f), osg::Vec3(0.24f, 0.24f, 0.4f)),
        makeMaterial(osg::Vec4(0.9f, 0.5f, 0.15f, 1), osg::Vec4(0.2f, 0.2f, 0.2f, 1), 16)));
    root->addChild(mover);
    return root;
}

} // namespace osgrt::scenes
