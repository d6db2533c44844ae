// Scenes with nothing to raytrace give zero triangles and say why, without crashing: an empty
// group, points and lines only, geometry without vertices, non-Geometry drawables, nested
// cameras, billboards, masked nodes and inactive Switch children.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Billboard>
#include <osg/Camera>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Switch>

namespace
{

osg::ref_ptr<osg::Geometry> triangle()
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(
        osgrt_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    return geometry;
}

// A drawable that is not an osg::Geometry, like osgText::Text.
class OpaqueDrawable : public osg::Drawable
{
public:
    OpaqueDrawable() = default;
    OpaqueDrawable(const OpaqueDrawable& other, const osg::CopyOp& copyop)
        : osg::Drawable(other, copyop)
    {
    }
    META_Object(osgrt_test, OpaqueDrawable);
    void drawImplementation(osg::RenderInfo&) const override {}
};

} // namespace

int main()
{
    {
        osg::ref_ptr<osg::Group> empty = new osg::Group;
        const osgrt::CollectedScene scene = osgrt::collectScene(*empty);
        CHECK_EQ(scene.triangleCount(), 0u);
        CHECK(scene.drawables.empty());
        CHECK_EQ(scene.stats.drawablesVisited, 0u);
        CHECK(scene.summary().find("0 triangles") != std::string::npos);
    }

    {
        osg::ref_ptr<osg::Geometry> pointsAndLines = new osg::Geometry;
        pointsAndLines->setVertexArray(
            osgrt_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}})
                .get());
        pointsAndLines->addPrimitiveSet(new osg::DrawArrays(GL_POINTS, 0, 4));
        pointsAndLines->addPrimitiveSet(new osg::DrawArrays(GL_LINE_STRIP, 0, 4));
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(pointsAndLines.get());
        geode->addDrawable(new osg::Geometry); // no vertex array at all
        geode->addDrawable(new OpaqueDrawable);
        const osgrt::CollectedScene scene = osgrt::collectScene(*geode);
        CHECK_EQ(scene.triangleCount(), 0u);
        CHECK_EQ(scene.stats.drawablesVisited, 3u);
        CHECK_EQ(scene.stats.drawablesWithoutTriangles, 1u);
        CHECK_EQ(scene.stats.skippedNoVertices, 1u);
        CHECK_EQ(scene.stats.skippedNotGeometry, 1u);
        CHECK(scene.summary().find("without triangles: 1") != std::string::npos);
    }

    // Things the raster pass would not show in this view are not collected; one triangle that
    // is shown makes sure the traversal did run.
    {
        osg::ref_ptr<osg::Group> root = new osg::Group;
        osg::ref_ptr<osg::Geode> visible = new osg::Geode;
        visible->addDrawable(triangle().get());
        root->addChild(visible.get());

        osg::ref_ptr<osg::Camera> hud = new osg::Camera;
        osg::ref_ptr<osg::Geode> hudGeode = new osg::Geode;
        hudGeode->addDrawable(triangle().get());
        hud->addChild(hudGeode.get());
        root->addChild(hud.get());

        osg::ref_ptr<osg::Billboard> billboard = new osg::Billboard;
        billboard->addDrawable(triangle().get());
        root->addChild(billboard.get());

        osg::ref_ptr<osg::Geode> masked = new osg::Geode;
        masked->addDrawable(triangle().get());
        masked->setNodeMask(0);
        root->addChild(masked.get());

        osg::ref_ptr<osg::Switch> switchNode = new osg::Switch;
        osg::ref_ptr<osg::Geode> switchedOff = new osg::Geode;
        switchedOff->addDrawable(triangle().get());
        switchNode->addChild(switchedOff.get(), false);
        root->addChild(switchNode.get());

        const osgrt::CollectedScene scene = osgrt::collectScene(*root);
        CHECK_EQ(scene.triangleCount(), 1u);
        CHECK_EQ(scene.stats.camerasSkipped, 1u);
        CHECK_EQ(scene.stats.skippedBillboardDrawables, 1u);

        // TRAVERSE_ALL_CHILDREN also collects the switched-off child.
        osgrt::CollectOptions all;
        all.traversalMode = osg::NodeVisitor::TRAVERSE_ALL_CHILDREN;
        CHECK_EQ(osgrt::collectScene(*root, all).triangleCount(), 2u);
    }

    // The root may itself be a Camera: it is the view, not a nested one.
    {
        osg::ref_ptr<osg::Camera> rootCamera = new osg::Camera;
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(triangle().get());
        rootCamera->addChild(geode.get());
        const osgrt::CollectedScene scene = osgrt::collectScene(*rootCamera);
        CHECK_EQ(scene.triangleCount(), 1u);
        CHECK_EQ(scene.stats.camerasSkipped, 0u);
    }

    return osgrt_test::finishChecks("empty_and_untriangulated_scenes");
}
