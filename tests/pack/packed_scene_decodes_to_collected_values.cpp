// The mixed scene (several drawables, two lights, shared materials, textured and untextured
// drawables, vertex colours) packs into buffers whose bytes, read back by SceneLayoutDecoder
// from the layout documented in shaders/scene_layout.glsl, give the collected values: rebased
// positions within float rounding once the origin is added back, everything else exact.

#include "CollectTestSupport.h"
#include "PackTestScene.h"
#include "SceneLayoutDecoder.h"

#include <pack/ScenePacker.h>

#include <osg/BoundingBox>

#include <cmath>
#include <cstdint>
#include <set>
#include <tuple>
#include <utility>

namespace
{

using osgrt_test::SceneLayoutDecoder;

osg::Vec3 toFloat(const osg::Vec3d& v)
{
    return osg::Vec3(float(v.x()), float(v.y()), float(v.z()));
}

/// A packed float position is the float rounding of world - origin: half an ulp per component.
bool isRoundedRebase(const osg::Vec3& packed, const osg::Vec3d& world, const osg::Vec3d& origin)
{
    const osg::Vec3d local = world - origin;
    for (int i = 0; i < 3; ++i)
        if (std::fabs(packed[i] - local[i]) > std::ldexp(std::fabs(local[i]), -24)) return false;
    return true;
}

void checkLights(const osgrt::CollectedScene& scene, const SceneLayoutDecoder& decoder,
                 const osg::Vec3d& origin)
{
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
    {
        const osgrt::CollectedLight& expected = scene.lights[i];
        const osgrt_test::DecodedLight light = decoder.light(int(i));
        const osg::Vec3d xyz(expected.position.x(), expected.position.y(), expected.position.z());
        const bool rebased = !expected.isDirectional() && !expected.eyeRelative;
        CHECK_EQ(light.position.w(), float(expected.position.w()));
        CHECK_NEAR(osg::Vec3d(light.position.x(), light.position.y(), light.position.z()),
                   rebased ? xyz - origin : xyz, 1e-6);
        CHECK_NEAR(light.ambient, expected.ambient, 0.0);
        CHECK_NEAR(light.diffuse, expected.diffuse, 0.0);
        CHECK_NEAR(light.specular, expected.specular, 0.0);
        CHECK_NEAR(osg::Vec3d(light.spotDirection), expected.spotDirection, 1e-7);
        CHECK_EQ(light.spotExponent, expected.spotExponent);
        CHECK_EQ(light.constantAttenuation, expected.constantAttenuation);
        CHECK_EQ(light.linearAttenuation, expected.linearAttenuation);
        CHECK_EQ(light.quadraticAttenuation, expected.quadraticAttenuation);
        CHECK_EQ(light.spotCutoff, expected.spotCutoff);
        CHECK_EQ(light.flags, expected.eyeRelative ? 1 : 0);
        CHECK_EQ(light.lightNumber, int(expected.lightNum));
    }
}

void checkMaterial(const osgrt::CollectedDrawable& expected,
                   const osgrt_test::DecodedMaterial& material)
{
    CHECK_NEAR(material.ambient, expected.material.ambient, 0.0);
    CHECK_NEAR(material.diffuse, expected.material.diffuse, 0.0);
    CHECK_NEAR(material.specular, expected.material.specular, 0.0);
    CHECK_NEAR(material.emission, expected.material.emission, 0.0);
    CHECK_NEAR(material.texEnvColor, expected.texEnvColor, 0.0);
    CHECK_EQ(material.shininess, expected.material.shininess);
    const int colorMode =
        expected.material.colorMode == osg::Material::OFF ? 0 : int(expected.material.colorMode);
    CHECK_EQ(material.colorMode, colorMode);
    CHECK_EQ(material.texEnvMode, int(expected.texEnvMode));
}

void checkDrawablesAndVertices(const osgrt::CollectedScene& scene, const osgrt::PackedScene& packed,
                               const SceneLayoutDecoder& decoder, const osg::Vec3d& origin)
{
    int firstTriangle = 0, texCoords = 0, colors = 0;
    for (std::size_t d = 0; d < scene.drawables.size(); ++d)
    {
        const osgrt::CollectedDrawable& expected = scene.drawables[d];
        const osgrt_test::DecodedDrawable drawable = decoder.drawable(int(d));
        const int triangles = int(expected.triangleCount());
        CHECK_EQ(drawable.firstTriangle, firstTriangle);
        CHECK_EQ(drawable.triangleCount, triangles);
        checkMaterial(expected, decoder.material(drawable.materialIndex));
        CHECK_EQ(drawable.textureIndex >= 0, expected.texture.valid());
        CHECK_EQ(drawable.texCoordOffset, expected.texture.valid() ? texCoords : -1);
        CHECK_EQ(drawable.colorOffset, expected.colors.empty() ? -1 : colors);
        const int flags = (expected.lightingEnabled ? 1 : 0) | (expected.twoSidedLighting ? 2 : 0) |
                          (expected.normalsGenerated ? 4 : 0) | (expected.texGen.valid() ? 8 : 0);
        CHECK_EQ(drawable.flags, flags);
        CHECK_EQ(drawable.reflectionCoefficient, expected.reflectionCoefficient);
        CHECK(isRoundedRebase(drawable.boundCentre, expected.worldBound.center(), origin));
        CHECK_EQ(drawable.boundRadius, float(expected.worldBound.radius()));
        CHECK_NEAR(drawable.lightModelAmbient, expected.lightModelAmbient, 0.0);

        for (int t = 0; t < triangles; ++t)
            for (int v = 0; v < 3; ++v)
            {
                // Within a drawable's range the triangles are in BVH leaf order; the packer
                // says which collected triangle each stored one is.
                const int triangle = firstTriangle + t;
                const std::size_t k =
                    std::size_t(3 * packed.triangleSource[std::size_t(triangle)] + v);
                const osg::Vec3d world = expected.positions[k];
                CHECK(isRoundedRebase(decoder.position(triangle, v), world, origin));
                if (packed.triangleLayout == osgrt::TriangleLayout::SharedVertices)
                {
                    CHECK_EQ(decoder.sharedSourceTriangle(triangle),
                             packed.triangleSource[std::size_t(triangle)]);
                    // 16-bit octahedral codes: within 2e-4 of the float normal (0.01
                    // degrees), far below a visible shading difference.
                    CHECK_NEAR(decoder.normal(triangle, v),
                               osg::Vec4(toFloat(expected.normals[k]), 0), 2e-4);
                }
                else
                {
                    CHECK_EQ(decoder.positionW(triangle, v),
                             v == 0 ? int(d)
                                    : (v == 1 ? packed.triangleSource[std::size_t(triangle)] : 0));
                    CHECK_NEAR(decoder.normal(triangle, v),
                               osg::Vec4(toFloat(expected.normals[k]), 0), 0.0);
                }
                if (expected.texture.valid())
                    CHECK_NEAR(decoder.texCoord(drawable, triangle, v), expected.texCoords[k], 0.0);
                if (!expected.colors.empty())
                    CHECK_NEAR(decoder.color(drawable, triangle, v), expected.colors[k], 0.0);
            }
        firstTriangle += triangles;
        if (expected.texture.valid()) texCoords += 3 * triangles;
        if (!expected.colors.empty()) colors += 3 * triangles;
    }
}

void checkTexture(const SceneLayoutDecoder& decoder, int index, GLenum format, int seed, int width,
                  int height, int wrap, int filter)
{
    const osgrt_test::DecodedTexture texture = decoder.texture(index);
    CHECK_EQ(texture.width, width);
    CHECK_EQ(texture.height, height);
    CHECK_EQ(texture.wrapS, wrap);
    CHECK_EQ(texture.wrapT, wrap);
    CHECK_EQ(texture.filter, filter);
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
            CHECK(decoder.texel(texture, s, t) == osgrt_test::expectedTexel(format, seed, s, t));
}

/// In the shared-vertex layout every triangle names vertex records after the triangles' slots,
/// and no two records are the same vertex (the packer shares each once).
void checkSharedVertexSlots(const osgrt::PackedScene& packed, const SceneLayoutDecoder& decoder)
{
    const int slots = int(packed.buffer(osgrt::PackedBufferId::trianglePositions).slotCount);
    std::set<std::pair<std::tuple<float, float, float>, std::uint32_t>> distinct;
    for (int slot = packed.triangleCount; slot < slots; ++slot)
    {
        const float* f =
            reinterpret_cast<const float*>(
                packed.buffer(osgrt::PackedBufferId::trianglePositions).image->data()) +
            4 * slot;
        distinct.insert({{f[0], f[1], f[2]}, decoder.sharedNormalCode(slot)});
    }
    CHECK_EQ(int(distinct.size()), slots - packed.triangleCount);
    // (The mixed scene's drawables share no corner: each vertex is named once.)
    CHECK(slots - packed.triangleCount <= 3 * packed.triangleCount);
    for (int t = 0; t < packed.triangleCount; ++t)
        for (int v = 0; v < 3; ++v)
        {
            CHECK(decoder.sharedVertexSlot(t, v) >= packed.triangleCount);
            CHECK(decoder.sharedVertexSlot(t, v) < slots);
        }
}

void checkLayout(const osgrt::CollectedScene& scene, osgrt::TriangleLayout layout)
{
    osgrt::PackedScene packed;
    std::string error;
    if (!osgrt::packScene(scene, 1 << 20, packed, error, layout))
    {
        FAIL("packScene failed: " + error);
        return;
    }
    CHECK(packed.triangleLayout == layout);

    CHECK_EQ(packed.lightCount, 2);
    CHECK_EQ(packed.drawableCount, 6);
    CHECK_EQ(packed.triangleCount, 14);
    CHECK_EQ(packed.materialCount, 4);
    CHECK_EQ(packed.textureCount, 2);
    // Records follow each other: 2 lights of 7 slots, 4 materials of 6, 6 drawables of 4.
    CHECK_EQ(packed.materialRecordsStart, 14);
    CHECK_EQ(packed.drawableRecordsStart, 38);
    CHECK_EQ(packed.textureRecordsStart, 62);
    // Then 2 textures of 4 slots and one level record for each one's image (GL_LINEAR: level 0).
    CHECK_EQ(packed.buffer(osgrt::PackedBufferId::sceneRecords).slotCount, 62u + 2 * 4 + 2);

    osg::BoundingBoxd box;
    for (const osgrt::CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& p : drawable.positions)
            box.expandBy(p);
    CHECK_NEAR(packed.origin, box.center(), 0.0);

    const SceneLayoutDecoder decoder(packed);
    checkLights(scene, decoder, packed.origin);
    checkDrawablesAndVertices(scene, packed, decoder, packed.origin);

    // "crate" and "crate2" share texture 0; "decal" has texture 1, its texels after crate's 12.
    CHECK_EQ(decoder.drawable(2).textureIndex, 0);
    CHECK_EQ(decoder.drawable(5).textureIndex, 0);
    CHECK_EQ(decoder.drawable(4).textureIndex, 1);
    checkTexture(decoder, 0, GL_RGB, 1, 4, 3, GL_REPEAT, GL_LINEAR);
    checkTexture(decoder, 1, GL_LUMINANCE_ALPHA, 2, 2, 2, GL_MIRRORED_REPEAT, GL_NEAREST);
    CHECK_EQ(decoder.texture(0).texelOffset, 0);
    CHECK_EQ(decoder.texture(1).texelOffset, 12);
    if (layout == osgrt::TriangleLayout::SharedVertices) checkSharedVertexSlots(packed, decoder);
}

} // namespace

int main()
{
    const osgrt::CollectedScene scene = osgrt_test::makeMixedScene();
    checkLayout(scene, osgrt::TriangleLayout::SharedVertices);
    checkLayout(scene, osgrt::TriangleLayout::Vertices);
    return osgrt_test::finishChecks("packed_scene_decodes_to_collected_values");
}
