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
        // Two texture records of 64 bytes and one level record of 16 for each image (GL_LINEAR
        // minification: level 0 only).
        CHECK_EQ(s.textureDirectoryBytes, 2u * 64 + 2u * 16);
        CHECK_EQ(s.mipTexels, 0u);
        CHECK_EQ(s.mipmappedImages, 0u);
        CHECK_EQ(s.bytes(osgrt::PackedBufferId::trianglePositions), 14u * 48);
        CHECK_EQ(s.bytes(osgrt::PackedBufferId::triangleNormals), 14u * 48);
        CHECK_EQ(s.bytes(osgrt::PackedBufferId::vertexTexCoords), 7u * 24);
        CHECK_EQ(s.bytes(osgrt::PackedBufferId::vertexColors), 4u * 48);
        CHECK_EQ(s.bytes(osgrt::PackedBufferId::textureTexels), 16u * 4);
        CHECK_EQ(s.geometryBytes(), 1704u);
        // BVH: no drawable has more than 4 triangles, so each geometry is one leaf (6 nodes of
        // 32 bytes); 6 instance records of 128 bytes and 2 * 6 - 1 top-level nodes.
        CHECK_EQ(s.geometries, 6u);
        CHECK_EQ(s.sharingDrawables, 0u);
        CHECK_EQ(s.bytesPerNode, 32u);
        CHECK_EQ(s.bottomLevelNodes, 6u);
        CHECK_EQ(s.bytes(osgrt::PackedBufferId::bvhNodes), 6u * 32);
        CHECK_EQ(s.bottomLevelDepth, 0);
        CHECK_EQ(s.topLevelNodes, 11u);
        CHECK_EQ(s.bytes(osgrt::PackedBufferId::instances), 6u * 128 + 11u * 32);
        CHECK_EQ(s.bvhBytes(), 1312u);
        CHECK_EQ(s.totalBytes(), 2920u + 1312u);
        CHECK_NEAR(s.geometryBytesPerTriangle(), 1704.0 / 14.0, 1e-12);
        CHECK_NEAR(s.totalBytesPerTriangle(), 4232.0 / 14.0, 1e-12);
        // The stats agree with the buffers' own sizes.
        CHECK_EQ(packed.buffer(osgrt::PackedBufferId::sceneRecords).slotCount * 16,
                 s.lightBytes + s.materialBytes + s.drawableBytes + s.textureDirectoryBytes);
        CHECK_EQ(packed.buffer(osgrt::PackedBufferId::trianglePositions).slotCount * 16,
                 s.bytes(osgrt::PackedBufferId::trianglePositions));
        CHECK_EQ(packed.buffer(osgrt::PackedBufferId::bvhNodes).slotCount * 16,
                 s.bytes(osgrt::PackedBufferId::bvhNodes));
        CHECK_EQ(packed.buffer(osgrt::PackedBufferId::instances).slotCount * 16,
                 s.bytes(osgrt::PackedBufferId::instances));

        const std::string report = s.report();
        std::cout << report;
        CHECK(report.find("6 drawables, 14 triangles (7 textured, 4 with vertex colours), 2 "
                          "lights") != std::string::npos);
        CHECK(report.find("4 distinct, 2 drawables reuse one") != std::string::npos);
        // 6 leaves: depth between 3 (balanced) and 5 (a chain).
        CHECK(s.topLevelDepth >= 3 && s.topLevelDepth <= 5);
        CHECK(report.find("BVH: 32 bytes per node, bottom-level depth 0, top-level depth " +
                          std::to_string(s.topLevelDepth) +
                          "; 6 geometries (0 drawables share one)\n") != std::string::npos);
        CHECK(report.find("\n  instances                   1120 bytes  6 instances and 11 "
                          "top-level BVH nodes\n") != std::string::npos);
        CHECK(report.find("\n    texture directory          160 bytes  2 textures, 1 drawables "
                          "reuse one, 0 rejected\n") != std::string::npos);
        CHECK(report.find("\n    mipmap levels                0 bytes  0 images with levels, 0 "
                          "texels\n") != std::string::npos);
        // One line per buffer of the table, in its order, with the sizes the allocation used.
        std::size_t at = 0;
        for (osgrt::PackedBufferId id : osgrt::packedBufferIds())
        {
            const osgrt::PackedBufferSize& size = s.buffers[osgrt::index(id)];
            const osgrt::PackedBuffer& buffer = packed.buffer(id);
            const std::string name = osgrt::packedBufferKind(id).name;
            CHECK(buffer.id == id);
            CHECK_EQ(size.texels, buffer.slotCount);
            CHECK_EQ(buffer.requirement.texels, size.texels);
            CHECK_EQ(buffer.requirement.contents, size.contents);
            CHECK_EQ(buffer.requirement.buffer, std::string(buffer.samplerName()));
            CHECK(size.bytes <= size.texels * buffer.requirement.bytesPerTexel);
            const std::size_t line = report.find("\n  " + name + " ", at);
            CHECK(line != std::string::npos);
            if (line == std::string::npos) continue;
            const std::size_t end = report.find('\n', line + 1);
            const std::string text = report.substr(line + 1, end - line - 1);
            CHECK(text.find(" " + std::to_string(size.bytes) + " bytes  " + size.contents) !=
                  std::string::npos);
            at = end;
        }
        CHECK(report.find("total 4232 bytes; per triangle 121.7 bytes of geometry, 302.3 bytes in "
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
            CHECK_EQ(rows.buffer(osgrt::PackedBufferId::trianglePositions).slotCount * 16,
                     rows.stats.bytes(osgrt::PackedBufferId::trianglePositions));
            CHECK(rows.stats.report().find("Baldwin-Weber rows of 14 triangles") !=
                  std::string::npos);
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
