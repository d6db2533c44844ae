// PackStats counts what was stored and the bytes of every block (slots times 16 for the float
// blocks, 8 per texcoord, 4 per texel): 96 bytes of geometry per untextured triangle, 120 per
// textured one, 48 more with vertex colours, 16 more in the Baldwin-Weber layout; 32 per BVH
// node, 128 per instance record; and its report prints those figures.

#include "CollectTestSupport.h"
#include "PackTestScene.h"

#include <pack/ScenePacker.h>

namespace
{

bool pack(const osgrt::CollectedScene& scene, osgrt::PackedScene& packed,
          osgrt::TriangleLayout layout = osgrt::TriangleLayout::Vertices)
{
    std::string error;
    const bool ok = osgrt::packScene(scene, 1 << 20, packed, error, layout);
    if (!ok) FAIL("packScene failed: " + error);
    return ok;
}

} // namespace

int main()
{
    osgrt::PackedScene packed;
    if (pack(osgrt_test::makeMixedScene(), packed))
    {
        const osgrt::PackStats& s = packed.stats;
        CHECK_EQ(s.drawables, 6u);
        CHECK_EQ(s.triangles, 14u);
        CHECK_EQ(s.texturedTriangles, 7u);
        CHECK_EQ(s.coloredTriangles, 4u);
        CHECK_EQ(s.lights, 2u);
        CHECK_EQ(s.materials, 4u);
        CHECK_EQ(s.materialsMerged, 2u);
        CHECK_EQ(s.textures, 2u);
        CHECK_EQ(s.texturesShared, 1u);
        CHECK_EQ(s.textureImages, 2u);
        CHECK_EQ(s.texels, 16u);
        CHECK_EQ(s.lightBytes, 2u * 112);
        CHECK_EQ(s.materialBytes, 4u * 96);
        CHECK_EQ(s.drawableBytes, 6u * 64);
        CHECK_EQ(s.textureDirectoryBytes, 2u * 48);
        CHECK_EQ(s.positionBytes, 14u * 48);
        CHECK_EQ(s.normalBytes, 14u * 48);
        CHECK_EQ(s.texCoordBytes, 7u * 24);
        CHECK_EQ(s.colorBytes, 4u * 48);
        CHECK_EQ(s.texelBytes, 16u * 4);
        CHECK_EQ(s.geometryBytes(), 1704u);
        // BVH: no drawable has more than 4 triangles, so each geometry is one leaf (6 nodes of
        // 32 bytes); 6 instance records of 128 bytes and 2 * 6 - 1 top-level nodes.
        CHECK_EQ(s.geometries, 6u);
        CHECK_EQ(s.instancedDrawables, 0u);
        CHECK_EQ(s.bytesPerNode, 32u);
        CHECK_EQ(s.bottomLevelNodes, 6u);
        CHECK_EQ(s.bottomLevelBytes, 6u * 32);
        CHECK_EQ(s.bottomLevelDepth, 0);
        CHECK_EQ(s.topLevelNodes, 11u);
        CHECK_EQ(s.instanceBytes, 6u * 128 + 11u * 32);
        CHECK_EQ(s.bvhBytes(), 1312u);
        CHECK_EQ(s.totalBytes(), 2856u + 1312u);
        CHECK_NEAR(s.geometryBytesPerTriangle(), 1704.0 / 14.0, 1e-12);
        CHECK_NEAR(s.totalBytesPerTriangle(), 4168.0 / 14.0, 1e-12);
        // The stats agree with the buffers' own sizes.
        CHECK_EQ(packed.sceneRecords.slotCount * 16,
                 s.lightBytes + s.materialBytes + s.drawableBytes + s.textureDirectoryBytes);
        CHECK_EQ(packed.trianglePositions.slotCount * 16, s.positionBytes);
        CHECK_EQ(packed.bvhNodes.slotCount * 16, s.bottomLevelBytes);
        CHECK_EQ(packed.instances.slotCount * 16, s.instanceBytes);

        const std::string report = s.report();
        std::cout << report;
        CHECK(report.find("6 drawables, 14 triangles (7 textured, 4 with vertex colours), 2 "
                          "lights") != std::string::npos);
        CHECK(report.find("4 distinct, 2 drawables reuse one") != std::string::npos);
        CHECK(report.find("6 nodes of 32 bytes over 6 geometries (0 drawables instance one), "
                          "depth 0") != std::string::npos);
        // 6 leaves: depth between 3 (balanced) and 5 (a chain).
        CHECK(s.topLevelDepth >= 3 && s.topLevelDepth <= 5);
        CHECK(report.find("6 records, 11 top-level nodes, depth " +
                          std::to_string(s.topLevelDepth)) != std::string::npos);
        CHECK(report.find("total 4168 bytes; per triangle 121.7 bytes of geometry, 297.7 bytes in "
                          "all") != std::string::npos);
    }

    // Untextured, uncoloured geometry: exactly 96 bytes per triangle; textured: 120.
    {
        osgrt::CollectedScene scene = osgrt_test::makeMixedScene();
        for (osgrt::CollectedDrawable& drawable : scene.drawables)
        {
            drawable.texture = nullptr;
            drawable.texCoords.clear();
            drawable.colors.clear();
        }
        osgrt::PackedScene plain;
        if (pack(scene, plain)) CHECK_EQ(plain.stats.geometryBytesPerTriangle(), 96.0);
        // The Baldwin-Weber layout: 64 bytes of rows and drawable index instead of 48.
        osgrt::PackedScene rows;
        if (pack(scene, rows, osgrt::TriangleLayout::BaldwinWeberRows))
        {
            CHECK_EQ(rows.stats.geometryBytesPerTriangle(), 112.0);
            CHECK_EQ(rows.trianglePositions.slotCount * 16, rows.stats.positionBytes);
            CHECK(rows.stats.report().find("Baldwin-Weber rows and drawable index, 64 per "
                                           "triangle") != std::string::npos);
        }
    }
    {
        osgrt::CollectedScene scene;
        osgrt_test::addTexturedTriangles(scene, osgrt_test::makeDistinctTextures(3));
        osgrt::PackedScene textured;
        if (pack(scene, textured)) CHECK_EQ(textured.stats.geometryBytesPerTriangle(), 120.0);
    }
    return osgrt_test::finishChecks("pack_stats_count_bytes_per_block");
}
