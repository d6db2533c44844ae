#version 330 compatibility
// Test shader of pack.glsl_layout_reader_matches_packer: pixel i answers query i of the
// `queries` buffer through the real readers of shaders/scene_layout.glsl, so the rendered float
// image holds what the GLSL decodes; the test compares it with the collected scene.
// Query texel: (kind, index, a, b) as floats; kinds below. Ints are returned as floats.
#include "scene_layout.glsl"

uniform samplerBuffer queries;
uniform int queryCount;
uniform int imageWidth;

const int QUERY_POSITION = 0; // triangle index, vertex: position, drawable index
const int QUERY_NORMAL = 1;   // triangle index, vertex: normal, 0
const int QUERY_TEXCOORD = 2; // triangle index, vertex: texcoord, 0, 0
const int QUERY_COLOR = 3;    // triangle index, vertex: vertex colour
const int QUERY_DRAWABLE = 4; // drawable, slot
const int QUERY_MATERIAL = 5; // material, slot
const int QUERY_LIGHT = 6;    // light, slot
const int QUERY_TEXTURE = 7;  // texture, slot
const int QUERY_SAMPLE = 8;   // texture, u, v: sampleSceneTexture
const int QUERY_COUNTS = 9;   // slot: the count and start uniforms, the origin
const int QUERY_TRIANGLE_TEXCOORDS = 10; // triangle index, vertex: via fetchTriangleTexCoords

vec4 answerDrawable(SceneDrawable d, int slot)
{
    if (slot == 0) return vec4(d.firstTriangle, d.triangleCount, d.materialIndex, d.textureIndex);
    if (slot == 1) return vec4(d.texCoordOffset, d.colorOffset, d.flags, d.reflectionCoefficient);
    if (slot == 2) return vec4(d.boundCentre, d.boundRadius);
    return d.lightModelAmbient;
}

vec4 answerMaterial(SceneMaterial m, int slot)
{
    if (slot == 0) return m.ambient;
    if (slot == 1) return m.diffuse;
    if (slot == 2) return m.specular;
    if (slot == 3) return m.emission;
    if (slot == 4) return m.texEnvColor;
    return vec4(m.shininess, m.colorMode, m.texEnvMode, 0.0);
}

vec4 answerLight(SceneLight l, int slot)
{
    if (slot == 0) return l.position;
    if (slot == 1) return l.ambient;
    if (slot == 2) return l.diffuse;
    if (slot == 3) return l.specular;
    if (slot == 4) return vec4(l.spotDirection, l.spotExponent);
    if (slot == 5)
        return vec4(l.constantAttenuation, l.linearAttenuation, l.quadraticAttenuation,
                    l.spotCutoff);
    return vec4(l.eyeRelative ? 1.0 : 0.0, l.lightNumber, 0.0, 0.0);
}

vec4 answerTexture(int index, int slot)
{
    SceneTexture t = fetchTexture(index);
    if (slot == 0) return vec4(t.texelOffset, t.width, t.height, t.magFilter);
    if (slot == 1) return vec4(t.wrapS, t.wrapT, 0.0, 0.0);
    return fetchTextureBorderColor(index);
}

vec4 answerCounts(int slot)
{
    if (slot == 0)
        return vec4(osgrt_lightCount, osgrt_materialCount, osgrt_drawableCount,
                    osgrt_textureCount);
    if (slot == 1)
        return vec4(osgrt_triangleCount, osgrt_materialRecordsStart, osgrt_drawableRecordsStart,
                    osgrt_textureRecordsStart);
    return vec4(osgrt_sceneOrigin, 0.0);
}

vec4 answer(vec4 query)
{
    int kind = int(query.x);
    int index = int(query.y);
    int a = int(query.z);
    if (kind == QUERY_POSITION)
    {
        SceneTriangle t = fetchTriangle(index);
        vec3 p = a == 0 ? t.position0 : (a == 1 ? t.position1 : t.position2);
        return vec4(p, float(fetchTriangleSource(index)));
    }
    if (kind == QUERY_NORMAL)
    {
        vec3 normals[3];
        fetchVertexNormals(index, normals[0], normals[1], normals[2]);
        return vec4(normals[a], 0.0);
    }
    if (kind == QUERY_TEXCOORD || kind == QUERY_COLOR)
    {
        SceneDrawable d = fetchDrawable(int(query.w));
        if (kind == QUERY_TEXCOORD) return vec4(fetchTexCoord(d, index, a), 0.0, 0.0);
        return fetchVertexColor(d, index, a);
    }
    if (kind == QUERY_DRAWABLE) return answerDrawable(fetchDrawable(index), a);
    if (kind == QUERY_MATERIAL) return answerMaterial(fetchMaterial(index), a);
    if (kind == QUERY_LIGHT) return answerLight(fetchLight(index), a);
    if (kind == QUERY_TEXTURE) return answerTexture(index, a);
    if (kind == QUERY_SAMPLE) return sampleSceneTexture(index, query.zw);
    if (kind == QUERY_COUNTS) return answerCounts(a);
    if (kind == QUERY_TRIANGLE_TEXCOORDS)
    {
        SceneDrawable d = fetchDrawable(int(query.w));
        vec2 texCoords[3];
        fetchTriangleTexCoords(d, index, texCoords[0], texCoords[1], texCoords[2]);
        return vec4(texCoords[a], 0.0, 0.0);
    }
    return vec4(-12345.0);
}

void main()
{
    int i = int(gl_FragCoord.y) * imageWidth + int(gl_FragCoord.x);
    gl_FragColor = i < queryCount ? answer(texelFetch(queries, i)) : vec4(-1.0);
}
