#include "pack/LayoutWriters.h"

#include "pack/BaldwinWeberTransform.h"
#include "pack/FloatSlots.h"
#include "pack/ImageToRGBA8.h"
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

/// The Baldwin-Weber layout of one drawable's triangles: rows 0..2 of each triangle's transform
/// in its first three slots, the drawable index in the fourth. The rows act on rebased
/// coordinates; the vertices are rebased in double before the transform is computed, so the
/// rows are rounded to float once.
void writeBaldwinWeberRows(const CollectedDrawable& drawable, std::int32_t drawableIndex,
                           const osg::Vec3d& origin, FloatSlotWriter& out)
{
    const std::size_t slots = layout::baldwinWeberSlotsPerTriangle;
    for (std::size_t t = 0; 3 * t + 2 < drawable.positions.size(); ++t)
    {
        const BaldwinWeberRows rows = baldwinWeberRows(drawable.positions[3 * t] - origin,
                                                       drawable.positions[3 * t + 1] - origin,
                                                       drawable.positions[3 * t + 2] - origin);
        for (std::size_t row = 0; row < 3; ++row)
            out.set(slots * t + row, rows.row[row]);
        out.setInts(slots * t + 3, drawableIndex, 0, 0, 0);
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
                    std::int32_t(drawable.triangleCount()), entry.materialIndex,
                    entry.textureIndex);
        out.set(layout::drawable::attributes, intBitsToFloat(entry.texCoordOffset),
                intBitsToFloat(entry.colorOffset), intBitsToFloat(drawableFlags(drawable)),
                drawable.reflectionCoefficient);
        const osg::Vec3f centre = rebase(drawable.worldBound.center(), plan.origin);
        out.set(layout::drawable::bound, centre.x(), centre.y(), centre.z(),
                float(drawable.worldBound.radius()));
        out.set(layout::drawable::lightModelAmbient, drawable.lightModelAmbient);
    }
}

void writeTextureDirectory(const TextureTable& table, float* records)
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
    }
}

void writeVertices(const CollectedScene& scene, const ScenePlan& plan, PackedScene& packed)
{
    float* positions = floats(packed.trianglePositions);
    float* normals = floats(packed.triangleNormals);
    float* texCoords = floats(packed.vertexTexCoords);
    float* colors = floats(packed.vertexColors);
    for (std::size_t d = 0; d < scene.drawables.size(); ++d)
    {
        const CollectedDrawable& drawable = scene.drawables[d];
        const DrawablePlan& entry = plan.drawables[d];
        const bool rows = plan.triangleLayout == TriangleLayout::BaldwinWeberRows;
        const float drawableIndex = intBitsToFloat(std::int32_t(d));
        FloatSlotWriter positionOut(positions +
                                    4 * std::size_t(positionSlotsPerTriangle(plan.triangleLayout)) *
                                        std::size_t(entry.firstTriangle));
        FloatSlotWriter normalOut(normals +
                                  4 * layout::slotsPerTriangle * std::size_t(entry.firstTriangle));
        if (rows) writeBaldwinWeberRows(drawable, std::int32_t(d), plan.origin, positionOut);
        for (std::size_t v = 0; v < drawable.positions.size(); ++v)
        {
            if (!rows)
            {
                const osg::Vec3f p = rebase(drawable.positions[v], plan.origin);
                positionOut.set(v, p.x(), p.y(), p.z(), v % 3 == 0 ? drawableIndex : 0.f);
            }
            // Collect always gives one normal per vertex; a zero normal is the safe stand-in.
            const osg::Vec3d n = v < drawable.normals.size() ? drawable.normals[v] : osg::Vec3d();
            normalOut.set(v, float(n.x()), float(n.y()), float(n.z()), 0.f);
        }
        if (entry.texCoordOffset >= 0)
        {
            // Texcoord j fills floats 2j and 2j+1: two per slot, as the layout says.
            float* out = texCoords + 2 * std::size_t(entry.texCoordOffset);
            for (std::size_t v = 0; v < drawable.positions.size(); ++v)
            {
                // Collect gives every textured drawable one texcoord per vertex; GL's current
                // texcoord (0,0) stands in should one ever be missing.
                const osg::Vec2 uv =
                    v < drawable.texCoords.size() ? drawable.texCoords[v] : osg::Vec2(0.f, 0.f);
                out[2 * v] = uv.x();
                out[2 * v + 1] = uv.y();
            }
        }
        if (entry.colorOffset >= 0)
        {
            FloatSlotWriter colorOut(colors + 4 * std::size_t(entry.colorOffset));
            for (std::size_t v = 0; v < std::min(drawable.colors.size(), drawable.positions.size());
                 ++v)
                colorOut.set(v, drawable.colors[v]);
        }
    }
}

void writeTexels(const TextureTable& table, PackedBuffer& texels)
{
    for (const PackedTextureImage& image : table.images())
        convertImageToRGBA8(*image.image, texels.image->data() + 4 * image.texelOffset);
}

} // namespace osgrt
