// scene_layout.glsl: reads the scene that plugin/pack/ScenePacker.cpp writes into buffer
// textures. Include it (osgrt::loadShaderWithIncludes expands `#include "scene_layout.glsl"`)
// after a `#version 330` (or later) line: it needs texelFetch on samplerBuffer (GLSL 1.40) and
// floatBitsToInt (GLSL 3.30).
//
// ============================================================================================
// THE PACKED SCENE LAYOUT (the one place it is described; its numbers are defined once, in
// plugin/pack/SceneLayout.h, and a layout change touches this description and that file)
// ============================================================================================
//
// The code below states none of the layout's numbers itself. The build writes them from
// SceneLayout.h into scene_layout_values.glsl (plugin/pack/LayoutGlslConstants.cpp lists them,
// plugin/shadersource/GenerateSharedGlsl.cpp writes them; the file is embedded with the shaders
// and OSGRT_SHADER_DIR does not replace it), which this file includes: the record sizes named in
// [brackets] below, each record's field slots as OSGRT_<KIND>_<FIELD> for the C++
// layout::<kind>::<field> (OSGRT_LIGHT_ATTENUATION_CUTOFF is the +5 of a light), the flag bits,
// OSGRT_GL_<NAME> for the GL enum values the records hold (GLSL has no GL headers), and the
// eight samplerBuffer declarations. This description must agree with SceneLayout.h:
// pack.layout_constants_match_glsl checks each bracketed record heading's slots and bytes, and
// the tests' CPU decoder (tests/pack/SceneLayoutDecoder.cpp), written from this description,
// checks every field the packer writes.
//
// Eight buffer textures. A "slot" is one texel: 16 bytes (vec4 of float32) in the RGBA32F
// buffers, 4 bytes in the RGBA8 one. "int" fields are 32-bit integers stored bit for bit in a
// float (C++ memcpy, GLSL intBitsToFloat) and read with floatBitsToInt; small ints are
// denormal floats and -1 is a NaN pattern, which texelFetch returns unchanged because a buffer
// texture load does no arithmetic. Enums are GL's own values (GL_REPEAT = 0x2901, ...).
//
// The table below and plugin/pack/PackedBufferTable.h list them in the same order, the order of
// the generated sampler declarations (pack.layout_constants_match_glsl checks it).
//
//   sampler                  format   contents (slot index -> value)
//   osgrt_sceneRecords       RGBA32F  lights | materials | drawables | textures (records below)
//   osgrt_trianglePositions  RGBA32F  per triangle: its 3 vertex slots, then the shared vertices;
//                                     or 3 vertices, or 4 slots of Baldwin-Weber rows
//   osgrt_triangleNormals    RGBA32F  3 slots per triangle: 3*t + v = unit normal, w = 0 (not in
//                                     the shared-vertex layout, whose vertices hold the normals)
//   osgrt_vertexTexCoords    RGBA32F  2 texcoords per slot, textured drawables only
//   osgrt_vertexColors       RGBA32F  1 colour per slot, drawables with vertex colours only
//   osgrt_textureTexels      RGBA8    all texels of all scene textures, row after row
//   osgrt_bvhNodes           RGBA32F  2 slots per node: the bottom-level BVH of every geometry
//   osgrt_instances          RGBA32F  instance records (one per drawable) | top-level nodes
//
// An empty block is uploaded as one zero slot so that every buffer texture has storage; the
// counts below say what is valid. Each buffer must fit GL_MAX_TEXTURE_BUFFER_SIZE texels
// (134217728 on Mesa, at least 65536 anywhere); the packer refuses a scene that does not.
//
// Coordinates are REBASED: every world position (vertices, bounding-sphere centres, world
// positional lights) is stored as float(p - osgrt_sceneOrigin), the subtraction done in double
// on the CPU. osgrt_sceneOrigin is the centre of the box around all vertices, so a scene far
// from the world origin (1e6 units away, where float steps are 0.0625) keeps the precision of
// the same scene at the origin. A shader must bring its rays into this frame: ideally with a
// matrix the CPU composes in double (PackedScene::origin holds the exact double value); the
// vec3 uniform is the float rounding of it, exact only for moderate offsets.
//
// SHARED GEOMETRIES AND INSTANCES. Triangles are unindexed and grouped by geometry: one stored
// triangle range per distinct geometry, which every drawable sharing it names (firstTriangle ..
// firstTriangle + triangleCount - 1, and the texcoord/colour offsets, are the geometry's); each
// drawable places its geometry in the world through its instance record. Two drawables share a
// geometry when they come from the same osg::Geometry with the same stored data under different
// transforms (plugin/accel/SharedGeometry.h). Within its range a geometry's triangles are in
// the order of its BVH's leaves, not the collected order, and they are in the geometry's
// STORED FRAME:
//   - a geometry only one drawable uses: the rebased world frame above (its instance matrix is
//     the identity), i.e. exactly the flattened world triangles;
//   - a shared geometry: its own object coordinates minus the centre of its object-space box
//     (so the floats stay small wherever it is placed); the instance record's matrices map that
//     frame to rebased world coordinates and back (composed in double on the CPU, then float).
// Normals are in the stored frame too; a world normal is the instance's normal matrix times it.
//
// --- osgrt_sceneRecords ---------------------------------------------------------------------
// Record r of a kind starts at slot <kind>RecordsStart + r * <KIND>_SLOTS (lights start at 0).
//
// Light, 7 slots (112 bytes)                                          [OSGRT_LIGHT_SLOTS]
//   +0  position.xyz, w      w = 1 positional (xyz rebased world point, or eye point when
//                            eye-relative), w = 0 directional (xyz = unit vector to the light)
//   +1  ambient.rgba
//   +2  diffuse.rgba
//   +3  specular.rgba
//   +4  spotDirection.xyz (unit), spotExponent
//   +5  constantAttenuation, linearAttenuation, quadraticAttenuation, spotCutoff (degrees,
//       180 = not a spot light)
//   +6  int flags (bit 0: eye-relative, i.e. position and spot direction are in eye coordinates:
//       osgviewer's headlight and ABSOLUTE_RF lights), int GL light number, 0, 0
//
// Material, 6 slots (96 bytes); identical materials (all fields equal) are stored once
//                                                                  [OSGRT_MATERIAL_SLOTS]
//   +0  ambient.rgba   +1 diffuse.rgba   +2 specular.rgba   +3 emission.rgba  (front face)
//   +4  texEnvColor.rgba (GL_TEXTURE_ENV_COLOR, used by GL_BLEND)
//   +5  shininess, int colorMode (glColorMaterial mode: GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
//       GL_EMISSION, GL_AMBIENT_AND_DIFFUSE; 0 = GL_COLOR_MATERIAL off), int texEnvMode
//       (GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD), 0
//
// Drawable, 4 slots (64 bytes), one per collected drawable, same index   [OSGRT_DRAWABLE_SLOTS]
//   +0  int firstTriangle, int triangleCount, int materialIndex, int textureIndex (-1: none)
//   +1  int texCoordOffset (index of the texcoord of vertex 0 of firstTriangle in
//       osgrt_vertexTexCoords' texcoord numbering, -1: none), int colorOffset (slot of the colour
//       of that vertex in osgrt_vertexColors, -1: none), int flags (OSGRT_DRAWABLE_* bits),
//       reflectionCoefficient (0 = not reflective, up to 1)
//   +2  boundCentre.xyz (rebased), boundRadius      (world bounding sphere)
//   +3  lightModelAmbient.rgba (the drawable's effective osg::LightModel ambient)
//   flags: bit 0 GL_LIGHTING on, bit 1 two-sided lighting, bit 2 normals generated flat,
//          bit 3 a TexGen is active (the packed texcoords are the array's, not the generated)
//
// Texture, 4 slots (64 bytes), one per distinct (image, wrap, filters, border)
//                                                                   [OSGRT_TEXTURE_SLOTS]
//   +0  int texelOffset (first texel of level 0 in osgrt_textureTexels), int width, int height,
//       int magFilter (GL_NEAREST or GL_LINEAR: the texture's magnification filter)
//   +1  int wrapS, int wrapT (GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE,
//       GL_CLAMP_TO_BORDER, GL_CLAMP), 0, 0
//   +2  borderColor.rgba (read only for the two border modes)
//   +3  int minFilter (as the texture states it: GL_NEAREST, GL_LINEAR or a GL_*_MIPMAP_*),
//       int levelCount (the levels it samples: GL's full chain to 1 x 1 for a mipmapping
//       minFilter, else 1), int firstLevel (slot in osgrt_sceneRecords of its level 0's level
//       record; levels l = 0 .. levelCount - 1 follow it), 0
//   Texel (s, t) of level l is osgrt_textureTexels[level.texelOffset + t * level.width + s];
//   row t = 0 is the first row of the osg::Image, which is what GL samples at t = 0. Texels
//   sharing one osg::Image are stored once even when two directory entries (different
//   wrap/filter) use them. lod=off samples level 0 with magFilter only (so minified lookups
//   alias); lod=cones (OSGRT_LOD_CONES) selects levels from the ray cone's level of detail.
//
// Texture level, 1 slot (16 bytes), after the texture records: per distinct image, its level 0
// and, when some texture sampling it mipmaps, each smaller level   [OSGRT_TEXTURE_LEVEL_SLOTS]
//   +0  int texelOffset, int width = max(1, width0 >> l), int height = max(1, height0 >> l), 0
//   Level l + 1 is box-filtered from level l at pack time (plugin/pack/MipLevels.h: the mean of
//   the 2 x 2 texels it covers, every source texel counted once for odd sizes), RGBA8 rounded.
//
// --- osgrt_trianglePositions ----------------------------------------------------------------
//   Three layouts, chosen when the scene is packed (the intersection method and disable=
//   shared-vertices decide) and told to the shader by the uniform osgrt_triangleLayout; the
//   vertex-based tests read the vertices as the define OSGRT_DISABLE_SHARED_VERTICES says, which
//   the graph sets exactly for the vertex layout (a branch on the uniform would cost every
//   triangle test). All hold each triangle in its geometry's stored frame (osgrt_instances
//   below), in its BVH's leaf order:
//
//   OSGRT_TRIANGLE_LAYOUT_SHARED_VERTICES (2), the default, read by the barycentric, geometric,
//   Moller-Trumbore and watertight tests:              [OSGRT_SHARED_VERTEX_SLOTS_PER_TRIANGLE]
//   slot t (0 <= t < triangle count): int slot of vertex 0, of vertex 1, of vertex 2 of triangle
//   t (absolute slots of this buffer, counter-clockwise about the front face), int index of the
//   triangle among the collected triangles of the first drawable using its geometry (its source
//   before the BVH reordered it). 16 bytes per triangle.
//   Then the vertex records, one slot each:               [OSGRT_SHARED_VERTEX_SLOTS_PER_VERTEX]
//   each distinct vertex of a geometry once (a position and an encoded normal that are bit for
//   bit equal are one vertex; geometries share none, so each stays in its own stored frame), in
//   the order the geometry's triangles first name them: xyz = position, w = its unit normal in
//   the stored frame, octahedrally encoded: the 32 bits of w (floatBitsToUint) are x in the low
//   and y in the high 16 bits, each a signed 16-bit integer in [-S, S] with
//   S = OSGRT_OCTAHEDRAL_NORMAL_SCALE; with ex = max(x / S, -1), ey = max(y / S, -1),
//   n = (ex, ey, 1 - |ex| - |ey|), and where n.z < 0, n.xy = ((1 - |ey|) sign(ex),
//   (1 - |ex|) sign(ey)) (sign(0) = +1); the normal is normalize(n). The code
//   OSGRT_OCTAHEDRAL_ZERO_NORMAL (both halves -32768) is the zero normal. 16 bytes per vertex (a
//   closed mesh has about half a vertex per triangle). Texcoords and colours stay per triangle
//   corner (their buffers below are the same in every layout).
//
//   OSGRT_TRIANGLE_LAYOUT_VERTICES (0), read by the barycentric, geometric, Moller-Trumbore and
//   watertight tests:                                               [OSGRT_SLOTS_PER_TRIANGLE]
//   slot 3*t + v: position of vertex v (0, 1, 2) of triangle t in its geometry's stored frame,
//   counter-clockwise about the front face; w of vertex 0 = int index of the first drawable
//   using the triangle's geometry, w of vertex 1 = int index of the triangle among that
//   drawable's collected triangles (its source before the BVH reordered it), w of vertex 2 = 0.
//   48 bytes per triangle.
//
//   OSGRT_TRIANGLE_LAYOUT_BALDWIN_WEBER (1), read by intersectBaldwinWeber:
//                                                     [OSGRT_BALDWIN_WEBER_SLOTS_PER_TRIANGLE]
//   slot 4*t + r (r = 0, 1, 2): row r of triangle t's transform M from its geometry's stored
//   frame to triangle space, M p = (row_r.xyz . p + row_r.w)_r: vertex 0 maps to (0, 0, 0),
//   vertex 1 to (1, 0, 0), vertex 2 to (0, 1, 0) and n = (v1 - v0) x (v2 - v0) to (0, 0, 1).
//   Computed in double from the stored float vertices (the ones the BVH boxes enclose), rounded
//   to float once (plugin/pack/BaldwinWeberTransform.h). row_2.xyz = n / |n|^2: normalised, it
//   is the stored-frame geometric normal, oriented like the vertex layout's cross product. All
//   zero for a degenerate triangle (never hit).
//   slot 4*t + 3: int index of the first drawable using the triangle's geometry, int index of
//   the triangle among that drawable's collected triangles, 0, 0.
//   64 bytes per triangle. The vertices themselves are not stored: nothing after the hit needs
//   them (the normal comes from row 2, the weights from the intersection).
//
// --- osgrt_triangleNormals ------------------------------------------------------------------
//   slot 3*t + v: unit normal (stored frame) of vertex v of triangle t, w = 0. 48 bytes per
//   triangle.
//
// --- osgrt_vertexTexCoords ------------------------------------------------------------------
//   Texcoord j (a running number over the vertices of textured drawables only) is in slot j / 2,
//   .xy when j is even and .zw when j is odd. Vertex v of triangle t of drawable d has
//   j = d.texCoordOffset + 3 * (t - d.firstTriangle) + v.
//   Why two per slot: 24 bytes per textured triangle, and a triangle's three texcoords always
//   lie in exactly 2 slots (2 fetches: fetchTriangleTexCoords), where one per slot costs 48
//   bytes and 3 fetches. The price is one select on j's parity.
//
// --- osgrt_vertexColors ---------------------------------------------------------------------
//   slot d.colorOffset + 3 * (t - d.firstTriangle) + v: colour of vertex v of triangle t of
//   drawable d (drawables whose geometry binds a colour array only). 48 bytes per triangle.
//
// --- osgrt_textureTexels (RGBA8, read as normalised floats) -----------------------------------
//   Every image converted to RGBA the way GL expands unsized formats: LUMINANCE L -> (L,L,L,1),
//   LUMINANCE_ALPHA -> (L,L,L,A), ALPHA -> (0,0,0,A), RED -> (R,0,0,1), RG -> (R,G,0,1),
//   RGB/BGR -> (R,G,B,1). 4 bytes per texel. An image's mipmap levels follow its level 0.
//
// --- osgrt_bvhNodes: the bottom level ------------------------------------------------------
// BVH node, 2 slots (32 bytes)                                          [OSGRT_BVH_NODE_SLOTS]
//   +0  box min.xyz, int first
//   +1  box max.xyz, int count
//   count = 0: an inner node; its children are nodes first and first + 1.
//   count >= 1: a leaf over triangles first .. first + count - 1 (count <= 4, so that the
//   traversal stack can keep a node as first << OSGRT_BVH_STACK_COUNT_BITS | count).
//   Indices are absolute: node k is at slots 2k, 2k + 1; triangle indices are the buffers' own.
//   Every geometry's tree is one contiguous run of nodes, its root first (the instance record
//   names it); a parent precedes its children. Boxes are in the stored frame, rounded outwards
//   and widened by 2^-20 of their size, so they enclose their triangles' floats; a parent's box
//   encloses its children's. Built on the CPU with the binned surface area heuristic
//   (16 bins per axis; plugin/accel/BvhBuilder.h).
//
// --- osgrt_instances: instance records, then the top level ---------------------------------
// Instance, 8 slots (128 bytes), one per drawable, same index           [OSGRT_INSTANCE_SLOTS]
//   +0..+2  rows of the 3x4 matrix stored frame -> rebased world: world.i = dot(row_i.xyz, p)
//           + row_i.w
//   +3..+5  rows of its inverse, rebased world -> stored frame
//   +6      world bounding sphere: rebased centre.xyz, radius (the `spheres` scan culls by it)
//   +7      int root node of the geometry's BVH in osgrt_bvhNodes (-1: no triangles), int index
//           of the geometry, 0, 0
// Top-level node k: slots osgrt_topLevelNodesStart + 2k and + 1, the BVH node layout above over
// the drawables' rebased world boxes; its leaves hold one drawable each: first = the drawable
// (and instance) index, count = 1; inner nodes' children are top-level node numbers.
// osgrt_topLevelNodeCount = 0 when no drawable has a triangle.
// A ray enters an instance as origin' = inverse * (origin, 1), direction' = inverse * (direction,
// 0), NOT renormalised: a point at parameter t is the same point in both frames, so t stays
// comparable across instances and with the closest hit so far. This buffer is the only one that
// changes when transforms move (the matrices, spheres and top-level boxes are rewritten; the
// tree topology stays).
//
// Traversal keeps a stack of OSGRT_BVH_STACK_SIZE node entries; the packer measures the depth of
// the top level plus the deepest bottom level and refuses the BVH when it exceeds that (the
// `spheres` scan needs no stack).
//
// Bytes per triangle: 96 untextured, 120 textured, +48 with vertex colours (once per geometry,
// however many drawables share it; the Baldwin-Weber layout adds 16 to each, the shared-vertex
// layout takes 16 + 16 per vertex instead of 96: 24 for a mesh of half a vertex per triangle,
// 64 for a triangle soup); plus 64 per
// drawable, 96 per distinct material, 112 per light, 64 + 16 + 4 * width * height per texture
// (mipmapped: 16 more per level and about a third more texels); BVH: 32
// bytes per node (at most 2 n - 1 nodes for n triangles, about n / 2 with leaves of 4), 128 per
// drawable plus 32 per top-level node.
// ============================================================================================

