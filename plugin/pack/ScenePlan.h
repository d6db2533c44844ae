#ifndef OSGRT_PACK_SCENEPLAN_H
#define OSGRT_PACK_SCENEPLAN_H

#include "collect/CollectedScene.h"
#include "pack/MaterialTable.h"
#include "pack/TextureBufferLimit.h"
#include "pack/TextureTable.h"
#include "pack/TriangleLayout.h"

#include <osg/Vec3d>

#include <cstddef>
#include <vector>

namespace osgrt
{

/// Where one drawable's records and vertices go.
struct DrawablePlan
{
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
    std::size_t recordSlots = 0;

    /// One sentence per texture that cannot be packed (PackedScene::warnings).
    std::vector<std::string> warnings;
};

/// The sizing pass of packScene: deduplicates materials and textures (one warning in
/// `ScenePlan::warnings` per texture that cannot be packed, whose drawables then count as
/// untextured), assigns every drawable its
/// first triangle and texcoord/colour offsets, places the record blocks and picks the rebasing
/// origin. Allocates nothing large.
ScenePlan planScene(const CollectedScene& scene, TriangleLayout triangleLayout);

/// The sampler names of the six buffers, in the order of the table in shaders/scene_layout.glsl
/// (and of bufferRequirements and PackedScene::buffers()).
extern const char* const packedBufferSamplers[6];

/// Texels (and bytes) each of the six buffers needs, for the GL_MAX_TEXTURE_BUFFER_SIZE check.
std::vector<TextureBufferRequirement> bufferRequirements(const CollectedScene& scene,
                                                         const ScenePlan& plan);

} // namespace osgrt

#endif
