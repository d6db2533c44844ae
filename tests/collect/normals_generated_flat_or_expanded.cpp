// Normals: missing ones are generated flat per face; OVERALL and PER_PRIMITIVE_SET ones are
// expanded to every vertex; PER_VERTEX ones follow the indices; unbound (BIND_UNDEFINED) arrays
// are ignored as OSG's draw ignores them; zero normals are repaired with the face normal.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>

namespace
{

using osgrt_test::makeArray;

// The unit square in z = 0 as two counter-clockwise triangles (seen from +z).
osg::ref_ptr<osg::Geometry> square()
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(
        makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}).get());
    osg::ref_ptr<osg::DrawElementsUShort> indices = new osg::DrawElementsUShort(GL_TRIANGLES);
    for (unsigned short i : {0, 1, 2, 0, 2, 3})
        indices->push_back(i);
    geometry->addPrimitiveSet(indices.get());
    return geometry;
}

osgrt::CollectedScene collect(osg::Geometry* geometry)
{
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry);
    return osgrt::collectScene(*geode);
}

const double tol = 1e-12;

} // namespace

int main()
{
    // No normals: flat (0,0,1) on all six vertices.
    {
        osg::ref_ptr<osg::Geometry> flat = square();
        const osgrt::CollectedScene scene = collect(flat.get());
        CHECK_EQ(scene.drawables.size(), 1u);
        CHECK_EQ(scene.stats.drawablesWithGeneratedNormals, 1u);
        if (!scene.drawables.empty())
        {
            const osgrt::CollectedDrawable& d = scene.drawables[0];
            CHECK(d.normalsGenerated);
            CHECK_EQ(d.normals.size(), 6u);
            for (const osg::Vec3d& n : d.normals)
                CHECK_NEAR(n, osg::Vec3d(0, 0, 1), tol);
        }
        CHECK(flat->getNormalArray() == nullptr); // the user's geometry is left alone
    }

    // Clockwise winding (seen from +z) gives the flat normal (0,0,-1).
    {
        osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
        geometry->setVertexArray(
            makeArray<osg::Vec3Array>({{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}).get());
        geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
        const osgrt::CollectedScene scene = collect(geometry.get());
        if (scene.drawables.size() == 1)
            for (const osg::Vec3d& n : scene.drawables[0].normals)
                CHECK_NEAR(n, osg::Vec3d(0, 0, -1), tol);
        else
            FAIL("clockwise triangle not collected");
    }

    // BIND_OVERALL, not unit length: every vertex gets the one normal, normalised.
    {
        osg::ref_ptr<osg::Geometry> overall = square();
        overall->setNormalArray(
            makeArray<osg::Vec3Array>({{0, 3, 4}}, osg::Array::BIND_OVERALL).get());
        const osgrt::CollectedScene scene = collect(overall.get());
        CHECK_EQ(scene.stats.drawablesWithGeneratedNormals, 0u);
        if (scene.drawables.size() == 1)
        {
            CHECK(!scene.drawables[0].normalsGenerated);
            CHECK_EQ(scene.drawables[0].normals.size(), 6u);
            for (const osg::Vec3d& n : scene.drawables[0].normals)
                CHECK_NEAR(n, osg::Vec3d(0, 0.6, 0.8), 1e-7);
        }
        else
            FAIL("overall-normal square not collected");
    }

    // BIND_PER_PRIMITIVE_SET: the first set's triangle gets normal 0, the second's normal 1.
    {
        osg::ref_ptr<osg::Geometry> twoSets = new osg::Geometry;
        twoSets->setVertexArray(
            makeArray<osg::Vec3Array>({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}).get());
        twoSets->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
        twoSets->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 1, 3));
        twoSets->setNormalArray(
            makeArray<osg::Vec3Array>({{1, 0, 0}, {0, 1, 0}}, osg::Array::BIND_PER_PRIMITIVE_SET)
                .get());
        const osgrt::CollectedScene scene = collect(twoSets.get());
        if (scene.drawables.size() == 1 && scene.drawables[0].normals.size() == 6)
        {
            const std::vector<osg::Vec3d>& n = scene.drawables[0].normals;
            for (int v = 0; v < 3; ++v)
                CHECK_NEAR(n[v], osg::Vec3d(1, 0, 0), tol);
            for (int v = 3; v < 6; ++v)
                CHECK_NEAR(n[v], osg::Vec3d(0, 1, 0), tol);
        }
        else
            FAIL("per-primitive-set geometry not collected with 6 normals");
    }

    // BIND_PER_VERTEX through shared indices: vertex i carries normal i, so the expanded
    // triangles (0,1,2) (0,2,3) carry normals 0,1,2,0,2,3.
    {
        osg::ref_ptr<osg::Geometry> perVertex = square();
        const osg::Vec3 n0(0, 0, 1), n1(1, 0, 0), n2(0, 1, 0), n3(0, 0, -1);
        perVertex->setNormalArray(makeArray<osg::Vec3Array>({n0, n1, n2, n3}).get());
        const osgrt::CollectedScene scene = collect(perVertex.get());
        if (scene.drawables.size() == 1 && scene.drawables[0].normals.size() == 6)
        {
            const std::vector<osg::Vec3d>& n = scene.drawables[0].normals;
            const osg::Vec3 expected[6] = {n0, n1, n2, n0, n2, n3};
            for (int v = 0; v < 6; ++v)
                CHECK_NEAR(n[v], osg::Vec3d(expected[v]), tol);
            CHECK(!scene.drawables[0].normalsGenerated);
        }
        else
            FAIL("per-vertex geometry not collected with 6 normals");
    }

    // An array left BIND_UNDEFINED is not drawn by OSG, so normals are generated instead.
    {
        osg::ref_ptr<osg::Geometry> undefined = square();
        undefined->setNormalArray(
            makeArray<osg::Vec3Array>({{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}},
                                      osg::Array::BIND_UNDEFINED)
                .get());
        const osgrt::CollectedScene scene = collect(undefined.get());
        if (scene.drawables.size() == 1)
        {
            CHECK(scene.drawables[0].normalsGenerated);
            for (const osg::Vec3d& n : scene.drawables[0].normals)
                CHECK_NEAR(n, osg::Vec3d(0, 0, 1), tol);
        }
        else
            FAIL("undefined-binding square not collected");
    }

    // A zero normal on vertex 1 is replaced by the face normal and counted once per use.
    {
        osg::ref_ptr<osg::Geometry> zero = square();
        zero->setNormalArray(
            makeArray<osg::Vec3Array>({{0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}}).get());
        const osgrt::CollectedScene scene = collect(zero.get());
        CHECK_EQ(scene.stats.normalsRepaired, 1u);
        if (scene.drawables.size() == 1 && scene.drawables[0].normals.size() == 6)
        {
            const std::vector<osg::Vec3d>& n = scene.drawables[0].normals;
            CHECK_NEAR(n[0], osg::Vec3d(0, 1, 0), tol);
            CHECK_NEAR(n[1], osg::Vec3d(0, 0, 1), tol);
            CHECK_NEAR(n[2], osg::Vec3d(0, 1, 0), tol);
        }
        else
            FAIL("zero-normal square not collected");
    }

    // Byte normals are directions too: (0,0,127) reads as (0,0,1).
    {
        osg::ref_ptr<osg::Geometry> bytes = square();
        bytes->setNormalArray(
            makeArray<osg::Vec3bArray>({osg::Vec3b(0, 0, 127)}, osg::Array::BIND_OVERALL).get());
        const osgrt::CollectedScene scene = collect(bytes.get());
        if (scene.drawables.size() == 1)
            for (const osg::Vec3d& n : scene.drawables[0].normals)
                CHECK_NEAR(n, osg::Vec3d(0, 0, 1), tol);
        else
            FAIL("byte-normal square not collected");
    }

    return osgrt_test::finishChecks("normals_generated_flat_or_expanded");
}
