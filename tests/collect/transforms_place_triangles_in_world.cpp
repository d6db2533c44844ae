// A triangle under nested transforms lands at hand-computed world positions, and its normals go
// through the inverse transpose (the non-uniform scale makes that differ from the plain matrix).

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/PositionAttitudeTransform>

namespace
{

osg::ref_ptr<osg::Geometry> triangle(const osg::Vec3& a, const osg::Vec3& b, const osg::Vec3& c,
                                     const osg::Vec3* normal)
{
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(osgrt_test::makeArray<osg::Vec3Array>({a, b, c}).get());
    if (normal)
        geometry->setNormalArray(
            osgrt_test::makeArray<osg::Vec3Array>({*normal, *normal, *normal}).get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 3));
    return geometry;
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
    // outer: translate (10,0,0); inner PAT: scale (2,1,1), then 90 degrees about +z, then
    // position (0,0,1). Row vectors: world = ((v * S) * R + (0,0,1)) + (10,0,0).
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::MatrixTransform> outer =
        new osg::MatrixTransform(osg::Matrixd::translate(10.0, 0.0, 0.0));
    osg::ref_ptr<osg::PositionAttitudeTransform> inner = new osg::PositionAttitudeTransform;
    inner->setPosition(osg::Vec3d(0.0, 0.0, 1.0));
    inner->setAttitude(osg::Quat(osg::PI_2, osg::Vec3d(0.0, 0.0, 1.0)));
    inner->setScale(osg::Vec3d(2.0, 1.0, 1.0));
    root->addChild(outer.get());
    outer->addChild(inner.get());

    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    inner->addChild(geode.get());

