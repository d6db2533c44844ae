#include "pack/ScenePlan.h"

#include "pack/SceneLayout.h"

#include <osg/BoundingBox>

#include <algorithm>
#include <climits>
#include <set>
#include <string>

namespace osgrt
{

namespace
{

/// Centre of the box around every vertex: it minimises the largest rebased coordinate.
osg::Vec3d sceneOrigin(const CollectedScene& scene)
{
    osg::BoundingBoxd box;
    for (const CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& position : drawable.positions)
            box.expandBy(position);
    return box.valid() ? box.center() : osg::Vec3d();
}

std::string drawableName(const CollectedDrawable& drawable, std::size_t index)
{
    return drawable.name.empty() ? "drawable #" + std::to_string(index)
                                 : "drawable '" + drawable.name + "'";
}

} // namespace

ScenePlan planScene(const CollectedScene& scene, TriangleLayout triangleLayout)
{
    ScenePlan plan;
    plan.triangleLayout = triangleLayout;
    plan.origin = sceneOrigin(scene);
    std::set<const osg::Texture*> warned;
    std::vector<bool> textured;
    for (std::size_t d = 0; d < scene.drawables.size(); ++d)
    {
        const CollectedDrawable& drawable = scene.drawables[d];
        DrawablePlan entry;
        entry.materialIndex = plan.materials.add(drawable);
        if (drawable.texture.valid())
        {
            std::string reason;
            entry.textureIndex = plan.textures.add(*drawable.texture, reason);
            if (entry.textureIndex < 0)
            {
                ++plan.texturesRejected;
                if (warned.insert(drawable.texture.get()).second)
                    plan.warnings.push_back(drawableName(drawable, d) +
                                            " is packed untextured, as is every other drawable "
                                            "using its texture: " +
                                            reason);
            }
        }
        textured.push_back(entry.textureIndex >= 0);
        plan.drawables.push_back(entry);
    }

    std::vector<int> drawableGeometry;
    plan.geometries = planGeometries(scene, textured, plan.origin, drawableGeometry);
    for (GeometryPlan& geometry : plan.geometries)
    {
        const std::size_t triangles = geometry.triangleCount;
        geometry.firstTriangle = int(std::min(plan.triangles, std::size_t(INT_MAX)));
        if (geometry.textured)
        {
            geometry.texCoordOffset = int(std::min(plan.texCoords, std::size_t(INT_MAX)));
            plan.texCoords += 3 * triangles;
            plan.texturedTriangles += unsigned(triangles);
        }
        if (geometry.colored)
        {
            geometry.colorOffset = int(std::min(plan.colors, std::size_t(INT_MAX)));
            plan.colors += 3 * triangles;
            plan.coloredTriangles += unsigned(triangles);
        }
        plan.triangles += triangles;
    }
    for (std::size_t d = 0; d < plan.drawables.size(); ++d)
    {
        DrawablePlan& entry = plan.drawables[d];
        entry.geometry = drawableGeometry[d];
        const GeometryPlan& geometry = plan.geometries[std::size_t(entry.geometry)];
        entry.firstTriangle = geometry.firstTriangle;
        entry.texCoordOffset = geometry.texCoordOffset;
        entry.colorOffset = geometry.colorOffset;
    }

    plan.materialRecordsStart = scene.lights.size() * layout::lightSlots;
    plan.drawableRecordsStart =
        plan.materialRecordsStart + plan.materials.materials().size() * layout::materialSlots;
    plan.textureRecordsStart =
        plan.drawableRecordsStart + scene.drawables.size() * layout::drawableSlots;
    plan.textureLevelRecordsStart =
        plan.textureRecordsStart + plan.textures.textures().size() * layout::textureSlots;
    plan.recordSlots = plan.textureLevelRecordsStart +
                       plan.textures.levelRecordCount() * layout::textureLevelSlots;
    return plan;
}

PackedBufferSizes sizePackedBuffers(const CollectedScene& scene, const ScenePlan& plan,
                                    std::size_t bottomLevelNodes, std::size_t topLevelNodes,
                                    std::size_t sharedVertices)
{
    PackedBufferSizes sizes;
    // Each buffer's data in texels, and its bytes unless they differ from texels times the
    // texel's size.
    const auto set = [&sizes](PackedBufferId id, std::size_t texels, std::string contents)
    {
        PackedBufferSize& size = sizes[index(id)];
        size.texels = texels;
        size.bytes = texels * packedBufferKind(id).bytesPerTexel;
        size.contents = std::move(contents);
    };
    const std::string triangles = std::to_string(plan.triangles) + " triangles";
    set(PackedBufferId::sceneRecords, plan.recordSlots,
        std::to_string(scene.lights.size()) + " lights, " +
            std::to_string(plan.materials.materials().size()) + " materials, " +
            std::to_string(scene.drawables.size()) + " drawables, " +
            std::to_string(plan.textures.textures().size()) + " textures");
    const std::size_t triangleSlots =
        plan.triangles * std::size_t(positionSlotsPerTriangle(plan.triangleLayout));
    switch (plan.triangleLayout)
    {
    case TriangleLayout::SharedVertices:
        set(PackedBufferId::trianglePositions,
            triangleSlots + sharedVertices * layout::sharedVertexSlotsPerVertex,
            "vertex indices of " + triangles + " and " + std::to_string(sharedVertices) +
                " shared vertices with normals");
        break;
    case TriangleLayout::BaldwinWeberRows:
        set(PackedBufferId::trianglePositions, triangleSlots, "Baldwin-Weber rows of " + triangles);
        break;
    case TriangleLayout::Vertices:
        set(PackedBufferId::trianglePositions, triangleSlots, "vertex positions of " + triangles);
        break;
    }
    if (hasNormalBuffer(plan.triangleLayout))
        set(PackedBufferId::triangleNormals, plan.triangles * layout::slotsPerTriangle,
            "vertex normals of " + triangles);
    else
        set(PackedBufferId::triangleNormals, 0, "no normals (the shared vertices hold them)");
    set(PackedBufferId::vertexTexCoords,
        (plan.texCoords + layout::texCoordsPerSlot - 1) / layout::texCoordsPerSlot,
        "texcoords of " + std::to_string(plan.texturedTriangles) + " textured triangles");
    // Two texcoords per slot: 8 bytes each (an odd count leaves half a slot unused).
    sizes[index(PackedBufferId::vertexTexCoords)].bytes =
        plan.texCoords * (layout::floatSlotBytes / layout::texCoordsPerSlot);
    set(PackedBufferId::vertexColors, plan.colors,
        "colours of " + std::to_string(plan.coloredTriangles) + " coloured triangles");
    set(PackedBufferId::textureTexels, plan.textures.texelCount(),
        "texels of " + std::to_string(plan.textures.images().size()) + " images, " +
            std::to_string(plan.textures.mipTexelCount()) + " of them in mipmap levels");
    set(PackedBufferId::bvhNodes, bottomLevelNodes * layout::bvhNodeSlots,
        std::to_string(bottomLevelNodes) + " bottom-level BVH nodes of " +
            std::to_string(plan.geometries.size()) + " geometries");
    set(PackedBufferId::instances,
        scene.drawables.size() * layout::instanceSlots + topLevelNodes * layout::bvhNodeSlots,
        std::to_string(scene.drawables.size()) + " instances and " + std::to_string(topLevelNodes) +
            " top-level BVH nodes");
    return sizes;
}

} // namespace osgrt
