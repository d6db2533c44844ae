#include "SceneLayoutDecoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace osgrt_test
{

namespace
{

const float* slotOf(const osgrt::PackedBuffer& buffer, int slot)
{
    return reinterpret_cast<const float*>(buffer.image->data()) + 4 * slot;
}

osg::Vec4 vec4Of(const float* f)
{
    return osg::Vec4(f[0], f[1], f[2], f[3]);
}

} // namespace

std::int32_t SceneLayoutDecoder::bits(float value)
{
    std::int32_t result;
    std::memcpy(&result, &value, sizeof(result));
    return result;
}

const float* SceneLayoutDecoder::recordSlot(int slot) const
{
    return slotOf(_packed.buffer(osgrt::PackedBufferId::sceneRecords), slot);
}

osg::Vec4 SceneLayoutDecoder::recordVec4(int slot) const
{
    return vec4Of(recordSlot(slot));
}

// Light: 7 slots from slot 0.
DecodedLight SceneLayoutDecoder::light(int index) const
{
    const int base = 7 * index;
    DecodedLight light;
    light.position = recordVec4(base + 0);
    light.ambient = recordVec4(base + 1);
    light.diffuse = recordVec4(base + 2);
    light.specular = recordVec4(base + 3);
    const float* spot = recordSlot(base + 4);
    light.spotDirection.set(spot[0], spot[1], spot[2]);
    light.spotExponent = spot[3];
    const float* attenuation = recordSlot(base + 5);
    light.constantAttenuation = attenuation[0];
    light.linearAttenuation = attenuation[1];
    light.quadraticAttenuation = attenuation[2];
    light.spotCutoff = attenuation[3];
    const float* flags = recordSlot(base + 6);
    light.flags = bits(flags[0]);
    light.lightNumber = bits(flags[1]);
    return light;
}

// Material: 6 slots from osgrt_materialRecordsStart.
DecodedMaterial SceneLayoutDecoder::material(int index) const
{
    const int base = _packed.materialRecordsStart + 6 * index;
    DecodedMaterial material;
    material.ambient = recordVec4(base + 0);
    material.diffuse = recordVec4(base + 1);
    material.specular = recordVec4(base + 2);
    material.emission = recordVec4(base + 3);
    material.texEnvColor = recordVec4(base + 4);
    const float* last = recordSlot(base + 5);
    material.shininess = last[0];
    material.colorMode = bits(last[1]);
    material.texEnvMode = bits(last[2]);
    return material;
}

// Drawable: 4 slots from osgrt_drawableRecordsStart.
DecodedDrawable SceneLayoutDecoder::drawable(int index) const
{
    const int base = _packed.drawableRecordsStart + 4 * index;
    DecodedDrawable drawable;
    const float* ranges = recordSlot(base + 0);
    drawable.firstTriangle = bits(ranges[0]);
    drawable.triangleCount = bits(ranges[1]);
    drawable.materialIndex = bits(ranges[2]);
    drawable.textureIndex = bits(ranges[3]);
    const float* attributes = recordSlot(base + 1);
    drawable.texCoordOffset = bits(attributes[0]);
    drawable.colorOffset = bits(attributes[1]);
    drawable.flags = bits(attributes[2]);
    drawable.reflectionCoefficient = attributes[3];
    const float* bound = recordSlot(base + 2);
    drawable.boundCentre.set(bound[0], bound[1], bound[2]);
    drawable.boundRadius = bound[3];
    drawable.lightModelAmbient = recordVec4(base + 3);
    return drawable;
}

// Texture: 4 slots from osgrt_textureRecordsStart.
DecodedTexture SceneLayoutDecoder::texture(int index) const
{
    const int base = _packed.textureRecordsStart + 4 * index;
    DecodedTexture texture;
    const float* extent = recordSlot(base + 0);
    texture.texelOffset = bits(extent[0]);
    texture.width = bits(extent[1]);
    texture.height = bits(extent[2]);
    texture.filter = bits(extent[3]);
    const float* wrap = recordSlot(base + 1);
    texture.wrapS = bits(wrap[0]);
    texture.wrapT = bits(wrap[1]);
    texture.borderColor = recordVec4(base + 2);
    const float* levels = recordSlot(base + 3);
    texture.minFilter = bits(levels[0]);
    texture.levelCount = bits(levels[1]);
    texture.firstLevel = bits(levels[2]);
    return texture;
}

// Texture level: 1 slot from the texture's firstLevel (an absolute record slot).
DecodedTexture SceneLayoutDecoder::textureLevel(const DecodedTexture& texture, int level) const
{
    DecodedTexture result = texture;
    const float* extent = recordSlot(texture.firstLevel + level);
    result.texelOffset = bits(extent[0]);
    result.width = bits(extent[1]);
    result.height = bits(extent[2]);
    return result;
}

// Positions and normals: slot 3 t + v; in the shared-vertex layout (triangleLayout 2) slot t
// names the three vertex slots, each xyz = position, w = octahedral normal.
osg::Vec3 SceneLayoutDecoder::position(int triangle, int vertex) const
{
    const int slot = _packed.triangleLayout == osgrt::TriangleLayout::SharedVertices
                         ? sharedVertexSlot(triangle, vertex)
                         : 3 * triangle + vertex;
    const float* f = slotOf(_packed.buffer(osgrt::PackedBufferId::trianglePositions), slot);
    return osg::Vec3(f[0], f[1], f[2]);
}

std::int32_t SceneLayoutDecoder::sharedVertexSlot(int triangle, int vertex) const
{
    return bits(slotOf(_packed.buffer(osgrt::PackedBufferId::trianglePositions), triangle)[vertex]);
}

std::int32_t SceneLayoutDecoder::sharedSourceTriangle(int triangle) const
{
    return bits(slotOf(_packed.buffer(osgrt::PackedBufferId::trianglePositions), triangle)[3]);
}

std::uint32_t SceneLayoutDecoder::sharedNormalCode(int slot) const
{
    return std::uint32_t(
        bits(slotOf(_packed.buffer(osgrt::PackedBufferId::trianglePositions), slot)[3]));
}

// x in the low, y in the high 16 bits, signed, scale 32767; both -32768: the zero normal.
osg::Vec3 SceneLayoutDecoder::decodeOctahedral(std::uint32_t code)
{
    if (code == 0x80008000u) return osg::Vec3(0.f, 0.f, 0.f);
    const float ex = std::max(-1.f, float(std::int16_t(std::uint16_t(code & 0xffffu))) / 32767.f);
    const float ey = std::max(-1.f, float(std::int16_t(std::uint16_t(code >> 16))) / 32767.f);
    osg::Vec3 n(ex, ey, 1.f - std::fabs(ex) - std::fabs(ey));
    if (n.z() < 0.f)
    {
        n.x() = (1.f - std::fabs(ey)) * (ex >= 0.f ? 1.f : -1.f);
        n.y() = (1.f - std::fabs(ex)) * (ey >= 0.f ? 1.f : -1.f);
    }
    n.normalize();
    return n;
}

std::int32_t SceneLayoutDecoder::positionW(int triangle, int vertex) const
{
    return bits(
        slotOf(_packed.buffer(osgrt::PackedBufferId::trianglePositions), 3 * triangle + vertex)[3]);
}

// Baldwin-Weber layout: slots 4 t .. 4 t + 2 the rows, 4 t + 3 = (int drawable, int source, 0, 0).
DecodedBaldwinWeberTriangle SceneLayoutDecoder::baldwinWeberTriangle(int triangle) const
{
    DecodedBaldwinWeberTriangle decoded;
    for (int row = 0; row < 3; ++row)
        decoded.row[row] = vec4Of(
            slotOf(_packed.buffer(osgrt::PackedBufferId::trianglePositions), 4 * triangle + row));
    const float* last =
        slotOf(_packed.buffer(osgrt::PackedBufferId::trianglePositions), 4 * triangle + 3);
    decoded.drawableIndex = bits(last[0]);
    decoded.sourceTriangle = bits(last[1]);
    decoded.padding.set(last[2], last[3]);
    return decoded;
}

osg::Vec4 SceneLayoutDecoder::normal(int triangle, int vertex) const
{
    if (_packed.triangleLayout == osgrt::TriangleLayout::SharedVertices)
        return osg::Vec4(decodeOctahedral(sharedNormalCode(sharedVertexSlot(triangle, vertex))),
                         0.f);
    return vec4Of(
        slotOf(_packed.buffer(osgrt::PackedBufferId::triangleNormals), 3 * triangle + vertex));
}

// Texcoord j = texCoordOffset + 3 (t - firstTriangle) + v: slot j / 2, .xy or .zw.
osg::Vec2 SceneLayoutDecoder::texCoord(const DecodedDrawable& drawable, int triangle,
                                       int vertex) const
{
    const int j = drawable.texCoordOffset + 3 * (triangle - drawable.firstTriangle) + vertex;
    const float* pair = slotOf(_packed.buffer(osgrt::PackedBufferId::vertexTexCoords), j / 2);
    return j % 2 == 0 ? osg::Vec2(pair[0], pair[1]) : osg::Vec2(pair[2], pair[3]);
}

osg::Vec4 SceneLayoutDecoder::color(const DecodedDrawable& drawable, int triangle, int vertex) const
{
    return vec4Of(slotOf(_packed.buffer(osgrt::PackedBufferId::vertexColors),
                         drawable.colorOffset + 3 * (triangle - drawable.firstTriangle) + vertex));
}

// Texel (s, t) at texelOffset + t * width + s, 4 bytes each.
std::array<unsigned char, 4> SceneLayoutDecoder::texel(const DecodedTexture& texture, int s,
                                                       int t) const
{
    const unsigned char* p = _packed.buffer(osgrt::PackedBufferId::textureTexels).image->data() +
                             4 * (texture.texelOffset + t * texture.width + s);
    return {p[0], p[1], p[2], p[3]};
}

} // namespace osgrt_test

