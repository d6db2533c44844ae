#ifndef OSGRT_PACK_SCENEPLAN_H
#define OSGRT_PACK_SCENEPLAN_H

#include "accel/SharedGeometry.h"
#include "collect/CollectedScene.h"
#include "pack/MaterialTable.h"
#include "pack/PackedBufferTable.h"
#include "pack/TextureTable.h"
#include "pack/TriangleLayout.h"

#include <osg/Vec3d>

#include <cstddef>
#include <vector>

namespace osgrt
{

/// Where one drawable's records go, and which geometry (triangle range) it uses.
struct DrawablePlan
{
    int geometry = 0;
    int firstTriangle = 0;
    int materialIndex = 0;
    int textureIndex = -1;
    int texCoordOffset = -1;
    int colorOffset = -1;
};

/// Everything decided before anything is written: the tables, counts and offsets.
struct ScenePlan
{
    MaterialTable materials;
    TextureTable textures;
    std::vector<DrawablePlan> drawables;
    std::vector<GeometryPlan> geometries;
    /// Stored triangles: one set per geometry, so a shared geometry counts once.
    std::size_t triangles = 0;
    std::size_t texCoords = 0;
    std::size_t colors = 0;
    unsigned int texturedTriangles = 0;
    unsigned int coloredTriangles = 0;
    unsigned int texturesRejected = 0;
    osg::Vec3d origin;
    TriangleLayout triangleLayout = TriangleLayout::Vertices;

    std::size_t materialRecordsStart = 0;
    std::size_t drawableRecordsStart = 0;
    std::size_t textureRecordsStart = 0;
    /// The mipmap level records (TextureTable::levelRecordCount), after the textures'.
    std::size_t textureLevelRecordsStart = 0;
    std::size_t recordSlots = 0;

    /// One sentence per texture that cannot be packed (PackedScene::warnings).
    std::vector<std::string> warnings;
};

/// The sizing pass of packScene: deduplicates materials and textures (one warning in
/// `ScenePlan::warnings` per texture that cannot be packed, whose drawables then count as
/// untextured), groups the drawables into geometries (SharedGeometry.h), assigns every
/// geometry its first triangle and texcoord/colour offsets (which its drawables' records repeat),
/// places the record blocks and picks the rebasing origin. Allocates nothing large.
ScenePlan planScene(const CollectedScene& scene, TriangleLayout triangleLayout);

/// Texels, bytes and contents of each of the eight buffers (PackedBufferTable.h), the one place
/// they are computed: for the GL_MAX_TEXTURE_BUFFER_SIZE check, the allocation and the stats.
/// The BVH's two buffers need its node counts, the shared-vertex layout its vertex count
/// (SharedVertexTable.h; 0 for the other layouts).
PackedBufferSizes sizePackedBuffers(const CollectedScene& scene, const ScenePlan& plan,
                                    std::size_t bottomLevelNodes, std::size_t topLevelNodes,
                                    std::size_t sharedVertices);

} // namespace osgrt

#endif