// The layout's constants and the eight samplers, generated from plugin/pack/ (see above).
#include "scene_layout_values.glsl"
// What fetchTriangle reads (osgrt_trianglePositions above; plugin/graph/RaytraceGraph.cpp).
#pragma import_defines(OSGRT_DISABLE_SHARED_VERTICES)

uniform int osgrt_lightCount;
uniform int osgrt_materialCount;
uniform int osgrt_drawableCount;
uniform int osgrt_textureCount;
uniform int osgrt_triangleCount;
uniform int osgrt_materialRecordsStart;
uniform int osgrt_drawableRecordsStart;
uniform int osgrt_textureRecordsStart;
/// What osgrt_trianglePositions holds: OSGRT_TRIANGLE_LAYOUT_VERTICES or _BALDWIN_WEBER.
uniform int osgrt_triangleLayout;
uniform int osgrt_topLevelNodesStart;
uniform int osgrt_topLevelNodeCount;
/// Float rounding of the rebasing origin (see "Coordinates are REBASED" above).
uniform vec3 osgrt_sceneOrigin;

struct SceneLight
{
    vec4 position;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec3 spotDirection;
    float spotExponent;
    float constantAttenuation;
    float linearAttenuation;
    float quadraticAttenuation;
    float spotCutoff;
    bool eyeRelative;
    int lightNumber;
};

