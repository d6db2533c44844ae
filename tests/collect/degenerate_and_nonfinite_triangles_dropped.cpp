// Degenerate (repeated index, repeated vertex, collinear, flatter than 2^-23) and non-finite
// (NaN, Inf) triangles are dropped, each counted under its reason; the good ones stay.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>

#include <limits>

int main()
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();

    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(osgrt_test::makeArray<osg::Vec3Array>(
                                 {
                                     {0.0f, 0.0f, 0.0f},  // 0
                                     {1.0f, 0.0f, 0.0f},  // 1
                                     {0.0f, 1.0f, 0.0f},  // 2
                                     {1.0f, 0.0f, 0.0f},  // 3: same position as 1
                                     {2.0f, 0.0f, 0.0f},  // 4: on the line through 0 and 1
                                     {0.5f, 1e-6f, 0.0f}, // 5: height/longest edge 1e-6 > 2^-23
                                     {0.5f, 1e-8f, 0.0f}, // 6: height/longest edge 1e-8 < 2^-23
                                     {nan, 0.0f, 0.0f},   // 7
                                     {0.0f, inf, 0.0f},   // 8
                                 })
                                 .get());
    osg::ref_ptr<osg::DrawElementsUByte> indices = new osg::DrawElementsUByte(GL_TRIANGLES);
    for (GLubyte i : {0, 1, 2,  // good
                      0, 0, 1,  // repeated index
                      0, 1, 3,  // repeated vertex position
                      0, 1, 4,  // collinear
                      0, 1, 5,  // thin but above the threshold: kept
                      0, 1, 6,  // below the threshold
                      0, 1, 7,  // NaN
                      0, 8, 1}) // Inf
        indices->push_back(i);
    geometry->addPrimitiveSet(indices.get());

    // A second geometry whose only triangle is degenerate leaves no drawable behind.
    osg::ref_ptr<osg::Geometry> allDegenerate = new osg::Geometry;
    allDegenerate->setVertexArray(
        osgrt_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}).get());
    allDegenerate->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));

    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry.get());
    geode->addDrawable(allDegenerate.get());
    const osgrt::CollectedScene scene = osgrt::collectScene(*geode);

    CHECK_EQ(scene.stats.trianglesAccepted, 2u);
    CHECK_EQ(scene.stats.trianglesDroppedDegenerate, 5u);
    CHECK_EQ(scene.stats.trianglesDroppedNonFinite, 2u);
    CHECK_EQ(scene.stats.drawablesVisited, 2u);
    CHECK_EQ(scene.stats.drawablesCollected, 1u);
    CHECK_EQ(scene.stats.drawablesWithoutTriangles, 1u);
    CHECK_EQ(scene.drawables.size(), 1u);
    if (scene.drawables.size() == 1)
    {
        const std::vector<osg::Vec3d>& p = scene.drawables[0].positions;
        CHECK_EQ(p.size(), 6u);
        if (p.size() == 6)
        {
            CHECK(p[0] == osg::Vec3d(0, 0, 0) && p[1] == osg::Vec3d(1, 0, 0) &&
                  p[2] == osg::Vec3d(0, 1, 0));
            CHECK(p[5] == osg::Vec3d(osg::Vec3(0.5f, 1e-6f, 0.0f)));
        }
        for (const osg::Vec3d& n : scene.drawables[0].normals)
            CHECK(n.valid());
    }

    // A transform that turns finite vertices non-finite counts them the same way.
    {
        osg::ref_ptr<osg::Geometry> finite = new osg::Geometry;
        finite->setVertexArray(
            osgrt_test::makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).get());
        finite->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
        osg::ref_ptr<osg::Geode> finiteGeode = new osg::Geode;
        finiteGeode->addDrawable(finite.get());
        osg::ref_ptr<osg::MatrixTransform> broken =
            new osg::MatrixTransform(osg::Matrixd::translate(double(nan), 0.0, 0.0));
        broken->addChild(finiteGeode.get());
        const osgrt::CollectedScene brokenScene = osgrt::collectScene(*broken);
        CHECK_EQ(brokenScene.stats.trianglesDroppedNonFinite, 1u);
        CHECK_EQ(brokenScene.triangleCount(), 0u);
    }

    return osgrt_test::finishChecks("degenerate_and_nonfinite_triangles_dropped");
}
