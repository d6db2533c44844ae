#ifndef OSGRT_PACK_SCENELAYOUT_H
#define OSGRT_PACK_SCENELAYOUT_H

// The one definition of the packed scene layout's numbers. What every slot holds, in bytes and
// vec4 slots, is described once, in the comment block at the top of shaders/scene_layout.glsl;
// the writer (LayoutWriters.cpp) uses these constants, and the GLSL reader gets them from
// scene_layout_values.glsl, which the build generates from them (LayoutGlslConstants.cpp names
// each for GLSL). A layout change edits this file, that description and the tests' decoder
// (tests/pack/SceneLayoutDecoder.cpp), which reads the described slots on its own.

namespace osgrt
{
namespace layout
{

/// Bytes of one slot of an RGBA32F buffer (a vec4 of float32) and of the RGBA8 texel buffer.
constexpr int floatSlotBytes = 16;
constexpr int texelSlotBytes = 4;

constexpr int lightSlots = 7;
constexpr int materialSlots = 6;
constexpr int drawableSlots = 4;
constexpr int textureSlots = 4;
/// One record per packed mipmap level of each image (level 0 included), after the textures.
constexpr int textureLevelSlots = 1;
/// Vertex positions, normals and colours: one slot per vertex, three per triangle.
constexpr int slotsPerTriangle = 3;
constexpr int texCoordsPerSlot = 2;
/// osgrt_trianglePositions in the Baldwin-Weber layout: three rows and the drawable index.
constexpr int baldwinWeberSlotsPerTriangle = 4;
/// osgrt_trianglePositions in the shared-vertex layout: one slot per triangle naming its three
/// vertex slots, then one slot per distinct vertex (position and octahedral normal).
constexpr int sharedVertexSlotsPerTriangle = 1;
constexpr int sharedVertexSlotsPerVertex = 1;

/// Octahedral normals (pack/OctahedralNormal.h): each coordinate a 16-bit signed integer in
/// [-octahedralNormalScale, octahedralNormalScale]; the code with both halves -32768, which the
/// encoder never writes, stands for the zero normal.
constexpr int octahedralNormalScale = 32767;
constexpr int octahedralZeroNormal = int(0x80008000u - 0x100000000ll);

/// Values of the osgrt_triangleLayout uniform: what osgrt_trianglePositions holds.
namespace triangleLayout
{
constexpr int vertices = 0;
constexpr int baldwinWeberRows = 1;
constexpr int sharedVertices = 2;
} // namespace triangleLayout

constexpr int bvhNodeSlots = 2;
constexpr int instanceSlots = 8;
/// Entries of the GLSL traversal stack: the top-level depth plus the deepest bottom-level depth
/// may not exceed it.
constexpr int bvhStackSize = 64;
/// Triangles in a bottom-level leaf at most (the BVH builder's leaf size; ScenePacker.cpp checks
/// it), and the bits of a traversal stack entry that hold a pushed node's count: the shader keeps
/// first << bvhStackCountBits | count (shaders/bvh_traverse.glsl, osgrt_stackEntry).
constexpr int bvhMaxLeafTriangles = 4;
constexpr int bvhStackCountBits = 3;
static_assert((1 << bvhStackCountBits) > bvhMaxLeafTriangles, "a leaf count must fit its bits");

/// Field slots within an instance record.
namespace instance
{
constexpr int toWorld = 0;
constexpr int toStored = 3;
constexpr int sphere = 6;
constexpr int links = 7;
} // namespace instance

/// Field slots within a light record.
namespace light
{
constexpr int position = 0;
constexpr int ambient = 1;
constexpr int diffuse = 2;
constexpr int specular = 3;
constexpr int spotDirectionExponent = 4;
constexpr int attenuationCutoff = 5;
constexpr int flagsNumber = 6;
constexpr int flagEyeRelative = 1;
} // namespace light

/// Field slots within a material record.
namespace material
{
constexpr int ambient = 0;
constexpr int diffuse = 1;
constexpr int specular = 2;
constexpr int emission = 3;
constexpr int texEnvColor = 4;
constexpr int shininessModes = 5;
} // namespace material

/// Field slots within a drawable record.
namespace drawable
{
constexpr int ranges = 0;
constexpr int attributes = 1;
constexpr int bound = 2;
constexpr int lightModelAmbient = 3;
constexpr int flagLighting = 1;
constexpr int flagTwoSided = 2;
constexpr int flagNormalsGenerated = 4;
constexpr int flagTexGen = 8;
} // namespace drawable

/// Field slots within a texture directory record.
namespace texture
{
constexpr int extent = 0;
constexpr int wrap = 1;
constexpr int borderColor = 2;
constexpr int levels = 3;
} // namespace texture

/// Field slots within a texture level record.
namespace textureLevel
{
constexpr int extent = 0;
} // namespace textureLevel

/// Uniform names. The samplers are declared by the generated scene_layout_values.glsl (from
/// the buffer table, PackedBufferTable.h), the others by shaders/scene_layout.glsl.
namespace uniform
{
constexpr const char* sceneRecords = "osgrt_sceneRecords";
constexpr const char* trianglePositions = "osgrt_trianglePositions";
constexpr const char* triangleNormals = "osgrt_triangleNormals";
constexpr const char* vertexTexCoords = "osgrt_vertexTexCoords";
constexpr const char* vertexColors = "osgrt_vertexColors";
constexpr const char* textureTexels = "osgrt_textureTexels";
constexpr const char* bvhNodes = "osgrt_bvhNodes";
constexpr const char* instances = "osgrt_instances";
constexpr const char* topLevelNodesStart = "osgrt_topLevelNodesStart";
constexpr const char* topLevelNodeCount = "osgrt_topLevelNodeCount";
constexpr const char* lightCount = "osgrt_lightCount";
constexpr const char* materialCount = "osgrt_materialCount";
constexpr const char* drawableCount = "osgrt_drawableCount";
constexpr const char* textureCount = "osgrt_textureCount";
constexpr const char* triangleCount = "osgrt_triangleCount";
constexpr const char* materialRecordsStart = "osgrt_materialRecordsStart";
constexpr const char* drawableRecordsStart = "osgrt_drawableRecordsStart";
constexpr const char* textureRecordsStart = "osgrt_textureRecordsStart";
constexpr const char* sceneOrigin = "osgrt_sceneOrigin";
constexpr const char* triangleLayout = "osgrt_triangleLayout";
} // namespace uniform

} // namespace layout
} // namespace osgrt

#endif