struct SceneMaterial
{
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec4 emission;
    vec4 texEnvColor;
    float shininess;
    int colorMode;
    int texEnvMode;
};

struct SceneDrawable
{
    int firstTriangle;
    int triangleCount;
    int materialIndex;
    int textureIndex;
    int texCoordOffset;
    int colorOffset;
    int flags;
    float reflectionCoefficient;
    vec3 boundCentre;
    float boundRadius;
    vec4 lightModelAmbient;
};

struct SceneTriangle
{
    vec3 position0;
    vec3 position1;
    vec3 position2;
};

struct BvhNode
{
    vec3 boxMin;
    vec3 boxMax;
    int first;
    /// 0: inner node (children first, first + 1); >= 1: leaf.
    int count;
};

struct SceneInstance
{
    /// Rows of the 3x4 matrices stored frame -> rebased world, and back.
    vec4 toWorld0, toWorld1, toWorld2;
    vec4 toStored0, toStored1, toStored2;
    vec3 sphereCentre;
    float sphereRadius;
    int rootNode;
    int geometry;
};

/// A texture directory record; texelOffset, width and height are those of one level (level 0
/// as fetchTexture returns it, another after osgrt_textureLevel).
struct SceneTexture
{
    int texelOffset;
    int width;
    int height;
    int magFilter;
    int wrapS;
    int wrapT;
    int minFilter;
    int levelCount;
    int firstLevel;
};

