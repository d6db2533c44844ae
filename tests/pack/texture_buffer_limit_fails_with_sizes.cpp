// Packing checks every buffer texture against GL_MAX_TEXTURE_BUFFER_SIZE before allocating:
// a limit one texel short of a buffer fails with a message naming the buffer, the texels it
// needs and the limit, and leaves the output untouched; a limit equal to the largest buffer
// succeeds. Texels of textures count against the same limit.

#include "CollectTestSupport.h"
#include "PackTestScene.h"

#include <pack/ScenePacker.h>

namespace
{

bool contains(const std::string& text, const std::string& part)
{
    const bool found = text.find(part) != std::string::npos;
    if (!found) std::cerr << "message: " << text << "\n  lacks: " << part << std::endl;
    return found;
}

} // namespace

int main()
{
    const osgrt::CollectedScene scene = osgrt_test::makeMixedScene();
    // The vertex layout, 14 triangles: 42 slots of positions and of normals; the records are 72
    // slots (two textures of 4 and their two level records), the texels 12 + 4 = 16; the
    // instances 6 records of 8 slots and 11 top-level nodes of 2: 70; the records are the largest
    // buffer.
    {
        osgrt::PackedScene packed;
        packed.triangleCount = -7; // must survive a failed packScene
        std::string error;
        CHECK(!osgrt::packScene(scene, 41, packed, error, osgrt::TriangleLayout::Vertices));
        CHECK(contains(error, "buffer texture osgrt_sceneRecords"));
        CHECK(contains(error, "osgrt_trianglePositions (vertex positions of 14 triangles) needs "
                              "42 texels (672 bytes) but GL_MAX_TEXTURE_BUFFER_SIZE is 41 texels"));
        CHECK(contains(error, "osgrt_triangleNormals"));
        CHECK(contains(error, "osgrt_sceneRecords"));
        CHECK(contains(error, "needs 72 texels"));
        CHECK(error.find("osgrt_textureTexels") == std::string::npos);
        CHECK_EQ(packed.triangleCount, -7);
        CHECK(!packed.buffer(osgrt::PackedBufferId::trianglePositions).image.valid());
    }
    {
        osgrt::PackedScene packed;
        std::string error;
        CHECK(!osgrt::packScene(scene, 71, packed, error, osgrt::TriangleLayout::Vertices));
        CHECK(contains(error, "osgrt_sceneRecords"));
        CHECK(contains(error, "needs 72 texels (1152 bytes) but GL_MAX_TEXTURE_BUFFER_SIZE is 71"));
        CHECK(error.find("osgrt_trianglePositions") == std::string::npos);
        CHECK(error.find("osgrt_instances") == std::string::npos);
    }
    {
        osgrt::PackedScene packed;
        std::string error;
        CHECK(!osgrt::packScene(scene, 69, packed, error, osgrt::TriangleLayout::Vertices));
        CHECK(contains(error, "osgrt_instances (6 instances and 11 top-level BVH nodes) needs 70 "
                              "texels (1120 bytes) but GL_MAX_TEXTURE_BUFFER_SIZE is 69"));
        CHECK(contains(error, "osgrt_sceneRecords"));
    }
    {
        osgrt::PackedScene packed;
        std::string error;
        CHECK(osgrt::packScene(scene, 72, packed, error, osgrt::TriangleLayout::Vertices));
        CHECK(error.empty());
        CHECK_EQ(packed.buffer(osgrt::PackedBufferId::sceneRecords).slotCount, 72u);
        CHECK_EQ(packed.buffer(osgrt::PackedBufferId::instances).slotCount, 70u);
    }

    // One 16x16 texture on a single triangle: the texel buffer is the one over the limit.
    {
        osgrt::CollectedScene textured;
        osgrt_test::addTexturedTriangles(
            textured, {osgrt_test::makeTestTexture(GL_RGB, 16, 16, 3, osg::Texture::REPEAT,
                                                   osg::Texture::REPEAT, osg::Texture::LINEAR)});
        osgrt::PackedScene packed;
        std::string error;
        CHECK(!osgrt::packScene(textured, 255, packed, error));
        CHECK(contains(error,
                       "osgrt_textureTexels (texels of 1 images, 0 of them in mipmap levels) "
                       "needs 256 texels (1024 "
                       "bytes) but GL_MAX_TEXTURE_BUFFER_SIZE is 255 texels"));
        CHECK(osgrt::packScene(textured, 256, packed, error));
    }

    // A limit that is no limit at all.
    {
        osgrt::PackedScene packed;
        std::string error;
        CHECK(!osgrt::packScene(scene, 0, packed, error, osgrt::TriangleLayout::Vertices));
        CHECK(contains(error, "GL_MAX_TEXTURE_BUFFER_SIZE of 0 texels is not a usable limit"));
    }
    return osgrt_test::finishChecks("texture_buffer_limit_fails_with_sizes");
}
