#include "pack/ScenePacker.h"

#include "accel/BottomLevel.h"
#include "accel/BvhBuilder.h"
#include "accel/InstanceTable.h"
#include "pack/LayoutWriters.h"
#include "pack/SceneLayout.h"
#include "pack/ScenePlan.h"
#include "pack/SharedVertexTable.h"
#include "pack/TextureBufferLimit.h"

#include <osg/BufferObject>

#include <algorithm>
#include <chrono>
#include <cstring>

namespace osgrt
{

// The bottom level is built with the default settings; the shader's stack keeps a leaf's count
// in layout::bvhStackCountBits bits.
static_assert(BvhBuildSettings{}.maxLeafSize <= layout::bvhMaxLeafTriangles,
              "bottom-level leaves larger than the layout allows");

namespace
{

/// An image one row of max(1, slots) zeroed texels, and the TextureBuffer that uploads it
/// (GL_STATIC_DRAW: the scene is packed once; TextureBuffer's own default is GL_STREAM_DRAW;
/// GL_DYNAMIC_DRAW for the instances, which moving transforms rewrite).
PackedBuffer allocateBuffer(PackedBufferId id, const PackedBufferSize& size)
{
    const PackedBufferKind& kind = packedBufferKind(id);
    PackedBuffer buffer;
    buffer.id = id;
    buffer.slotCount = size.texels;
    buffer.requirement = textureBufferRequirement(id, size);
    const bool bytes = kind.bytesPerTexel == layout::texelSlotBytes;
    buffer.image = new osg::Image;
    buffer.image->allocateImage(int(std::max<std::size_t>(1, size.texels)), 1, 1, GL_RGBA,
                                bytes ? GL_UNSIGNED_BYTE : GL_FLOAT);
    buffer.image->setInternalTextureFormat(kind.internalFormat);
    std::memset(buffer.image->data(), 0, buffer.image->getTotalSizeInBytes());

    osg::ref_ptr<osg::VertexBufferObject> bufferObject = new osg::VertexBufferObject;
    // Uploads bind the buffer to its target behind osg::State's back. On GL_ARRAY_BUFFER (the
    // VertexBufferObject default) a re-upload between frames leaves it bound where State believes
    // none is, and the next client-side vertex arrays (a display list compiled after it) are read
    // as offsets into this buffer. GL_TEXTURE_BUFFER is the binding a buffer texture's storage
    // belongs to, and nothing else in OSG uses it.
    bufferObject->setTarget(GL_TEXTURE_BUFFER);
    // The instances buffer is rewritten when transforms move; the others never change.
    bufferObject->setUsage(kind.rewrittenWhenMoving ? GL_DYNAMIC_DRAW_ARB : GL_STATIC_DRAW_ARB);
    buffer.image->setBufferObject(bufferObject.get());

    buffer.texture = new osg::TextureBuffer;
    buffer.texture->setName(kind.sampler);
    buffer.texture->setImage(buffer.image.get());
    buffer.texture->setInternalFormat(kind.internalFormat);
    buffer.texture->setTextureWidth(buffer.image->s());
    return buffer;
}

void fillStats(const CollectedScene& scene, const ScenePlan& plan, const BottomLevel& bottom,
               const InstanceTable& table, const PackedBufferSizes& sizes,
               std::size_t sharedVertexCount, PackStats& stats)
{
    stats.drawables = unsigned(scene.drawables.size());
    stats.triangles = unsigned(plan.triangles);
    stats.texturedTriangles = plan.texturedTriangles;
    stats.coloredTriangles = plan.coloredTriangles;
    stats.lights = unsigned(scene.lights.size());
    stats.materials = unsigned(plan.materials.materials().size());
    stats.materialsMerged = plan.materials.mergedCount();
    stats.textures = unsigned(plan.textures.textures().size());
    stats.texturesShared = plan.textures.sharedCount();
    stats.textureImages = unsigned(plan.textures.images().size());
    stats.texturesRejected = plan.texturesRejected;
    stats.texels = plan.textures.texelCount();
    stats.mipTexels = plan.textures.mipTexelCount();
    stats.mipmappedImages = 0;
    for (const PackedTextureImage& image : plan.textures.images())
        stats.mipmappedImages += image.mipmapped ? 1u : 0u;
    stats.triangleLayout = plan.triangleLayout;
    stats.sharedVertices = unsigned(sharedVertexCount);

    stats.buffers = sizes;
    // The record blocks within osgrt_sceneRecords, from where the plan placed them.
    const std::size_t slot = layout::floatSlotBytes;
    stats.lightBytes = plan.materialRecordsStart * slot;
    stats.materialBytes = (plan.drawableRecordsStart - plan.materialRecordsStart) * slot;
    stats.drawableBytes = (plan.textureRecordsStart - plan.drawableRecordsStart) * slot;
    stats.textureDirectoryBytes = (plan.recordSlots - plan.textureRecordsStart) * slot;

    stats.geometries = unsigned(plan.geometries.size());
    stats.sharingDrawables = unsigned(scene.drawables.size() - plan.geometries.size());
    stats.bottomLevelNodes = unsigned(bottom.nodeCount);
    stats.topLevelNodes = unsigned(table.topLevel().nodes.size());
    stats.bytesPerNode = layout::bvhNodeSlots * slot;
    stats.topLevelDepth = table.topLevel().depth;
    stats.bottomLevelDepth = bottom.maxDepth;
}

} // namespace

bool packScene(const CollectedScene& scene, GLint maxTextureBufferTexels, PackedScene& packed,
               std::string& error, TriangleLayout triangleLayout)
{
    const ScenePlan plan = planScene(scene, triangleLayout);

    const auto buildStart = std::chrono::steady_clock::now();
    BottomLevel bottom = buildBottomLevel(scene, plan.geometries);
    std::vector<int> drawableGeometry;
    std::vector<osg::Matrixd> worldMatrices;
    std::vector<osg::BoundingSphered> worldSpheres;
    for (std::size_t d = 0; d < scene.drawables.size(); ++d)
    {
        drawableGeometry.push_back(plan.drawables[d].geometry);
        worldMatrices.push_back(scene.drawables[d].worldMatrix);
        worldSpheres.push_back(scene.drawables[d].worldBound);
    }
    InstanceTable table(bottom.tableGeometries, drawableGeometry, worldMatrices, worldSpheres,
                        plan.origin);
    const std::chrono::duration<double, std::milli> buildTime =
        std::chrono::steady_clock::now() - buildStart;

    // The vertices are shared before sizing: the vertex count decides the buffer's size.
    const SharedVertexTable sharedVertices = plan.triangleLayout == TriangleLayout::SharedVertices
                                                 ? shareVertices(bottom)
                                                 : SharedVertexTable();
    const PackedBufferSizes sizes =
        sizePackedBuffers(scene, plan, bottom.nodeCount, table.topLevel().nodes.size(),
                          sharedVertices.positions.size());
    std::vector<TextureBufferRequirement> requirements;
    for (PackedBufferId id : packedBufferIds())
        requirements.push_back(textureBufferRequirement(id, sizes[index(id)]));
    if (!checkTextureBufferLimit(requirements, maxTextureBufferTexels, error)) return false;

    PackedScene result;
    for (PackedBufferId id : packedBufferIds())
        result.buffer(id) = allocateBuffer(id, sizes[index(id)]);

    float* records =
        reinterpret_cast<float*>(result.buffer(PackedBufferId::sceneRecords).image->data());
    writeLights(scene, plan.origin, records);
    writeMaterials(plan.materials, records + 4 * plan.materialRecordsStart);
    writeDrawables(scene, plan, records + 4 * plan.drawableRecordsStart);
    writeTextureDirectory(plan.textures, plan.textureLevelRecordsStart,
                          records + 4 * plan.textureRecordsStart);
    writeVertices(scene, plan, bottom, sharedVertices, result);
    writeTexels(plan.textures, result.buffer(PackedBufferId::textureTexels));
    writeBottomLevel(plan, bottom, result.buffer(PackedBufferId::bvhNodes));
    result.topLevelNodesStart = int(scene.drawables.size()) * layout::instanceSlots;
    result.topLevelNodeCount = int(table.topLevel().nodes.size());
    writeInstances(table, result.topLevelNodesStart, result.buffer(PackedBufferId::instances));

    result.lightCount = int(scene.lights.size());
    result.materialCount = int(plan.materials.materials().size());
    result.drawableCount = int(scene.drawables.size());
    result.textureCount = int(plan.textures.textures().size());
    result.triangleCount = int(plan.triangles);
    result.materialRecordsStart = int(plan.materialRecordsStart);
    result.drawableRecordsStart = int(plan.drawableRecordsStart);
    result.textureRecordsStart = int(plan.textureRecordsStart);
    result.triangleLayout = plan.triangleLayout;
    result.origin = plan.origin;
    for (const DrawablePlan& entry : plan.drawables)
    {
        result.drawableMaterial.push_back(entry.materialIndex);
        result.drawableTexture.push_back(entry.textureIndex);
    }
    fillStats(scene, plan, bottom, table, sizes, sharedVertices.positions.size(), result.stats);
    result.stats.bvhBuildMilliseconds = buildTime.count();
    result.bvhTraversalDepth = std::max(0, table.topLevel().depth) + std::max(0, bottom.maxDepth);
    result.instanceTable = std::move(table);
    result.warnings = plan.warnings;
    packed = result;
    return true;
}

} // namespace osgrt
