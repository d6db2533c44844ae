#ifndef OSGRT_PACK_PACKSTATS_H
#define OSGRT_PACK_PACKSTATS_H

#include "pack/PackedBufferTable.h"
#include "pack/TriangleLayout.h"

#include <cstddef>
#include <string>

namespace osgrt
{

/// What packing stored, and how many bytes each buffer of shaders/scene_layout.glsl takes (and
/// each record block within osgrt_sceneRecords). Byte counts are the buffers' data; an empty
/// buffer's one padding slot is not counted.
struct PackStats
{
    unsigned int drawables = 0;
    unsigned int triangles = 0;
    unsigned int texturedTriangles = 0;
    unsigned int coloredTriangles = 0;
    unsigned int lights = 0;
    /// Distinct materials stored, and drawables whose material an earlier drawable had already
    /// stored (so drawables == materials + materialsMerged).
    unsigned int materials = 0;
    unsigned int materialsMerged = 0;
    /// Texture directory entries stored, drawables that reused an entry, distinct images whose
    /// texels are stored, and drawables whose texture could not be packed (drawn untextured).
    unsigned int textures = 0;
    unsigned int texturesShared = 0;
    unsigned int textureImages = 0;
    unsigned int texturesRejected = 0;
    std::size_t texels = 0;
    /// Of texels, those in mipmap levels 1 and below, and the images that have levels (their
    /// bytes: mipTexels * 4; TextureTable.h says which textures get levels).
    std::size_t mipTexels = 0;
    unsigned int mipmappedImages = 0;
    /// What the positions buffer holds; it sets its bytes per triangle (48, 64, or 16 plus the
    /// shared vertices' 16 each).
    TriangleLayout triangleLayout = TriangleLayout::Vertices;
    /// Distinct vertices stored by the shared-vertex layout (0 in the others).
    unsigned int sharedVertices = 0;

    /// The eight buffers' texels, bytes and contents (sizePackedBuffers in ScenePlan.h).
    PackedBufferSizes buffers;
    std::size_t bytes(PackedBufferId id) const { return buffers[index(id)].bytes; }
    /// The record blocks of osgrt_sceneRecords, which together are its bytes.
    std::size_t lightBytes = 0;
    std::size_t materialBytes = 0;
    std::size_t drawableBytes = 0;
    /// The texture records and their mipmap level records.
    std::size_t textureDirectoryBytes = 0;

    /// Distinct geometries stored, and drawables that share one an earlier drawable stored
    /// (drawables == geometries + sharingDrawables).
    unsigned int geometries = 0;
    unsigned int sharingDrawables = 0;
    unsigned int bottomLevelNodes = 0;
    unsigned int topLevelNodes = 0;
    std::size_t bytesPerNode = 0;
    int topLevelDepth = -1;
    int bottomLevelDepth = -1;
    /// Wall-clock time of building both levels.
    double bvhBuildMilliseconds = 0.0;

    /// Positions, normals, texcoords and colours: the bytes that grow with the triangle count.
    std::size_t geometryBytes() const;
    /// Both BVH levels and the instance records.
    std::size_t bvhBytes() const;
    /// Bottom-level bytes / triangles (0 without triangles).
    double bvhBytesPerTriangle() const;
    std::size_t totalBytes() const;
    /// geometryBytes() / triangles (0 for a scene without triangles).
    double geometryBytesPerTriangle() const;
    /// totalBytes() / triangles, records and texels included (0 without triangles).
    double totalBytesPerTriangle() const;

    /// A multi-line report, one buffer per line with its bytes and contents (and the record
    /// blocks of osgrt_sceneRecords), for the plugin's stats option.
    std::string report() const;
};

} // namespace osgrt

#endif