namespace osgrt_test
{

namespace
{

DecodedNode nodeAt(const float* low, const float* high)
{
    DecodedNode node;
    node.boxMin.set(low[0], low[1], low[2]);
    node.boxMax.set(high[0], high[1], high[2]);
    node.first = SceneLayoutDecoder::bits(low[3]);
    node.count = SceneLayoutDecoder::bits(high[3]);
    return node;
}

osg::Vec3 rowsTimes(const osg::Vec4 rows[3], const osg::Vec3& p)
{
    const osg::Vec4 h(p, 1.0f);
    return osg::Vec3(rows[0] * h, rows[1] * h, rows[2] * h);
}

} // namespace

// BVH node: 2 slots, (min.xyz, int first), (max.xyz, int count).
DecodedNode SceneLayoutDecoder::bottomNode(int index) const
{
    return nodeAt(slotOf(_packed.buffer(osgrt::PackedBufferId::bvhNodes), 2 * index),
                  slotOf(_packed.buffer(osgrt::PackedBufferId::bvhNodes), 2 * index + 1));
}

// Top-level node k: slots osgrt_topLevelNodesStart + 2k, + 1 of osgrt_instances.
DecodedNode SceneLayoutDecoder::topNode(int index) const
{
    const int base = _packed.topLevelNodesStart + 2 * index;
    return nodeAt(slotOf(_packed.buffer(osgrt::PackedBufferId::instances), base),
                  slotOf(_packed.buffer(osgrt::PackedBufferId::instances), base + 1));
}

// Instance: 8 slots per drawable: 3 rows to world, 3 rows back, sphere, (root, geometry).
DecodedInstance SceneLayoutDecoder::instance(int drawable) const
{
    const int base = 8 * drawable;
    DecodedInstance instance;
    for (int row = 0; row < 3; ++row)
    {
        const float* w = slotOf(_packed.buffer(osgrt::PackedBufferId::instances), base + row);
        const float* s = slotOf(_packed.buffer(osgrt::PackedBufferId::instances), base + 3 + row);
        instance.toWorld[row].set(w[0], w[1], w[2], w[3]);
        instance.toStored[row].set(s[0], s[1], s[2], s[3]);
    }
    const float* sphere = slotOf(_packed.buffer(osgrt::PackedBufferId::instances), base + 6);
    instance.sphere.set(sphere[0], sphere[1], sphere[2], sphere[3]);
    const float* links = slotOf(_packed.buffer(osgrt::PackedBufferId::instances), base + 7);
    instance.rootNode = bits(links[0]);
    instance.geometry = bits(links[1]);
    return instance;
}

osg::Vec3 DecodedInstance::pointToWorld(const osg::Vec3& p) const
{
    return rowsTimes(toWorld, p);
}

osg::Vec3 DecodedInstance::pointToStored(const osg::Vec3& p) const
{
    return rowsTimes(toStored, p);
}

} // namespace osgrt_test
