#ifndef OSGRT_PACK_LAYOUTWRITERS_H
#define OSGRT_PACK_LAYOUTWRITERS_H

#include "collect/CollectedScene.h"
#include "pack/PackedScene.h"
#include "pack/ScenePlan.h"

namespace osgrt
{

// The writing pass of packScene: each function fills one block of the layout documented in
// shaders/scene_layout.glsl, into buffers allocated to the sizes the ScenePlan gave. `records`
// points at the first slot of the block within osgrt_sceneRecords.

void writeLights(const CollectedScene& scene, const osg::Vec3d& origin, float* records);
void writeMaterials(const MaterialTable& table, float* records);
void writeDrawables(const CollectedScene& scene, const ScenePlan& plan, float* records);
void writeTextureDirectory(const TextureTable& table, float* records);
/// Positions (or the Baldwin-Weber rows, as plan.triangleLayout says), normals, texcoords and
/// colours, into the four vertex buffers of `packed`.
void writeVertices(const CollectedScene& scene, const ScenePlan& plan, PackedScene& packed);
/// Every distinct image, converted to RGBA8 at its texel offset.
void writeTexels(const TextureTable& table, PackedBuffer& texels);

} // namespace osgrt

#endif
