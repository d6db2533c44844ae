// A graph in which a node is its own descendant (built in code, or read by a stock OSG reader
// from a file whose UniqueID references point back up: fuzz/osg-findings/0005-cyclic-group.osgt)
// is collected without recursing forever: the repeated node is not entered again, the cut is
// counted and named, and what lies on the way is collected once.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>

int main()
{
    osg::ref_ptr<osg::Geometry> triangle = new osg::Geometry;
    triangle->setVertexArray(
        osgrt_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).get());
    triangle->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(triangle.get());

    // top -> {geode, middle}; middle (a transform, the other traversal path) -> top.
    osg::ref_ptr<osg::Group> top = new osg::Group;
    top->setName("top");
    osg::ref_ptr<osg::MatrixTransform> middle = new osg::MatrixTransform;
    top->addChild(geode.get());
    top->addChild(middle.get());
    middle->addChild(top.get());

    const osgrt::CollectedScene scene = osgrt::collectScene(*top);
    CHECK_EQ(scene.stats.cyclesCut, 1u);
    CHECK_EQ(scene.triangleCount(), 1u);
    CHECK_EQ(scene.drawables.size(), std::size_t(1));
    bool named = false;
    for (const std::string& warning : scene.warnings)
        named = named || (warning.find("\"top\"") != std::string::npos &&
                          warning.find("cycle") != std::string::npos);
    CHECK(named);
    CHECK(scene.summary().find("cycles cut: 1") != std::string::npos);

    // Break the reference cycle so that the graph is freed (the sanitized run checks leaks).
    middle->removeChild(top.get());
    return osgrt_test::finishChecks("cyclic_graphs_cut_once");
}