vec4 osgrt_record(int slot)
{
    return texelFetch(osgrt_sceneRecords, slot);
}

SceneLight fetchLight(int index)
{
    int base = index * OSGRT_LIGHT_SLOTS;
    vec4 spot = osgrt_record(base + OSGRT_LIGHT_SPOT_DIRECTION_EXPONENT);
    vec4 attenuation = osgrt_record(base + OSGRT_LIGHT_ATTENUATION_CUTOFF);
    ivec4 flags = floatBitsToInt(osgrt_record(base + OSGRT_LIGHT_FLAGS_NUMBER));
    SceneLight light;
    light.position = osgrt_record(base + OSGRT_LIGHT_POSITION);
    light.ambient = osgrt_record(base + OSGRT_LIGHT_AMBIENT);
    light.diffuse = osgrt_record(base + OSGRT_LIGHT_DIFFUSE);
    light.specular = osgrt_record(base + OSGRT_LIGHT_SPECULAR);
    light.spotDirection = spot.xyz;
    light.spotExponent = spot.w;
    light.constantAttenuation = attenuation.x;
    light.linearAttenuation = attenuation.y;
    light.quadraticAttenuation = attenuation.z;
    light.spotCutoff = attenuation.w;
    light.eyeRelative = (flags.x & OSGRT_LIGHT_FLAG_EYE_RELATIVE) != 0;
    light.lightNumber = flags.y;
    return light;
}

