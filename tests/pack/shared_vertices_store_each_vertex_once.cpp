// The shared-vertex layout (shaders/scene_layout.glsl, osgrt_trianglePositions): on the scaling
// scene's relief wall, whose tiles are grids of (q + 1)^2 vertices and 2 q^2 triangles, the
// packer stores each vertex once, so the buffer is 16 bytes per triangle plus 16 per vertex
// (counted here from the grid's shape, not from the packer), the triangles name vertices that
// decode to the same positions as the vertex layout's copies, and the whole packed scene,
// BVH included, takes at most 64 bytes per triangle, against 96 of geometry alone in the vertex
// layout. The octahedral normals: every unit normal within 0.01 degrees (measured: 0.0073)
// after the round trip through the test's own decoder (written from the layout description),
// the axes exact, a zero normal still zero.

#include "CollectTestSupport.h"
#include "SceneLayoutDecoder.h"

#include <ScalingScene.h>
#include <collect/SceneCollector.h>
#include <pack/OctahedralNormal.h>
#include <pack/ScenePacker.h>

#include <cmath>
#include <random>

namespace
{

using osgrt_test::SceneLayoutDecoder;

bool pack(const osgrt::CollectedScene& scene, osgrt::TriangleLayout layout,
          osgrt::PackedScene& packed)
{
    std::string error;
    const bool ok = osgrt::packScene(scene, 1 << 26, packed, error, layout);
    if (!ok) FAIL("packScene failed: " + error);
    return ok;
}

/// In double, from the cross and dot products: a float dot product near 1 alone would hide
/// angles below about 0.02 degrees.
double degreesBetween(const osg::Vec3& a, const osg::Vec3& b)
{
    const osg::Vec3d da(a), db(b);
    return std::atan2((da ^ db).length(), da * db) * 180.0 / M_PI;
}

void checkOctahedralNormals()
{
    std::mt19937 random(7);
    std::normal_distribution<float> gaussian;
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i)
    {
        osg::Vec3f n(gaussian(random), gaussian(random), gaussian(random));
        if (n.length2() < 1e-6f) continue;
        n.normalize();
        const std::uint32_t code = osgrt::encodeOctahedralNormal(n);
        const osg::Vec3 decoded = SceneLayoutDecoder::decodeOctahedral(code);
        // The packer's own decoding (which picks among the rounding candidates) is the shader's.
        CHECK_NEAR(osgrt::decodeOctahedralNormal(code), decoded, 0.0);
        worst = std::max(worst, degreesBetween(decoded, n));
    }
    std::cout << "largest octahedral error over 200000 random normals: " << worst << " degrees\n";
    CHECK(worst < 0.01);
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.f, 1.f})
        {
            osg::Vec3f n(0.f, 0.f, 0.f);
            n[axis] = sign;
            CHECK_NEAR(SceneLayoutDecoder::decodeOctahedral(osgrt::encodeOctahedralNormal(n)), n,
                       0.0);
        }
    CHECK_NEAR(SceneLayoutDecoder::decodeOctahedral(
                   osgrt::encodeOctahedralNormal(osg::Vec3f(0.f, 0.f, 0.f))),
               osg::Vec3(0.f, 0.f, 0.f), 0.0);
}

void checkScalingScene(int quadsPerTileSide, bool checkBytesPerTriangle)
{
    osg::ref_ptr<osg::Node> model = osgrt::scenes::makeScalingScene(quadsPerTileSide);
    const osgrt::CollectedScene scene = osgrt::collectScene(*model);
    osgrt::PackedScene shared, vertices;
    if (!pack(scene, osgrt::TriangleLayout::SharedVertices, shared) ||
        !pack(scene, osgrt::TriangleLayout::Vertices, vertices))
        return;

    // The wall: 8 x 8 tiles of (q + 1)^2 vertices; the mirror: one quad, 4 vertices.
    const std::size_t tiles = std::size_t(osgrt::scenes::scalingSceneTilesPerSide) *
                              std::size_t(osgrt::scenes::scalingSceneTilesPerSide);
    const std::size_t q = std::size_t(quadsPerTileSide);
    const std::size_t triangles = tiles * 2 * q * q + 2;
    const std::size_t sharedVertices = tiles * (q + 1) * (q + 1) + 4;
    CHECK_EQ(std::size_t(shared.triangleCount), triangles);
    CHECK_EQ(std::size_t(shared.stats.sharedVertices), sharedVertices);
    CHECK_EQ(shared.stats.bytes(osgrt::PackedBufferId::trianglePositions),
             16 * triangles + 16 * sharedVertices);
    CHECK_EQ(shared.stats.bytes(osgrt::PackedBufferId::triangleNormals), 0u);
    CHECK_EQ(vertices.stats.geometryBytesPerTriangle(), 96.0);
    std::cout << "q = " << q << ": " << triangles << " triangles, " << sharedVertices
              << " vertices; bytes per triangle in all: shared "
              << shared.stats.totalBytesPerTriangle() << ", vertex layout "
              << vertices.stats.totalBytesPerTriangle() << "\n";
    // Per drawable the records and instances cost about 256 bytes, which only a few triangles
    // per drawable (q = 1: 2) do not amortise.
    if (checkBytesPerTriangle) CHECK(shared.stats.totalBytesPerTriangle() <= 64.0);

    // Same triangles, same order (the BVH is built before the layout is written), same floats.
    const SceneLayoutDecoder sharedDecoder(shared), vertexDecoder(vertices);
    for (int t = 0; t < shared.triangleCount; ++t)
    {
        CHECK_EQ(sharedDecoder.sharedSourceTriangle(t), vertexDecoder.positionW(t, 1));
        for (int v = 0; v < 3; ++v)
        {
            CHECK_NEAR(sharedDecoder.position(t, v), vertexDecoder.position(t, v), 0.0);
            const osg::Vec4 n = vertexDecoder.normal(t, v);
            CHECK(degreesBetween(osg::Vec3(sharedDecoder.normal(t, v).x(),
                                           sharedDecoder.normal(t, v).y(),
                                           sharedDecoder.normal(t, v).z()),
                                 osg::Vec3(n.x(), n.y(), n.z())) < 0.01);
        }
    }
}

} // namespace

int main()
{
    checkOctahedralNormals();
    checkScalingScene(1, false);
    checkScalingScene(12, true);
    return osgrt_test::finishChecks("pack_shared_vertices_store_each_vertex_once");
}