    const osg::Vec3 diagonal(osg::Vec3(1.0f, 1.0f, 0.0f) / std::sqrt(2.0f));
    osg::ref_ptr<osg::Geometry> withNormals =
        triangle(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0), &diagonal);
    withNormals->setName("withNormals");
    geode->addDrawable(withNormals.get());

    // A tilted triangle without normals: its local face normal is (1,1,1)/sqrt(3).
    osg::ref_ptr<osg::Geometry> tilted =
        triangle(osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0), osg::Vec3(0, 0, 1), nullptr);
    tilted->setName("tilted");
    geode->addDrawable(tilted.get());

    // ABSOLUTE_RF discards the inherited (10,0,0): only its own (0,0,100) applies.
    osg::ref_ptr<osg::MatrixTransform> absolute =
        new osg::MatrixTransform(osg::Matrixd::translate(0.0, 0.0, 100.0));
    absolute->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
    outer->addChild(absolute.get());
    osg::ref_ptr<osg::Geode> absoluteGeode = new osg::Geode;
    osg::ref_ptr<osg::Geometry> absoluteTriangle =
        triangle(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0), nullptr);
    absoluteTriangle->setName("absolute");
    absoluteGeode->addDrawable(absoluteTriangle.get());
    absolute->addChild(absoluteGeode.get());

    // Mirror in x: the world winding reverses, so the collector swaps the last two vertices to
    // keep counter-clockwise about the normal, which stays +z (mirroring x does not touch z).
    const osg::Vec3 up(0.0f, 0.0f, 1.0f);
    osg::ref_ptr<osg::MatrixTransform> mirror =
        new osg::MatrixTransform(osg::Matrixd::scale(-1.0, 1.0, 1.0));
    root->addChild(mirror.get());
    osg::ref_ptr<osg::Geode> mirrorGeode = new osg::Geode;
    osg::ref_ptr<osg::Geometry> mirrored =
        triangle(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0), &up);
    mirrored->setName("mirrored");
    osg::ref_ptr<osg::Geometry> mirroredFlat =
        triangle(osg::Vec3(0, 0, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0), nullptr);
    mirroredFlat->setName("mirroredFlat");
    mirrorGeode->addDrawable(mirrored.get());
    mirrorGeode->addDrawable(mirroredFlat.get());
    mirror->addChild(mirrorGeode.get());

    const osgrt::CollectedScene scene = osgrt::collectScene(*root);
    CHECK_EQ(scene.drawables.size(), 5u);
    CHECK_EQ(scene.stats.trianglesAccepted, 5u);
    const double tol = 1e-6;

    // (0,0,0) -> (10,0,1); (1,0,0) -> scale (2,0,0) -> rotate (0,2,0) -> (10,2,1);
    // (0,1,0) -> rotate (-1,0,0) -> (9,0,1).
    if (const osgrt::CollectedDrawable* d = byName(scene, "withNormals"))
    {
        CHECK_EQ(d->positions.size(), 3u);
        CHECK_NEAR(d->positions[0], osg::Vec3d(10, 0, 1), tol);
        CHECK_NEAR(d->positions[1], osg::Vec3d(10, 2, 1), tol);
        CHECK_NEAR(d->positions[2], osg::Vec3d(9, 0, 1), tol);
        // n * S^-1 = (1/2, 1, 0)/sqrt2, rotate -> (-1, 1/2, 0)/sqrt2, normalise:
        // (-1, 0.5, 0)/sqrt(1.25). The plain matrix would give (-1, 2, 0)/sqrt5 instead.
        const osg::Vec3d expected(-1.0 / std::sqrt(1.25), 0.5 / std::sqrt(1.25), 0.0);
        for (const osg::Vec3d& n : d->normals)
            CHECK_NEAR(n, expected, tol);
        CHECK(!d->normalsGenerated);
        CHECK(d->worldBound.valid());
        for (const osg::Vec3d& p : d->positions)
            CHECK((p - d->worldBound.center()).length() <= d->worldBound.radius() + 1e-9);
    }
    else
        FAIL("drawable withNormals not collected");

    // (1,0,0) -> (10,2,1); (0,1,0) -> (9,0,1); (0,0,1) -> (10,0,2). The flat normal from the
    // world triangle must equal the local face normal through the inverse transpose:
    // (1,1,1) * S^-1 = (0.5,1,1) -> rotate (-1,0.5,1) -> /1.5 = (-2/3, 1/3, 2/3).
    if (const osgrt::CollectedDrawable* d = byName(scene, "tilted"))
    {
        CHECK_NEAR(d->positions[0], osg::Vec3d(10, 2, 1), tol);
        CHECK_NEAR(d->positions[1], osg::Vec3d(9, 0, 1), tol);
        CHECK_NEAR(d->positions[2], osg::Vec3d(10, 0, 2), tol);
        CHECK(d->normalsGenerated);
        for (const osg::Vec3d& n : d->normals)
            CHECK_NEAR(n, osg::Vec3d(-2.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0), tol);
    }
    else
        FAIL("drawable tilted not collected");

    if (const osgrt::CollectedDrawable* d = byName(scene, "absolute"))
    {
        CHECK_NEAR(d->positions[0], osg::Vec3d(0, 0, 100), tol);
        CHECK_NEAR(d->positions[1], osg::Vec3d(1, 0, 100), tol);
        CHECK_NEAR(d->positions[2], osg::Vec3d(0, 1, 100), tol);
        CHECK_NEAR(d->worldMatrix.getTrans(), osg::Vec3d(0, 0, 100), tol);
    }
    else
        FAIL("drawable absolute not collected");

    // Mirrored (x -> -x): a (0,0,0), b (-1,0,0), c (0,1,0), emitted as a, c, b.
    for (const char* name : {"mirrored", "mirroredFlat"})
    {
        if (const osgrt::CollectedDrawable* d = byName(scene, name))
        {
            CHECK_NEAR(d->positions[0], osg::Vec3d(0, 0, 0), tol);
            CHECK_NEAR(d->positions[1], osg::Vec3d(0, 1, 0), tol);
            CHECK_NEAR(d->positions[2], osg::Vec3d(-1, 0, 0), tol);
            for (const osg::Vec3d& n : d->normals)
                CHECK_NEAR(n, osg::Vec3d(0, 0, 1), tol);
            const osg::Vec3d windingNormal =
                (d->positions[1] - d->positions[0]) ^ (d->positions[2] - d->positions[0]);
            CHECK(windingNormal.z() > 0.0);
        }
        else
            FAIL("mirrored drawable not collected");
    }

    return osgrt_test::finishChecks("transforms_place_triangles_in_world");
}