SceneMaterial fetchMaterial(int index)
{
    int base = osgrt_materialRecordsStart + index * OSGRT_MATERIAL_SLOTS;
    vec4 last = osgrt_record(base + OSGRT_MATERIAL_SHININESS_MODES);
    SceneMaterial material;
    material.ambient = osgrt_record(base + OSGRT_MATERIAL_AMBIENT);
    material.diffuse = osgrt_record(base + OSGRT_MATERIAL_DIFFUSE);
    material.specular = osgrt_record(base + OSGRT_MATERIAL_SPECULAR);
    material.emission = osgrt_record(base + OSGRT_MATERIAL_EMISSION);
    material.texEnvColor = osgrt_record(base + OSGRT_MATERIAL_TEX_ENV_COLOR);
    material.shininess = last.x;
    material.colorMode = floatBitsToInt(last.y);
    material.texEnvMode = floatBitsToInt(last.z);
    return material;
}

SceneDrawable fetchDrawable(int index)
{
    int base = osgrt_drawableRecordsStart + index * OSGRT_DRAWABLE_SLOTS;
    ivec4 ranges = floatBitsToInt(osgrt_record(base + OSGRT_DRAWABLE_RANGES));
    vec4 attributes = osgrt_record(base + OSGRT_DRAWABLE_ATTRIBUTES);
    vec4 bound = osgrt_record(base + OSGRT_DRAWABLE_BOUND);
    SceneDrawable drawable;
    drawable.firstTriangle = ranges.x;
    drawable.triangleCount = ranges.y;
    drawable.materialIndex = ranges.z;
    drawable.textureIndex = ranges.w;
    drawable.texCoordOffset = floatBitsToInt(attributes.x);
    drawable.colorOffset = floatBitsToInt(attributes.y);
    drawable.flags = floatBitsToInt(attributes.z);
    drawable.reflectionCoefficient = attributes.w;
    drawable.boundCentre = bound.xyz;
    drawable.boundRadius = bound.w;
    drawable.lightModelAmbient = osgrt_record(base + OSGRT_DRAWABLE_LIGHT_MODEL_AMBIENT);
    return drawable;
}

/// The vertices of a triangle; the shared-vertex and vertex layouts, as the define says (see
/// osgrt_trianglePositions above).
SceneTriangle fetchTriangle(int index)
{
    SceneTriangle triangle;
#ifdef OSGRT_DISABLE_SHARED_VERTICES
    int base = index * OSGRT_SLOTS_PER_TRIANGLE;
    triangle.position0 = texelFetch(osgrt_trianglePositions, base).xyz;
    triangle.position1 = texelFetch(osgrt_trianglePositions, base + 1).xyz;
    triangle.position2 = texelFetch(osgrt_trianglePositions, base + 2).xyz;
#else
    ivec4 corners = floatBitsToInt(
        texelFetch(osgrt_trianglePositions, index * OSGRT_SHARED_VERTEX_SLOTS_PER_TRIANGLE));
    triangle.position0 = texelFetch(osgrt_trianglePositions, corners.x).xyz;
    triangle.position1 = texelFetch(osgrt_trianglePositions, corners.y).xyz;
    triangle.position2 = texelFetch(osgrt_trianglePositions, corners.z).xyz;
#endif
    return triangle;
}

bool osgrt_sharedVertexLayout()
{
    return osgrt_triangleLayout == OSGRT_TRIANGLE_LAYOUT_SHARED_VERTICES;
}

/// The unit normal of an octahedral code, as the shared-vertex layout above describes it.
vec3 decodeOctahedralNormal(uint code)
{
    if (code == uint(OSGRT_OCTAHEDRAL_ZERO_NORMAL)) return vec3(0.0);
    // int(code << 16) >> 16 sign-extends the low half, int(code) >> 16 the high one.
    vec2 e = max(vec2(float(int(code << 16u) >> 16), float(int(code) >> 16)) /
                     float(OSGRT_OCTAHEDRAL_NORMAL_SCALE),
                 vec2(-1.0));
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0)
        n.xy = (vec2(1.0) - abs(e.yx)) * vec2(e.x >= 0.0 ? 1.0 : -1.0, e.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}

bool osgrt_baldwinWeberLayout()
{
    return osgrt_triangleLayout == OSGRT_TRIANGLE_LAYOUT_BALDWIN_WEBER;
}

/// The transform rows of a triangle; the Baldwin-Weber layout only.
void fetchBaldwinWeberRows(int index, out vec4 row0, out vec4 row1, out vec4 row2)
{
    int base = index * OSGRT_BALDWIN_WEBER_SLOTS_PER_TRIANGLE;
    row0 = texelFetch(osgrt_trianglePositions, base);
    row1 = texelFetch(osgrt_trianglePositions, base + 1);
    row2 = texelFetch(osgrt_trianglePositions, base + 2);
}

/// Which collected triangle of its geometry's representative drawable stored triangle `index`
/// is (the BVH reorders them), in either layout.
int fetchTriangleSource(int index)
{
    if (osgrt_sharedVertexLayout())
        return floatBitsToInt(
            texelFetch(osgrt_trianglePositions, index * OSGRT_SHARED_VERTEX_SLOTS_PER_TRIANGLE).w);
    if (osgrt_baldwinWeberLayout())
    {
        int slot = index * OSGRT_BALDWIN_WEBER_SLOTS_PER_TRIANGLE + 3;
        return floatBitsToInt(texelFetch(osgrt_trianglePositions, slot).y);
    }
    return floatBitsToInt(
        texelFetch(osgrt_trianglePositions, index * OSGRT_SLOTS_PER_TRIANGLE + 1).w);
}

BvhNode osgrt_bvhNode(vec4 low, vec4 high)
{
    BvhNode node;
    node.boxMin = low.xyz;
    node.boxMax = high.xyz;
    node.first = floatBitsToInt(low.w);
    node.count = floatBitsToInt(high.w);
    return node;
}

