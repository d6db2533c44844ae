// The mixed scene packed for method=baldwin-weber: osgrt_trianglePositions, read back by
// SceneLayoutDecoder from the layout documented in shaders/scene_layout.glsl, holds per stored
// triangle the rows of an affine map that sends its vertices a, b, c in the geometry's stored
// frame to (0,0,0), (1,0,0), (0,1,0) and whose third row is the triangle's normal over |n|^2,
// then the drawable index and the collected index of the triangle. The vertices are the
// collected double ones taken into the stored frame by the instance's world -> stored matrix
// (the BVH reorders triangles: the packed source index says which collected one each is, and
// must match the vertex layout's). Every other buffer is byte for byte what the vertex layout
// packs, and the stats count 64 position bytes per triangle.

#include "CollectTestSupport.h"
#include "PackTestScene.h"
#include "SceneLayoutDecoder.h"

#include <pack/ScenePacker.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace
{

/// M applied to p in double, with M's float coefficients.
double apply(const osg::Vec4& row, const osg::Vec3d& p)
{
    return double(row.x()) * p.x() + double(row.y()) * p.y() + double(row.z()) * p.z() +
           double(row.w());
}

/// What float rounding of the rows can move row . p + w: each of the four terms by half an ulp.
double roundingBound(const osg::Vec4& row, const osg::Vec3d& p)
{
    const double sum = std::fabs(row.x() * p.x()) + std::fabs(row.y() * p.y()) +
                       std::fabs(row.z() * p.z()) + std::fabs(row.w());
    return 4.0 * std::ldexp(sum, -24);
}

bool sameBytes(const osgrt::PackedBuffer& a, const osgrt::PackedBuffer& b)
{
    return a.image->getTotalSizeInBytes() == b.image->getTotalSizeInBytes() &&
           std::memcmp(a.image->data(), b.image->data(), a.image->getTotalSizeInBytes()) == 0;
}

void checkTriangle(const osgrt_test::DecodedBaldwinWeberTriangle& decoded, const osg::Vec3d& a,
                   const osg::Vec3d& b, const osg::Vec3d& c, int drawableIndex, double tolerance)
{
    const osg::Vec3d vertices[3] = {a, b, c};
    const osg::Vec3d images[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (int v = 0; v < 3; ++v)
        for (int row = 0; row < 3; ++row)
        {
            const double mapped = apply(decoded.row[row], vertices[v]);
            osgrt_test::report(std::fabs(mapped - images[v][row]) <=
                                   roundingBound(decoded.row[row], vertices[v]) + tolerance,
                               __FILE__, __LINE__,
                               "row " + std::to_string(row) + " of vertex " + std::to_string(v) +
                                   " = " + std::to_string(mapped) + ", expected " +
                                   std::to_string(images[v][row]));
        }
    // Row 2 is n / |n|^2: the oriented normal, and 1 / |n| long.
    const osg::Vec3d n = (b - a) ^ (c - a);
    const osg::Vec3d row2(decoded.row[2].x(), decoded.row[2].y(), decoded.row[2].z());
    CHECK_NEAR(row2 * n.length(), n / n.length(), 1e-6);
    CHECK_EQ(decoded.drawableIndex, drawableIndex);
    CHECK_NEAR(osg::Vec2d(decoded.padding), osg::Vec2d(), 0.0);
}

} // namespace

int main()
{
    const osgrt::CollectedScene scene = osgrt_test::makeMixedScene();
    osgrt::PackedScene vertices;
    osgrt::PackedScene rows;
    std::string error;
    if (!osgrt::packScene(scene, 1 << 20, vertices, error, osgrt::TriangleLayout::Vertices) ||
        !osgrt::packScene(scene, 1 << 20, rows, error, osgrt::TriangleLayout::BaldwinWeberRows))
    {
        FAIL("packScene failed: " + error);
        return osgrt_test::finishChecks("baldwin_weber_layout_decodes_to_collected_triangles");
    }
    CHECK(vertices.triangleLayout == osgrt::TriangleLayout::Vertices);
    CHECK(rows.triangleLayout == osgrt::TriangleLayout::BaldwinWeberRows);
    CHECK_EQ(rows.triangleCount, 14);
    CHECK_EQ(rows.buffer(osgrt::PackedBufferId::trianglePositions).slotCount, 14u * 4);
    CHECK_EQ(rows.stats.bytes(osgrt::PackedBufferId::trianglePositions), 14u * 64);
    CHECK_EQ(rows.stats.bytes(osgrt::PackedBufferId::trianglePositions),
             rows.buffer(osgrt::PackedBufferId::trianglePositions).slotCount * 16);
    CHECK_EQ(rows.stats.bytes(osgrt::PackedBufferId::triangleNormals),
             vertices.stats.bytes(osgrt::PackedBufferId::triangleNormals));
    CHECK_EQ(rows.stats.geometryBytes(), vertices.stats.geometryBytes() + 14 * 16);
    CHECK(rows.stats.report().find("Baldwin-Weber rows") != std::string::npos);

    // Only the positions block differs.
    CHECK(sameBytes(rows.buffer(osgrt::PackedBufferId::sceneRecords),
                    vertices.buffer(osgrt::PackedBufferId::sceneRecords)));
    CHECK(sameBytes(rows.buffer(osgrt::PackedBufferId::triangleNormals),
                    vertices.buffer(osgrt::PackedBufferId::triangleNormals)));
    CHECK(sameBytes(rows.buffer(osgrt::PackedBufferId::vertexTexCoords),
                    vertices.buffer(osgrt::PackedBufferId::vertexTexCoords)));
    CHECK(sameBytes(rows.buffer(osgrt::PackedBufferId::vertexColors),
                    vertices.buffer(osgrt::PackedBufferId::vertexColors)));
    CHECK(sameBytes(rows.buffer(osgrt::PackedBufferId::textureTexels),
                    vertices.buffer(osgrt::PackedBufferId::textureTexels)));
    CHECK_NEAR(rows.origin, vertices.origin, 0.0);

    const osgrt_test::SceneLayoutDecoder decoder(rows);
    const osgrt_test::SceneLayoutDecoder vertexDecoder(vertices);
    int triangle = 0;
    for (; triangle < rows.triangleCount; ++triangle)
    {
        const osgrt_test::DecodedBaldwinWeberTriangle decoded =
            decoder.baldwinWeberTriangle(triangle);
        const int d = vertexDecoder.positionW(triangle, 0);
        CHECK_EQ(decoded.sourceTriangle, vertexDecoder.positionW(triangle, 1));
        CHECK_EQ(decoded.sourceTriangle, rows.triangleSource[std::size_t(triangle)]);
        if (d < 0 || std::size_t(d) >= scene.drawables.size()) continue;
        const osgrt::CollectedDrawable& drawable = scene.drawables[std::size_t(d)];
        const std::size_t source = std::size_t(decoded.sourceTriangle);
        if (3 * source + 2 >= drawable.positions.size()) continue;
        // The stored frame: world -> rebased -> the instance's stored coordinates, in double.
        const osg::Matrixd& toStored = rows.instanceTable.instances()[std::size_t(d)].worldToStored;
        osg::Vec3d stored[3];
        double magnitude = 0.0;
        for (int v = 0; v < 3; ++v)
        {
            stored[v] = (drawable.positions[3 * source + std::size_t(v)] - rows.origin) * toStored;
            magnitude = std::max({magnitude, std::fabs(stored[v].x()), std::fabs(stored[v].y()),
                                  std::fabs(stored[v].z())});
        }
        // The rows were made from the stored float vertices: allow their rounding, relative to
        // the triangle's size, on top of the rows' own.
        const double size =
            std::max((stored[1] - stored[0]).length(), (stored[2] - stored[0]).length());
        checkTriangle(decoded, stored[0], stored[1], stored[2], d,
                      8.0 * std::ldexp(magnitude, -24) / std::max(size, 1e-30));
    }
    CHECK_EQ(triangle, 14);
    return osgrt_test::finishChecks("baldwin_weber_layout_decodes_to_collected_triangles");
}
