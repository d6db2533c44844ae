// floor=COEF (floor/GroundPlane.h) on a hand-made model under a rotating, translating transform:
// - the floor is one horizontal square just below the world bounding box's lowest point
//   (z = zmin - 1e-3 r), centred under the box, 3 r to each edge, r the model's sphere radius;
// - stage 1 collects it with the coefficient (and the model's own drawables without one), unlit,
//   the checker texture with GL_REPEAT, GL_LINEAR_MIPMAP_LINEAR / GL_LINEAR and 64x64 texels in
//   8x8 cells, or no texture for :plain;
// - the raytrace root buildRaytraceGraph makes from it reports the model's bounding sphere and
//   the TrackballManipulator's home view is the model's alone (the floor is left out of it), while
//   culling is off above the floor so the smaller sphere cannot cull it;
// - a model with no geometry gets no floor and a reason.
// The expected numbers are worked out here from the model's vertices, not read from the code.

#include "CollectTestSupport.h"

#include <collect/SceneCollector.h>
#include <floor/GroundPlane.h>
#include <graph/RaytraceGraph.h>
#include <pack/ScenePacker.h>

#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/Program>
#include <osg/Texture2D>
#include <osgGA/TrackballManipulator>

#include <algorithm>
#include <limits>

namespace
{

/// A tetrahedron's four faces, in a transform that rotates it 30 degrees about z and moves it.
osg::ref_ptr<osg::MatrixTransform> makeModel(osg::Matrixd& world)
{
    const osg::Vec3 a(0, 0, 1), b(2, 0, 3), c(0, 1, 2), d(1, 1, 4);
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setName("model part");
    geometry->setVertexArray(
        osgrt_test::makeArray<osg::Vec3Array>({a, b, c, a, c, d, a, d, b, b, d, c}).get());
    geometry->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLES, 0, 12));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(geometry.get());
    world = osg::Matrixd::rotate(osg::DegreesToRadians(30.0), osg::Vec3d(0, 0, 1)) *
            osg::Matrixd::translate(10, 20, 5);
    osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform(world);
    transform->addChild(geode.get());
    return transform;
}

const osgrt::CollectedDrawable* findDrawable(const osgrt::CollectedScene& scene,
                                             const std::string& name)
{
    for (const osgrt::CollectedDrawable& drawable : scene.drawables)
        if (drawable.drawable && drawable.drawable->getName() == name) return &drawable;
    return nullptr;
}

void homeOf(osg::Node& scene, osg::Vec3d& eye, osg::Vec3d& centre, osg::Vec3d& up)
{
    osg::ref_ptr<osgGA::TrackballManipulator> manipulator = new osgGA::TrackballManipulator;
    manipulator->setNode(&scene);
    manipulator->computeHomePosition();
    manipulator->getHomePosition(eye, centre, up);
}