/// Node `index` of the bottom level (osgrt_bvhNodes).
BvhNode fetchBottomNode(int index)
{
    int base = index * OSGRT_BVH_NODE_SLOTS;
    return osgrt_bvhNode(texelFetch(osgrt_bvhNodes, base), texelFetch(osgrt_bvhNodes, base + 1));
}

/// Node `index` of the top level (in osgrt_instances after the instance records).
BvhNode fetchTopNode(int index)
{
    int base = osgrt_topLevelNodesStart + index * OSGRT_BVH_NODE_SLOTS;
    return osgrt_bvhNode(texelFetch(osgrt_instances, base), texelFetch(osgrt_instances, base + 1));
}

SceneInstance fetchInstance(int drawable)
{
    int base = drawable * OSGRT_INSTANCE_SLOTS;
    SceneInstance instance;
    // Each matrix is three consecutive rows from its field slot.
    instance.toWorld0 = texelFetch(osgrt_instances, base + OSGRT_INSTANCE_TO_WORLD);
    instance.toWorld1 = texelFetch(osgrt_instances, base + OSGRT_INSTANCE_TO_WORLD + 1);
    instance.toWorld2 = texelFetch(osgrt_instances, base + OSGRT_INSTANCE_TO_WORLD + 2);
    instance.toStored0 = texelFetch(osgrt_instances, base + OSGRT_INSTANCE_TO_STORED);
    instance.toStored1 = texelFetch(osgrt_instances, base + OSGRT_INSTANCE_TO_STORED + 1);
    instance.toStored2 = texelFetch(osgrt_instances, base + OSGRT_INSTANCE_TO_STORED + 2);
    vec4 sphere = texelFetch(osgrt_instances, base + OSGRT_INSTANCE_SPHERE);
    instance.sphereCentre = sphere.xyz;
    instance.sphereRadius = sphere.w;
    ivec4 links = floatBitsToInt(texelFetch(osgrt_instances, base + OSGRT_INSTANCE_LINKS));
    instance.rootNode = links.x;
    instance.geometry = links.y;
    return instance;
}

/// A point of the instance's stored frame in rebased world coordinates, and back.
vec3 instancePointToWorld(SceneInstance instance, vec3 p)
{
    vec4 h = vec4(p, 1.0);
    return vec3(dot(instance.toWorld0, h), dot(instance.toWorld1, h), dot(instance.toWorld2, h));
}

vec3 instancePointToStored(SceneInstance instance, vec3 p)
{
    vec4 h = vec4(p, 1.0);
    return vec3(dot(instance.toStored0, h), dot(instance.toStored1, h), dot(instance.toStored2, h));
}

/// A direction into the stored frame (not renormalised: see "ray enters an instance" above).
vec3 instanceVectorToStored(SceneInstance instance, vec3 v)
{
    return vec3(dot(instance.toStored0.xyz, v), dot(instance.toStored1.xyz, v),
                dot(instance.toStored2.xyz, v));
}

/// A stored-frame normal in world coordinates (not normalised): the inverse transpose, i.e.
/// the transpose of the stored rows.
vec3 instanceNormalToWorld(SceneInstance instance, vec3 n)
{
    return n.x * instance.toStored0.xyz + n.y * instance.toStored1.xyz +
           n.z * instance.toStored2.xyz;
}

/// Unit geometric normal in rebased world coordinates of stored triangle `index` as `instance`
/// places it: normalize((v1 - v0) x (v2 - v0)) of the world vertices, in either layout.
vec3 fetchTriangleGeometricNormal(int index, SceneInstance instance)
{
    if (osgrt_baldwinWeberLayout())
    {
        // Row 2 is the stored-frame normal n / |n|^2. The world vertices' cross product is
        // det(M) M^-T n for the stored -> world matrix M; instanceNormalToWorld applies M^-T, and
        // det(M) has the sign of det(M^-1), whose rows are the toStored rows.
        int slot = index * OSGRT_BALDWIN_WEBER_SLOTS_PER_TRIANGLE + 2;
        vec3 n = instanceNormalToWorld(instance, texelFetch(osgrt_trianglePositions, slot).xyz);
        float determinant =
            dot(instance.toStored0.xyz, cross(instance.toStored1.xyz, instance.toStored2.xyz));
        return normalize(determinant < 0.0 ? -n : n);
    }
    SceneTriangle triangle = fetchTriangle(index);
    vec3 position0 = instancePointToWorld(instance, triangle.position0);
    vec3 position1 = instancePointToWorld(instance, triangle.position1);
    vec3 position2 = instancePointToWorld(instance, triangle.position2);
    return normalize(cross(position1 - position0, position2 - position0));
}

/// Unit normals of the three vertices of triangle `triangle` (zero where the model's is). One
/// call per hit: the shared-vertex layout reads the triangle's slot once for all three.
void fetchVertexNormals(int triangle, out vec3 normal0, out vec3 normal1, out vec3 normal2)
{
    if (osgrt_sharedVertexLayout())
    {
        ivec4 corners = floatBitsToInt(
            texelFetch(osgrt_trianglePositions, triangle * OSGRT_SHARED_VERTEX_SLOTS_PER_TRIANGLE));
        normal0 = decodeOctahedralNormal(
            floatBitsToUint(texelFetch(osgrt_trianglePositions, corners.x).w));
        normal1 = decodeOctahedralNormal(
            floatBitsToUint(texelFetch(osgrt_trianglePositions, corners.y).w));
        normal2 = decodeOctahedralNormal(
            floatBitsToUint(texelFetch(osgrt_trianglePositions, corners.z).w));
        return;
    }
    int base = triangle * OSGRT_SLOTS_PER_TRIANGLE;
    normal0 = texelFetch(osgrt_triangleNormals, base).xyz;
    normal1 = texelFetch(osgrt_triangleNormals, base + 1).xyz;
    normal2 = texelFetch(osgrt_triangleNormals, base + 2).xyz;
}

