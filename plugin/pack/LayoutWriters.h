#ifndef OSGRT_PACK_LAYOUTWRITERS_H
#define OSGRT_PACK_LAYOUTWRITERS_H

#include "accel/BottomLevel.h"
#include "accel/InstanceTable.h"
#include "collect/CollectedScene.h"
#include "pack/PackedScene.h"
#include "pack/ScenePlan.h"
#include "pack/SharedVertexTable.h"

namespace osgrt
{

// The writing pass of packScene: each function fills one block of the layout documented in
// shaders/scene_layout.glsl, into buffers allocated to the sizes the ScenePlan gave. `records`
// points at the first slot of the block within osgrt_sceneRecords.

void writeLights(const CollectedScene& scene, const osg::Vec3d& origin, float* records);
void writeMaterials(const MaterialTable& table, float* records);
void writeDrawables(const CollectedScene& scene, const ScenePlan& plan, float* records);
/// The texture records, then the level records from slot `levelRecordsStart` of the buffer
/// (right after the texture records), which the texture records name absolutely.
void writeTextureDirectory(const TextureTable& table, std::size_t levelRecordsStart,
                           float* records);
/// Positions (or the Baldwin-Weber rows, or the shared vertices' indices and records, as
/// plan.triangleLayout says), normals (as BottomLevel stored them, or encoded in the shared
/// vertices), texcoords and colours of every geometry, in its BVH's leaf order, into the four
/// vertex buffers of `packed`; fills packed.triangleSource. `shared` is shareVertices(bottom) for
/// the shared-vertex layout and unused otherwise.
void writeVertices(const CollectedScene& scene, const ScenePlan& plan, const BottomLevel& bottom,
                   const SharedVertexTable& shared, PackedScene& packed);
/// Every geometry's BVH nodes into osgrt_bvhNodes.
void writeBottomLevel(const ScenePlan& plan, const BottomLevel& bottom, PackedBuffer& nodes);
/// The instance records and the top-level nodes into osgrt_instances (slots 0 ..
/// topLevelNodesStart - 1, then the nodes). Rewritten every frame in which an instance moves.
void writeInstances(const InstanceTable& table, int topLevelNodesStart, PackedBuffer& instances);
/// Every distinct image, converted to RGBA8 at its texel offset, and its mipmap levels, each
/// box-filtered from the one above (MipLevels.h).
void writeTexels(const TextureTable& table, PackedBuffer& texels);

} // namespace osgrt

#endif