void checkFloor(const osgrt::FloorOption& floor)
{
    osg::Matrixd world;
    osg::ref_ptr<osg::MatrixTransform> model = makeModel(world);
    // The model's world box and sphere, from its vertices.
    osg::BoundingBoxd box;
    for (const osg::Vec3& v :
         {osg::Vec3(0, 0, 1), osg::Vec3(2, 0, 3), osg::Vec3(0, 1, 2), osg::Vec3(1, 1, 4)})
        box.expandBy(osg::Vec3d(v) * world);
    const double zMin = 6.0; // the lowest vertex (z 1) moved up by 5; the rotation keeps z
    CHECK_NEAR(box.zMin(), zMin, 1e-12);
    const osg::BoundingSphere sphere = model->getBound();
    const double radius = sphere.radius();

    std::string problem;
    osg::ref_ptr<osg::Group> scene = osgrt::addGroundPlane(*model, floor, problem);
    CHECK(scene.valid());
    if (!scene) return;
    CHECK(problem.empty());
    CHECK_EQ(scene->getNumChildren(), 2u);
    CHECK(scene->getChild(0) == model.get());

    const osgrt::CollectedScene collected = osgrt::collectScene(*scene);
    CHECK_EQ(collected.drawables.size(), std::size_t(2));
    const osgrt::CollectedDrawable* part = findDrawable(collected, "model part");
    const osgrt::CollectedDrawable* plane = findDrawable(collected, "raytrace floor");
    CHECK(part && plane);
    if (!part || !plane) return;
    CHECK_EQ(part->reflectionCoefficient, 0.0f);
    CHECK_EQ(plane->reflectionCoefficient, floor.coefficient);
    CHECK(!plane->lightingEnabled);
    CHECK_EQ(plane->positions.size(), std::size_t(6));

    // Under the box, just below its lowest point, centred, 3 r to each edge.
    const double height = zMin - 1e-3 * radius;
    double xMin = std::numeric_limits<double>::max(), xMax = -xMin, yMin = xMin, yMax = -xMin;
    for (std::size_t i = 0; i < plane->positions.size(); ++i)
    {
        const osg::Vec3d& p = plane->positions[i];
        CHECK_NEAR(p.z(), height, 1e-5); // float vertices
        CHECK(p.z() < zMin);
        CHECK(osgrt_test::near(plane->normals[i], osg::Vec3d(0, 0, 1), 1e-12));
        xMin = std::min(xMin, p.x());
        xMax = std::max(xMax, p.x());
        yMin = std::min(yMin, p.y());
        yMax = std::max(yMax, p.y());
    }
    CHECK_NEAR(xMin, box.center().x() - 3 * radius, 1e-5);
    CHECK_NEAR(xMax, box.center().x() + 3 * radius, 1e-5);
    CHECK_NEAR(yMin, box.center().y() - 3 * radius, 1e-5);
    CHECK_NEAR(yMax, box.center().y() + 3 * radius, 1e-5);

    if (floor.pattern == osgrt::FloorPattern::Checker)
    {
        const osg::Texture2D* texture = dynamic_cast<const osg::Texture2D*>(plane->texture.get());
        CHECK(texture);
        CHECK_EQ(plane->texCoords.size(), std::size_t(6));
        if (texture)
        {
            CHECK_EQ(texture->getFilter(osg::Texture::MIN_FILTER),
                     osg::Texture::LINEAR_MIPMAP_LINEAR);
            CHECK_EQ(texture->getFilter(osg::Texture::MAG_FILTER), osg::Texture::LINEAR);
            CHECK_EQ(texture->getWrap(osg::Texture::WRAP_S), osg::Texture::REPEAT);
            CHECK_EQ(texture->getWrap(osg::Texture::WRAP_T), osg::Texture::REPEAT);
            const osg::Image* image = texture->getImage();
            CHECK(image && image->s() == 64 && image->t() == 64);
            if (image && image->s() == 64 && image->t() == 64)
            {
                // 8 texels per cell: light at (0,0) and (8,8), dark at (8,0) and (0,63).
                CHECK_EQ(int(image->data(0, 0)[0]), 204);
                CHECK_EQ(int(image->data(7, 7)[0]), 204);
                CHECK_EQ(int(image->data(8, 8)[1]), 204);
                CHECK_EQ(int(image->data(8, 0)[2]), 77);
                CHECK_EQ(int(image->data(0, 63)[0]), 77);
                CHECK_EQ(int(image->data(63, 63)[3]), 255);
            }
        }
        float sMax = 0.0f;
        for (const osg::Vec2& st : plane->texCoords)
            sMax = std::max(sMax, st.x());
        CHECK_EQ(sMax, 4.0f); // the image repeats 4 times: 32 x 32 cells
    }
    else
    {
        CHECK(!plane->texture);
        CHECK(!plane->colors.empty() &&
              osgrt_test::near(plane->colors[0], osg::Vec4(0.55f, 0.55f, 0.55f, 1.0f), 1e-6));
    }

    // The home view: the group, and the raytrace root built on it, report the model's sphere.
    CHECK(
        osgrt_test::near(osg::Vec3d(scene->getBound().center()), osg::Vec3d(sphere.center()), 0.0));
    CHECK_EQ(scene->getBound().radius(), sphere.radius());
    osgrt::PackedScene packed;
    std::string error;
    CHECK(osgrt::packScene(collected, 1 << 20, packed, error));
    osgrt::RaytraceOptions settings;
    settings.floor = floor;
    osg::ref_ptr<osg::Program> program = new osg::Program;
    const osgrt::RaytraceGraph graph =
        osgrt::buildRaytraceGraph(*scene, collected, packed, *program, settings, "floor.osgt");
    CHECK_EQ(graph.root->getBound().radius(), sphere.radius());
    osg::Vec3d modelEye, modelCentre, modelUp, rootEye, rootCentre, rootUp;
    homeOf(*model, modelEye, modelCentre, modelUp);
    homeOf(*graph.root, rootEye, rootCentre, rootUp);
    osgrt_test::report(osgrt_test::near(rootEye, modelEye, 1e-9) &&
                           osgrt_test::near(rootCentre, modelCentre, 1e-9),
                       __FILE__, __LINE__, "the home view is the model's alone");
    // Without the callback the sphere would reach the floor's corners (3 r away sideways).
    osg::BoundingSphere honest;
    honest.expandBy(model->getBound());
    honest.expandBy(scene->getChild(1)->getBound());
    CHECK(honest.radius() > 2.5f * sphere.radius());
    // The smaller sphere must not cull the floor: culling is off on the group and above it.
    CHECK(!scene->isCullingActive());
    CHECK(!graph.root->isCullingActive());
    CHECK(scene->getChild(1)->isCullingActive());
}

} // namespace

int main()
{
    osgrt::FloorOption checker;
    checker.present = true;
    checker.coefficient = 0.5f;
    checkFloor(checker);
    osgrt::FloorOption plain = checker;
    plain.pattern = osgrt::FloorPattern::Plain;
    plain.coefficient = 0.25f;
    checkFloor(plain);

    osg::ref_ptr<osg::Group> empty = new osg::Group;
    std::string problem;
    CHECK(!osgrt::addGroundPlane(*empty, checker, problem));
    CHECK_EQ(problem, std::string("no floor: the model has no bounding box to stand on"));

    return osgrt_test::finishChecks("floor_lies_under_model_and_keeps_home_view");
}