/// Texcoord of a vertex of `triangle`, which must belong to the textured `drawable`.
vec2 fetchTexCoord(SceneDrawable drawable, int triangle, int vertex)
{
    int j = drawable.texCoordOffset +
            OSGRT_SLOTS_PER_TRIANGLE * (triangle - drawable.firstTriangle) + vertex;
    vec4 pair = texelFetch(osgrt_vertexTexCoords, j / OSGRT_TEXCOORDS_PER_SLOT);
    return (j % OSGRT_TEXCOORDS_PER_SLOT) == 0 ? pair.xy : pair.zw;
}

/// The three texcoords of `triangle` (of the textured `drawable`) in two fetches: they always
/// span exactly two slots.
void fetchTriangleTexCoords(SceneDrawable drawable, int triangle, out vec2 texCoord0,
                            out vec2 texCoord1, out vec2 texCoord2)
{
    int j =
        drawable.texCoordOffset + OSGRT_SLOTS_PER_TRIANGLE * (triangle - drawable.firstTriangle);
    vec4 first = texelFetch(osgrt_vertexTexCoords, j / OSGRT_TEXCOORDS_PER_SLOT);
    vec4 second = texelFetch(osgrt_vertexTexCoords, j / OSGRT_TEXCOORDS_PER_SLOT + 1);
    bool even = (j % OSGRT_TEXCOORDS_PER_SLOT) == 0;
    texCoord0 = even ? first.xy : first.zw;
    texCoord1 = even ? first.zw : second.xy;
    texCoord2 = even ? second.xy : second.zw;
}

/// Colour of a vertex of `triangle`, which must belong to `drawable` with colorOffset >= 0.
vec4 fetchVertexColor(SceneDrawable drawable, int triangle, int vertex)
{
    return texelFetch(osgrt_vertexColors,
                      drawable.colorOffset +
                          OSGRT_SLOTS_PER_TRIANGLE * (triangle - drawable.firstTriangle) + vertex);
}

SceneTexture fetchTexture(int index)
{
    int base = osgrt_textureRecordsStart + index * OSGRT_TEXTURE_SLOTS;
    ivec4 extent = floatBitsToInt(osgrt_record(base + OSGRT_TEXTURE_EXTENT));
    ivec4 wrap = floatBitsToInt(osgrt_record(base + OSGRT_TEXTURE_WRAP));
    SceneTexture texture;
    texture.texelOffset = extent.x;
    texture.width = extent.y;
    texture.height = extent.z;
    texture.magFilter = extent.w;
    texture.wrapS = wrap.x;
    texture.wrapT = wrap.y;
    ivec4 levels = floatBitsToInt(osgrt_record(base + OSGRT_TEXTURE_LEVELS));
    texture.minFilter = levels.x;
    texture.levelCount = levels.y;
    texture.firstLevel = levels.z;
    return texture;
}

/// `texture` with level `level` (0 .. levelCount - 1) in place of level 0.
SceneTexture osgrt_textureLevel(SceneTexture texture, int level)
{
    ivec4 extent = floatBitsToInt(
        osgrt_record(texture.firstLevel + level * OSGRT_TEXTURE_LEVEL_SLOTS +
                     OSGRT_TEXTURE_LEVEL_EXTENT));
    texture.texelOffset = extent.x;
    texture.width = extent.y;
    texture.height = extent.z;
    return texture;
}

vec4 fetchTextureBorderColor(int index)
{
    return osgrt_record(osgrt_textureRecordsStart + index * OSGRT_TEXTURE_SLOTS +
                        OSGRT_TEXTURE_BORDER_COLOR);
}

/// i modulo size in 0..size-1 for any sign of i (GLSL leaves % undefined for negatives).
int osgrt_positiveModulo(int i, int size)
{
    int m = i - size * int(floor(float(i) / float(size)));
    if (m < 0) m += size;
    if (m >= size) m -= size;
    return m;
}

/// GL's wrap of an integer texel coordinate (GL 4.6 compatibility spec, table 8.20); returns
/// -1 where the texel is the border colour.
int osgrt_wrapTexelCoordinate(int i, int size, int wrap)
{
    if (wrap == OSGRT_GL_REPEAT) return osgrt_positiveModulo(i, size);
    if (wrap == OSGRT_GL_MIRRORED_REPEAT)
    {
        // (size - 1) - mirror((i mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a).
        int a = osgrt_positiveModulo(i, 2 * size) - size;
        return (size - 1) - (a >= 0 ? a : -(1 + a));
    }
    if (wrap == OSGRT_GL_CLAMP_TO_EDGE) return clamp(i, 0, size - 1);
    // GL_CLAMP_TO_BORDER, and GL_CLAMP after its coordinate clamp to [0, 1].
    return (i < 0 || i >= size) ? -1 : i;
}

vec4 osgrt_texel(SceneTexture texture, int s, int t, vec4 border)
{
    if (s < 0 || t < 0) return border;
    return texelFetch(osgrt_textureTexels, texture.texelOffset + t * texture.width + s);
}

bool osgrt_usesBorder(int wrap)
{
    return wrap == OSGRT_GL_CLAMP || wrap == OSGRT_GL_CLAMP_TO_BORDER;
}

