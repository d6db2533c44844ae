#include "pack/LayoutWriters.h"

#include "pack/BaldwinWeberTransform.h"
#include "pack/FloatSlots.h"
#include "pack/ImageToRGBA8.h"
#include "pack/MipLevels.h"
#include "pack/SceneLayout.h"

#include <algorithm>
#include <cstdint>

namespace osgrt
{

namespace
{

float* floats(PackedBuffer& buffer)
{
    return reinterpret_cast<float*>(buffer.image->data());
}

std::int32_t drawableFlags(const CollectedDrawable& drawable)
{
    return (drawable.lightingEnabled ? layout::drawable::flagLighting : 0) |
           (drawable.twoSidedLighting ? layout::drawable::flagTwoSided : 0) |
           (drawable.normalsGenerated ? layout::drawable::flagNormalsGenerated : 0) |
           (drawable.texGen.valid() ? layout::drawable::flagTexGen : 0);
}

/// The Baldwin-Weber layout of one stored triangle: rows 0..2 of its transform in the first
/// three slots from `slot`, the owning drawable's index and the triangle's collected index in the
/// fourth. The rows are computed
/// from the stored triangle (BottomLevel.h: in the geometry's stored frame, the frame in which
/// the BVH traversal hands rays to intersectTriangle), widened to double, so they describe
/// exactly the triangle the node boxes enclose and are rounded to float once.
void writeBaldwinWeberRows(const std::vector<osg::Vec3f>& storedPositions, std::size_t triangle,
                           std::int32_t drawableIndex, std::size_t slot, FloatSlotWriter& out)
{
    const BaldwinWeberRows rows = baldwinWeberRows(osg::Vec3d(storedPositions[3 * triangle]),
                                                   osg::Vec3d(storedPositions[3 * triangle + 1]),
                                                   osg::Vec3d(storedPositions[3 * triangle + 2]));
    for (std::size_t row = 0; row < 3; ++row)
        out.set(slot + row, rows.row[row]);
    out.setInts(slot + 3, drawableIndex, std::int32_t(triangle), 0, 0);
}

/// The shared-vertex layout's vertex records, from slot `firstSlot` (after the triangles').
void writeSharedVertexRecords(const SharedVertexTable& shared, std::size_t firstSlot,
                              float* positions)
{
    FloatSlotWriter out(positions + 4 * firstSlot);
    for (std::size_t k = 0; k < shared.positions.size(); ++k)
    {
        const osg::Vec3f& p = shared.positions[k];
        out.set(k * layout::sharedVertexSlotsPerVertex, p.x(), p.y(), p.z(),
                intBitsToFloat(std::int32_t(shared.normals[k])));
    }
}

} // namespace

void writeLights(const CollectedScene& scene, const osg::Vec3d& origin, float* records)
{
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
    {
        const CollectedLight& light = scene.lights[i];
        FloatSlotWriter out(records + 4 * layout::lightSlots * i);
        const osg::Vec3d xyz(light.position.x(), light.position.y(), light.position.z());
        if (light.isDirectional())
            out.set(layout::light::position, float(xyz.x()), float(xyz.y()), float(xyz.z()), 0.f);
        else
        {
            // Eye-relative lights live in eye coordinates, which rebasing does not touch.
            const osg::Vec3f p = light.eyeRelative ? osg::Vec3f(xyz) : rebase(xyz, origin);
            out.set(layout::light::position, p.x(), p.y(), p.z(), 1.f);
        }
        out.set(layout::light::ambient, light.ambient);
        out.set(layout::light::diffuse, light.diffuse);
        out.set(layout::light::specular, light.specular);
        out.set(layout::light::spotDirectionExponent, float(light.spotDirection.x()),
                float(light.spotDirection.y()), float(light.spotDirection.z()), light.spotExponent);
        out.set(layout::light::attenuationCutoff, light.constantAttenuation,
                light.linearAttenuation, light.quadraticAttenuation, light.spotCutoff);
        out.setInts(layout::light::flagsNumber,
                    light.eyeRelative ? layout::light::flagEyeRelative : 0,
                    std::int32_t(light.lightNum), 0, 0);
    }
}

void writeMaterials(const MaterialTable& table, float* records)
{
    for (std::size_t i = 0; i < table.materials().size(); ++i)
    {
        const PackedMaterial& material = table.materials()[i];
        FloatSlotWriter out(records + 4 * layout::materialSlots * i);
        out.set(layout::material::ambient, material.values.ambient);
        out.set(layout::material::diffuse, material.values.diffuse);
        out.set(layout::material::specular, material.values.specular);
        out.set(layout::material::emission, material.values.emission);
        out.set(layout::material::texEnvColor, material.texEnvColor);
        const std::int32_t colorMode = material.values.colorMode == osg::Material::OFF
                                           ? 0
                                           : std::int32_t(material.values.colorMode);
        out.set(layout::material::shininessModes, material.values.shininess,
                intBitsToFloat(colorMode), intBitsToFloat(std::int32_t(material.texEnvMode)), 0.f);
    }
}

void writeDrawables(const CollectedScene& scene, const ScenePlan& plan, float* records)
{
    for (std::size_t i = 0; i < scene.drawables.size(); ++i)
    {
        const CollectedDrawable& drawable = scene.drawables[i];
        const DrawablePlan& entry = plan.drawables[i];
        FloatSlotWriter out(records + 4 * layout::drawableSlots * i);
        out.setInts(layout::drawable::ranges, entry.firstTriangle,
                    std::int32_t(plan.geometries[std::size_t(entry.geometry)].triangleCount),
                    entry.materialIndex, entry.textureIndex);
        out.set(layout::drawable::attributes, intBitsToFloat(entry.texCoordOffset),
                intBitsToFloat(entry.colorOffset), intBitsToFloat(drawableFlags(drawable)),
                drawable.reflectionCoefficient);
        const osg::Vec3f centre = rebase(drawable.worldBound.center(), plan.origin);
        out.set(layout::drawable::bound, centre.x(), centre.y(), centre.z(),
                float(drawable.worldBound.radius()));
        out.set(layout::drawable::lightModelAmbient, drawable.lightModelAmbient);
    }
}

void writeTextureDirectory(const TextureTable& table, std::size_t levelRecordsStart, float* records)
{
    for (std::size_t i = 0; i < table.textures().size(); ++i)
    {
        const PackedTexture& texture = table.textures()[i];
        const PackedTextureImage& image = table.images()[texture.imageIndex];
        FloatSlotWriter out(records + 4 * layout::textureSlots * i);
        out.setInts(layout::texture::extent, std::int32_t(image.texelOffset), texture.width,
                    texture.height, std::int32_t(texture.filter));
        out.setInts(layout::texture::wrap, std::int32_t(texture.wrapS), std::int32_t(texture.wrapT),
                    0, 0);
        out.set(layout::texture::borderColor, texture.borderColor);
        out.setInts(layout::texture::levels, std::int32_t(texture.minFilter), texture.levelCount,
                    std::int32_t(levelRecordsStart + image.firstLevelRecord), 0);
    }
    // The level records follow the texture records (ScenePlan places them there).
    float* levelRecords = records + 4 * layout::textureSlots * table.textures().size();
    for (const PackedTextureImage& image : table.images())
        for (std::size_t level = 0; level < image.levels.size(); ++level)
        {
            const PackedTextureLevel& extent = image.levels[level];
            FloatSlotWriter out(levelRecords +
                                4 * layout::textureLevelSlots * (image.firstLevelRecord + level));
            out.setInts(layout::textureLevel::extent, std::int32_t(extent.texelOffset),
                        extent.width, extent.height, 0);
        }
}

void writeVertices(const CollectedScene& scene, const ScenePlan& plan, const BottomLevel& bottom,
                   const SharedVertexTable& shared, PackedScene& packed)
{
    float* positions = floats(packed.buffer(PackedBufferId::trianglePositions));
    float* normals = floats(packed.buffer(PackedBufferId::triangleNormals));
    float* texCoords = floats(packed.buffer(PackedBufferId::vertexTexCoords));
    float* colors = floats(packed.buffer(PackedBufferId::vertexColors));
    packed.triangleSource.assign(plan.triangles, 0);
    const bool rows = plan.triangleLayout == TriangleLayout::BaldwinWeberRows;
    const bool sharedVertices = plan.triangleLayout == TriangleLayout::SharedVertices;
    if (sharedVertices) writeSharedVertexRecords(shared, plan.triangles, positions);
    for (std::size_t g = 0; g < plan.geometries.size(); ++g)
    {
        const GeometryPlan& geometry = plan.geometries[g];
        const GeometryTriangles& stored = bottom.geometries[g];
        const CollectedDrawable& drawable = scene.drawables[geometry.representative];
        const std::int32_t ownerIndex = std::int32_t(geometry.representative);
        const float owner = intBitsToFloat(ownerIndex);
        const std::size_t first = std::size_t(geometry.firstTriangle);
        const std::size_t positionSlots = positionSlotsPerTriangle(plan.triangleLayout);
        FloatSlotWriter positionOut(positions + 4 * positionSlots * first);
        // The shared-vertex layout writes no normals here (its buffer is one padding slot).
        FloatSlotWriter normalOut(sharedVertices ? normals
                                                 : normals + 4 * layout::slotsPerTriangle * first);
        for (std::size_t t = 0; t < geometry.triangleCount; ++t)
        {
            const std::size_t source = std::size_t(stored.bvh.order[t]);
            packed.triangleSource[first + t] = int(source);
            if (rows)
                writeBaldwinWeberRows(stored.positions, source, ownerIndex, positionSlots * t,
                                      positionOut);
            if (sharedVertices)
            {
                // Vertex slots are absolute: the vertex records follow the triangles' slots.
                const std::uint32_t* corners = &shared.corners[3 * (first + t)];
                const auto slotOf = [&plan](std::uint32_t vertex)
                { return std::int32_t(plan.triangles + vertex); };
                positionOut.setInts(t, slotOf(corners[0]), slotOf(corners[1]), slotOf(corners[2]),
                                    std::int32_t(source));
            }
            for (std::size_t v = 0; v < 3; ++v)
            {
                const std::size_t in = 3 * source + v;
                const std::size_t out = 3 * t + v;
                if (!rows && !sharedVertices)
                {
                    const osg::Vec3f& p = stored.positions[in];
                    // w: the owner on vertex 0, the collected triangle index on vertex 1.
                    const float w =
                        v == 0 ? owner : (v == 1 ? intBitsToFloat(std::int32_t(source)) : 0.f);
                    positionOut.set(out, p.x(), p.y(), p.z(), w);
                }
                if (!sharedVertices)
                {
                    const osg::Vec3f& n = stored.normals[in];
                    normalOut.set(out, n.x(), n.y(), n.z(), 0.f);
                }
                if (geometry.texCoordOffset >= 0)
                {
                    // Texcoord j fills floats 2j and 2j+1: two per slot, as the layout says.
                    // Collect gives every textured drawable one texcoord per vertex; GL's
                    // current texcoord (0,0) stands in should one ever be missing.
                    const osg::Vec2 uv = in < drawable.texCoords.size() ? drawable.texCoords[in]
                                                                        : osg::Vec2(0.f, 0.f);
                    float* pair = texCoords + 2 * (std::size_t(geometry.texCoordOffset) + out);
                    pair[0] = uv.x();
                    pair[1] = uv.y();
                }
                if (geometry.colorOffset >= 0 && in < drawable.colors.size())
                    FloatSlotWriter(colors + 4 * std::size_t(geometry.colorOffset))
                        .set(out, drawable.colors[in]);
            }
        }
    }
}

void writeBottomLevel(const ScenePlan& plan, const BottomLevel& bottom, PackedBuffer& nodes)
{
    FloatSlotWriter out(floats(nodes));
    std::size_t slot = 0;
    for (std::size_t g = 0; g < plan.geometries.size(); ++g)
    {
        const Bvh& bvh = bottom.geometries[g].bvh;
        const std::int32_t firstNode = std::int32_t(slot / layout::bvhNodeSlots);
        for (const BvhNode& node : bvh.nodes)
        {
            const std::int32_t first = node.count > 0
                                           ? plan.geometries[g].firstTriangle + node.first
                                           : firstNode + node.first;
            out.set(slot++, node.box.xMin(), node.box.yMin(), node.box.zMin(),
                    intBitsToFloat(first));
            out.set(slot++, node.box.xMax(), node.box.yMax(), node.box.zMax(),
                    intBitsToFloat(node.count));
        }
    }
}

namespace
{

/// Rows of the column-vector 3x4 matrix that OSG's row-vector matrix `m` is the transpose of.
void setMatrixRows(FloatSlotWriter& out, std::size_t slot, const osg::Matrixd& m)
{
    for (int row = 0; row < 3; ++row)
        out.set(slot + std::size_t(row), float(m(0, row)), float(m(1, row)), float(m(2, row)),
                float(m(3, row)));
}

} // namespace

void writeInstances(const InstanceTable& table, int topLevelNodesStart, PackedBuffer& instances)
{
    FloatSlotWriter out(floats(instances));
    for (std::size_t d = 0; d < table.instances().size(); ++d)
    {
        const InstanceTable::Instance& instance = table.instances()[d];
        const std::size_t base = d * layout::instanceSlots;
        setMatrixRows(out, base + layout::instance::toWorld, instance.storedToWorld);
        setMatrixRows(out, base + layout::instance::toStored, instance.worldToStored);
        const osg::Vec3d& centre = instance.worldSphere.center();
        out.set(base + layout::instance::sphere, float(centre.x()), float(centre.y()),
                float(centre.z()), float(instance.worldSphere.radius()));
        out.setInts(base + layout::instance::links,
                    table.geometries()[std::size_t(instance.geometry)].rootNode, instance.geometry,
                    0, 0);
    }
    std::size_t slot = std::size_t(topLevelNodesStart);
    const Bvh& top = table.topLevel();
    for (const BvhNode& node : top.nodes)
    {
        // Leaves hold one instance: its drawable index replaces the position in the order.
        const std::int32_t first =
            node.count > 0
                ? table.topLevelDrawables()[std::size_t(top.order[std::size_t(node.first)])]
                : node.first;
        out.set(slot++, node.box.xMin(), node.box.yMin(), node.box.zMin(), intBitsToFloat(first));
        out.set(slot++, node.box.xMax(), node.box.yMax(), node.box.zMax(),
                intBitsToFloat(node.count));
    }
}

void writeTexels(const TextureTable& table, PackedBuffer& texels)
{
    unsigned char* data = texels.image->data();
    for (const PackedTextureImage& image : table.images())
    {
        convertImageToRGBA8(*image.image, data + 4 * image.texelOffset);
        for (std::size_t level = 1; level < image.levels.size(); ++level)
        {
            const PackedTextureLevel& above = image.levels[level - 1];
            boxFilterMipLevel(data + 4 * above.texelOffset, above.width, above.height,
                              data + 4 * image.levels[level].texelOffset);
        }
    }
}

} // namespace osgrt
