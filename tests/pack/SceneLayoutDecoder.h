#ifndef OSGRT_TESTS_PACK_SCENELAYOUTDECODER_H
#define OSGRT_TESTS_PACK_SCENELAYOUTDECODER_H

// A CPU reader of the packed scene, written from the layout documented at the top of
// shaders/scene_layout.glsl with the slot numbers spelled out here, and reading the buffers'
// osg::Image bytes directly. It deliberately uses none of plugin/pack's constants or helpers,
// so a test that decodes what the packer wrote checks the writer against the document.

#include <pack/PackedScene.h>

#include <osg/Vec2>
#include <osg/Vec3>
#include <osg/Vec4>

#include <array>
#include <cstdint>
#include <vector>

namespace osgrt_test
{

struct DecodedLight
{
    osg::Vec4 position, ambient, diffuse, specular;
    osg::Vec3 spotDirection;
    float spotExponent, constantAttenuation, linearAttenuation, quadraticAttenuation, spotCutoff;
    std::int32_t flags, lightNumber;
};

struct DecodedMaterial
{
    osg::Vec4 ambient, diffuse, specular, emission, texEnvColor;
    float shininess;
    std::int32_t colorMode, texEnvMode;
};

struct DecodedDrawable
{
    std::int32_t firstTriangle, triangleCount, materialIndex, textureIndex;
    std::int32_t texCoordOffset, colorOffset, flags;
    float reflectionCoefficient;
    osg::Vec3 boundCentre;
    float boundRadius;
    osg::Vec4 lightModelAmbient;
};

struct DecodedTexture
{
    std::int32_t texelOffset, width, height, filter, wrapS, wrapT;
    osg::Vec4 borderColor;
    std::int32_t minFilter, levelCount, firstLevel;
};

/// One triangle of osgrt_trianglePositions in the Baldwin-Weber layout.
struct DecodedBaldwinWeberTriangle
{
    osg::Vec4 row[3];
    std::int32_t drawableIndex;
    /// The collected index of the triangle within that drawable (before the BVH reordered it).
    std::int32_t sourceTriangle;
    /// The two floats after them (the layout says 0).
    osg::Vec2 padding;
};

struct DecodedNode
{
    osg::Vec3 boxMin, boxMax;
    std::int32_t first, count;
};

struct DecodedInstance
{
    /// Rows of the 3x4 matrices stored frame -> rebased world and back.
    osg::Vec4 toWorld[3], toStored[3];
    osg::Vec4 sphere;
    std::int32_t rootNode, geometry;

    osg::Vec3 pointToWorld(const osg::Vec3& p) const;
    osg::Vec3 pointToStored(const osg::Vec3& p) const;
};

class SceneLayoutDecoder
{
public:
    explicit SceneLayoutDecoder(const osgrt::PackedScene& packed) : _packed(packed) {}

    DecodedLight light(int index) const;
    DecodedMaterial material(int index) const;
    DecodedDrawable drawable(int index) const;
    DecodedTexture texture(int index) const;
    /// `texture` with the texel offset and size of its level `level` (its level records).
    DecodedTexture textureLevel(const DecodedTexture& texture, int level) const;

    /// Rebased position of vertex v of triangle t, in the vertex or the shared-vertex layout
    /// (as packed.triangleLayout says).
    osg::Vec3 position(int triangle, int vertex) const;
    /// The int in the w of vertex v of triangle t; the vertex layout only.
    std::int32_t positionW(int triangle, int vertex) const;
    /// Shared-vertex layout: the absolute slot of vertex v of triangle t, and the int in w of
    /// the triangle's slot (its collected index).
    std::int32_t sharedVertexSlot(int triangle, int vertex) const;
    std::int32_t sharedSourceTriangle(int triangle) const;
    /// The 32 bits of w of a shared vertex record (the encoded normal).
    std::uint32_t sharedNormalCode(int slot) const;
    /// The octahedral decoding that shaders/scene_layout.glsl describes, written from it.
    static osg::Vec3 decodeOctahedral(std::uint32_t code);
    /// Triangle t in the Baldwin-Weber layout (osgrt_triangleLayout = 1).
    DecodedBaldwinWeberTriangle baldwinWeberTriangle(int triangle) const;
    /// Normal of vertex v of triangle t (w = 0): osgrt_triangleNormals, or decoded from the
    /// shared vertex.
    osg::Vec4 normal(int triangle, int vertex) const;
    osg::Vec2 texCoord(const DecodedDrawable& drawable, int triangle, int vertex) const;
    osg::Vec4 color(const DecodedDrawable& drawable, int triangle, int vertex) const;
    /// Node `index` of osgrt_bvhNodes, and top-level node `index` of osgrt_instances.
    DecodedNode bottomNode(int index) const;
    DecodedNode topNode(int index) const;
    DecodedInstance instance(int drawable) const;
    /// Texel (s, t) of texture `texture`, as stored (RGBA8).
    std::array<unsigned char, 4> texel(const DecodedTexture& texture, int s, int t) const;

    static std::int32_t bits(float value);

private:
    const float* recordSlot(int slot) const;
    osg::Vec4 recordVec4(int slot) const;

    const osgrt::PackedScene& _packed;
};

} // namespace osgrt_test

#endif
