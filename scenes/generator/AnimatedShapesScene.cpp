#include "Scenes.h"

#include "SceneBuilding.h"

#include <osg/AnimationPath>
#include <osg/MatrixTransform>
#include <osg/PositionAttitudeTransform>

namespace osgrt::scenes
{

namespace
{

// An AnimationPath that swings between two control points in `period` seconds.
osg::ref_ptr<osg::AnimationPathCallback> makeSwing(const osg::AnimationPath::ControlPoint& from,
                                                   const osg::AnimationPath::ControlPoint& to,
                                                   double period)
{
    osg::ref_ptr<osg::AnimationPath> path = new osg::AnimationPath;
    path->setLoopMode(osg::AnimationPath::SWING);
    path->insert(0.0, from);
    path->insert(period, to);
    return new osg::AnimationPathCallback(path.get());
}

} // namespace

// Two shapes moved by osg::AnimationPathCallback in front of a mirror: a block sliding along
// x under a MatrixTransform, and a sphere-topped box turning and rising under a
// PositionAttitudeTransform. The reflections must show them where they are in the same frame.
osg::ref_ptr<osg::Node> makeAnimatedShapesScene()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->setName("animated-shapes");
    root->addDescription(
        "osgRaytrace animated-shapes scene: a block sliding along x (MatrixTransform with an "
        "AnimationPathCallback, x from -0.8 to 0.8 and back every 4 s) and a box with a "
        "sphere on top turning and rising (PositionAttitudeTransform, a quarter turn and 0.3 "
        "up every 2 s) in front of a mirror on the back wall (ReflectionCoefficient 0.85), on "
        "a grey floor, lit by one point light.");

    root->addChild(makePointLight(0, osg::Vec3(0.0f, -0.6f, 1.8f), osg::Vec4(1, 1, 1, 1), 1.0f,
                                  0.1f, 0.02f, *root->getOrCreateStateSet()));
    root->addChild(makeObject(
        "floor",
        makeQuad(osg::Vec3(-1.5f, -1.5f, 0), osg::Vec3(3, 0, 0), osg::Vec3(0, 3, 0), false, 12),
        makeMaterial(osg::Vec4(0.55f, 0.55f, 0.6f, 1), osg::Vec4(0, 0, 0, 1), 0)));
    osg::ref_ptr<osg::Geode> mirror = makeObject(
        "mirror",
        makeQuad(osg::Vec3(-1.4f, 0.9f, 0.05f), osg::Vec3(2.8f, 0, 0), osg::Vec3(0, 0, 1.5f)),
        makeMaterial(osg::Vec4(0.08f, 0.08f, 0.1f, 1), osg::Vec4(0.6f, 0.6f, 0.6f, 1), 96));
    setReflectionCoefficient(*mirror, 0.85f);
    root->addChild(mirror);

    osg::ref_ptr<osg::MatrixTransform> slider = new osg::MatrixTransform;
    slider->setName("slider");
    slider->addChild(makeObject(
        "block", makeBox(osg::Vec3(-0.15f, -0.15f, 0.0f), osg::Vec3(0.3f, 0.3f, 0.45f)),
        makeMaterial(osg::Vec4(0.9f, 0.5f, 0.15f, 1), osg::Vec4(0.3f, 0.3f, 0.3f, 1), 24)));
    slider->setUpdateCallback(makeSwing(osg::AnimationPath::ControlPoint(osg::Vec3d(-0.8, 0.1, 0)),
                                        osg::AnimationPath::ControlPoint(osg::Vec3d(0.8, 0.1, 0)),
                                        2.0));
    root->addChild(slider);

    osg::ref_ptr<osg::PositionAttitudeTransform> turner = new osg::PositionAttitudeTransform;
    turner->setName("turner");
    osg::ref_ptr<osg::Geode> shape = makeObject(
        "shape", makeBox(osg::Vec3(-0.12f, -0.12f, 0.0f), osg::Vec3(0.24f, 0.24f, 0.24f)),
        makeMaterial(osg::Vec4(0.2f, 0.5f, 0.9f, 1), osg::Vec4(0.3f, 0.3f, 0.3f, 1), 24));
    shape->addDrawable(makeSphere(osg::Vec3(0.08f, 0.0f, 0.34f), 0.1f, 24, 12));
    turner->addChild(shape);
    turner->setUpdateCallback(
        makeSwing(osg::AnimationPath::ControlPoint(osg::Vec3d(0.0, -0.4, 0.0)),
                  osg::AnimationPath::ControlPoint(osg::Vec3d(0.0, -0.4, 0.3),
                                                   osg::Quat(osg::PI_2, osg::Vec3d(0, 0, 1))),
                  1.0));
    root->addChild(turner);
    return root;
}

} // namespace osgrt::scenes