/// One level of `texture` (its texelOffset, width and height) at `uv` the way GL samples a level
/// with the texture's wrap modes and `levelFilter` (GL_NEAREST or bilinear GL_LINEAR), from texelFetch
/// on the packed texels.
vec4 osgrt_sampleTextureLevel(SceneTexture texture, int levelFilter, vec2 uv, vec4 border)
{
    // GL_CLAMP clamps the coordinate itself; bilinear weights then reach the border colour
    // within half a texel of the edge, as GL 2.1 specifies.
    if (texture.wrapS == OSGRT_GL_CLAMP) uv.x = clamp(uv.x, 0.0, 1.0);
    if (texture.wrapT == OSGRT_GL_CLAMP) uv.y = clamp(uv.y, 0.0, 1.0);
    vec2 size = vec2(texture.width, texture.height);
    vec2 texelCoord = uv * size;

    if (levelFilter == OSGRT_GL_NEAREST)
    {
        ivec2 i = ivec2(floor(texelCoord));
        // With GL_CLAMP, u = 1 gives i = size; GL takes the last texel there, not the border.
        if (texture.wrapS == OSGRT_GL_CLAMP) i.x = min(i.x, texture.width - 1);
        if (texture.wrapT == OSGRT_GL_CLAMP) i.y = min(i.y, texture.height - 1);
        int s = osgrt_wrapTexelCoordinate(i.x, texture.width, texture.wrapS);
        int t = osgrt_wrapTexelCoordinate(i.y, texture.height, texture.wrapT);
        return osgrt_texel(texture, s, t, border);
    }

    vec2 shifted = texelCoord - 0.5;
    vec2 corner = floor(shifted);
    vec2 weight = shifted - corner;
    ivec2 i0 = ivec2(corner);
    int s0 = osgrt_wrapTexelCoordinate(i0.x, texture.width, texture.wrapS);
    int s1 = osgrt_wrapTexelCoordinate(i0.x + 1, texture.width, texture.wrapS);
    int t0 = osgrt_wrapTexelCoordinate(i0.y, texture.height, texture.wrapT);
    int t1 = osgrt_wrapTexelCoordinate(i0.y + 1, texture.height, texture.wrapT);
    vec4 bottom =
        mix(osgrt_texel(texture, s0, t0, border), osgrt_texel(texture, s1, t0, border), weight.x);
    vec4 top =
        mix(osgrt_texel(texture, s0, t1, border), osgrt_texel(texture, s1, t1, border), weight.x);
    return mix(bottom, top, weight.y);
}

vec4 osgrt_textureBorder(int index, SceneTexture texture)
{
    if (osgrt_usesBorder(texture.wrapS) || osgrt_usesBorder(texture.wrapT))
        return fetchTextureBorderColor(index);
    return vec4(0.0);
}

/// Samples scene texture `index` at `uv` the way GL samples its level 0 with the texture's wrap
/// modes and magnification filter (nearest or bilinear): lod=off, every lookup.
/// index must be a valid texture index (a drawable's textureIndex >= 0).
vec4 sampleSceneTexture(int index, vec2 uv)
{
    SceneTexture texture = fetchTexture(index);
    return osgrt_sampleTextureLevel(texture, texture.magFilter, uv,
                                    osgrt_textureBorder(index, texture));
}

/// Samples scene texture `index` at `uv` with level of detail `lod` (lambda of GL 4.6 8.14.1,
/// log2 of the texels one footprint spans on level 0) as GL's filters do (8.14.2-8.14.3):
/// lod <= 0 magnifies (magFilter on level 0); otherwise the minification filter: GL_NEAREST and
/// GL_LINEAR read level 0; *_MIPMAP_NEAREST the level nearest to lod, *_MIPMAP_LINEAR the two
/// levels around it blended by its fraction (GL_LINEAR_MIPMAP_LINEAR: trilinear), lod clamped
/// to the last level; NEAREST_* or LINEAR_* inside each level. The magnification switch-over
/// constant c is 0 (GL's 0.5 case, a LINEAR magFilter with a NEAREST_MIPMAP_* minFilter, is not
/// modelled).
vec4 sampleSceneTextureLod(int index, vec2 uv, float lod)
{
    SceneTexture texture = fetchTexture(index);
    vec4 border = osgrt_textureBorder(index, texture);
    if (!(lod > 0.0)) return osgrt_sampleTextureLevel(texture, texture.magFilter, uv, border);
    bool mipmapNearest = texture.minFilter == OSGRT_GL_NEAREST_MIPMAP_NEAREST ||
                         texture.minFilter == OSGRT_GL_LINEAR_MIPMAP_NEAREST;
    bool mipmapLinear = texture.minFilter == OSGRT_GL_NEAREST_MIPMAP_LINEAR ||
                        texture.minFilter == OSGRT_GL_LINEAR_MIPMAP_LINEAR;
    if (!(mipmapNearest || mipmapLinear))
        return osgrt_sampleTextureLevel(texture, texture.minFilter, uv, border);
    int levelFilter = (texture.minFilter == OSGRT_GL_NEAREST_MIPMAP_NEAREST ||
                  texture.minFilter == OSGRT_GL_NEAREST_MIPMAP_LINEAR)
                     ? OSGRT_GL_NEAREST
                     : OSGRT_GL_LINEAR;
    int last = texture.levelCount - 1;
    if (mipmapNearest)
    {
        int level = lod <= 0.5 ? 0 : min(int(ceil(lod + 0.5)) - 1, last);
        return osgrt_sampleTextureLevel(osgrt_textureLevel(texture, level), levelFilter, uv, border);
    }
    float clamped = min(lod, float(last));
    int level0 = int(floor(clamped));
    int level1 = min(level0 + 1, last);
    vec4 upper = osgrt_sampleTextureLevel(osgrt_textureLevel(texture, level0), levelFilter, uv, border);
    if (level1 == level0) return upper;
    vec4 lower = osgrt_sampleTextureLevel(osgrt_textureLevel(texture, level1), levelFilter, uv, border);
    return mix(upper, lower, clamped - float(level0));
}
