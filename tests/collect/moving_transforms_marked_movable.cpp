// Drawables under a transform that may change after collection are marked movable, and each
// drawable keeps the NodePath that gives its world matrix again: a MatrixTransform with an
// AnimationPathCallback, a PositionAttitudeTransform below a group whose update callback may
// move it, and a DYNAMIC MatrixTransform are movable; a static transform and a plain group with
// no transform under a callback are not.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/AnimationPath>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/PositionAttitudeTransform>

namespace
{

osg::ref_ptr<osg::Geode> triangle(const std::string& name)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setName(name);
    geometry->setVertexArray(osgrt_test::makeArray<osg::Vec3Array>(
                                 {osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0)})
                                 .get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry.get());
    return geode;
}

const osgrt::CollectedDrawable* byName(const osgrt::CollectedScene& scene, const std::string& name)
{
    for (const osgrt::CollectedDrawable& drawable : scene.drawables)
        if (drawable.name == name) return &drawable;
    return nullptr;
}

} // namespace

int main()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;

    osg::ref_ptr<osg::MatrixTransform> animated =
        new osg::MatrixTransform(osg::Matrixd::translate(1, 2, 3));
    animated->setUpdateCallback(new osg::AnimationPathCallback(new osg::AnimationPath));
    animated->addChild(triangle("animated"));
    root->addChild(animated);

    osg::ref_ptr<osg::Group> driver = new osg::Group;
    driver->setUpdateCallback(new osg::NodeCallback);
    osg::ref_ptr<osg::PositionAttitudeTransform> driven = new osg::PositionAttitudeTransform;
    driven->setPosition(osg::Vec3d(0, 0, 5));
    driven->addChild(triangle("driven"));
    driver->addChild(driven);
    driver->addChild(triangle("under callback, no transform"));
    root->addChild(driver);

    osg::ref_ptr<osg::MatrixTransform> dynamic =
        new osg::MatrixTransform(osg::Matrixd::scale(2, 2, 2));
    dynamic->setDataVariance(osg::Object::DYNAMIC);
    dynamic->addChild(triangle("dynamic"));
    root->addChild(dynamic);

    osg::ref_ptr<osg::MatrixTransform> still =
        new osg::MatrixTransform(osg::Matrixd::rotate(0.5, osg::Vec3d(0, 0, 1)));
    still->addChild(triangle("static"));
    root->addChild(still);

    const osgrt::CollectedScene scene = osgrt::collectScene(*root);
    CHECK_EQ(scene.drawables.size(), std::size_t(5));
    const struct
    {
        const char* name;
        bool movable;
    } expected[] = {{"animated", true},
                    {"driven", true},
                    {"under callback, no transform", false},
                    {"dynamic", true},
                    {"static", false}};
    for (const auto& entry : expected)
    {
        const osgrt::CollectedDrawable* drawable = byName(scene, entry.name);
        if (!drawable)
        {
            FAIL(std::string("no drawable ") + entry.name);
            continue;
        }
        osgrt_test::report(drawable->movable == entry.movable, __FILE__, __LINE__,
                           std::string(entry.name) + " movable " +
                               (drawable->movable ? "true" : "false"));
        CHECK(!drawable->nodePath.empty());
        CHECK(drawable->nodePath.front() == root.get());
        CHECK(drawable->nodePath.back() == drawable->drawable.get());
        CHECK(osg::computeLocalToWorld(drawable->nodePath) == drawable->worldMatrix);
    }
    return osgrt_test::finishChecks("moving_transforms_marked_movable");
}
