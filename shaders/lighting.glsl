// lighting.glsl: docs/shading-model.md §4 (per-fragment fixed-function lighting, ColorMaterial
// and unit-0 TexEnv) for one surface point, in the rebased world frame of scene_layout.glsl.
// Used for rasterized fragments (pass 2) and for points that reflection rays reach.
#include "scene_layout.glsl"
// The scene's features (graph/SceneFeatureDefines.h, options/OptionValues.def scene-features):
// the graph compiles this program for what the packed scene has, so code for a feature no
// drawable or light has is left out; disable=scene-features sets OSGRT_DISABLE_SCENE_FEATURES
// instead and the general program tests everything at run time.
#pragma import_defines(OSGRT_DISABLE_SCENE_FEATURES, OSGRT_SCENE_LIGHT_COUNT)
#pragma import_defines(OSGRT_SCENE_HAS_TEXTURES, OSGRT_SCENE_HAS_VERTEX_COLORS)
#pragma import_defines(OSGRT_SCENE_HAS_SPOT_LIGHTS)
// lod=cones: textures are sampled at the point's textureLod (ray_cones.glsl).
#pragma import_defines(OSGRT_LOD_CONES)

/// Eye space to the rebased world frame, composed in double on the CPU every frame
/// (graph/RebasedViewCallback). Not OSG's float osg_ViewMatrixInverse minus osgrt_sceneOrigin:
/// far from the origin that difference of two large floats loses the eye's position.
uniform mat4 osgrt_rebasedInverseViewMatrix;

/// One point to shade: what §3 interpolates, in the rebased world frame.
struct SurfacePoint
{
    int drawable;
    vec3 position;
    /// Unit interpolated normal n_s, not yet turned to the viewer.
    vec3 shadingNormal;
    /// GL's facing decision (gl_FrontFacing, or n_g . d < 0 for a ray).
    bool frontFacing;
    bool hasColor;
    vec4 color;
    vec2 texCoord;
    /// lod=cones only: GL's lambda for the texture lookup (<= 0: level 0 magnified, which the
    /// rasterized point of pass 2 always uses, as lod=off does everywhere).
    float textureLod;
};

/// The eye in the rebased frame.
vec3 osgrt_eyePosition()
{
    return osgrt_rebasedInverseViewMatrix[3].xyz;
}

/// An eye-space direction in world space (the view matrix is rigid, §2).
vec3 osgrt_eyeToWorldDirection(vec3 direction)
{
    return mat3(osgrt_rebasedInverseViewMatrix) * direction;
}

/// §2: eye-relative lights (the headlight, ABSOLUTE_RF) are placed with the inverse view.
vec4 osgrt_worldLightPosition(SceneLight light)
{
    if (!light.eyeRelative) return light.position;
    if (light.position.w == 0.0)
        return vec4(normalize(osgrt_eyeToWorldDirection(light.position.xyz)), 0.0);
    return vec4((osgrt_rebasedInverseViewMatrix * vec4(light.position.xyz, 1.0)).xyz, 1.0);
}

vec3 osgrt_worldSpotDirection(SceneLight light)
{
    return light.eyeRelative ? osgrt_eyeToWorldDirection(light.spotDirection)
                             : light.spotDirection;
}

/// §4.1: the current colour, the vertex colour or what Material::apply passes to glColor.
vec4 osgrt_currentColor(SceneMaterial material, SurfacePoint point)
{
#if defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_VERTEX_COLORS)
    if (point.hasColor) return point.color;
#endif
    if (material.colorMode == OSGRT_GL_AMBIENT) return material.ambient;
    if (material.colorMode == OSGRT_GL_SPECULAR) return material.specular;
    if (material.colorMode == OSGRT_GL_EMISSION) return material.emission;
    return material.diffuse;
}

/// GL's pow with 0^0 = 1 (GLSL leaves pow(0, 0) undefined).
float osgrt_power(float base, float exponent)
{
    return exponent == 0.0 ? 1.0 : pow(base, exponent);
}

/// §4.2, with the ColorMaterial substitution of §4.1. viewer is VP_e (unit, towards the viewer).
vec4 osgrt_litColor(SceneDrawable drawable, SceneMaterial material, SurfacePoint point,
                    vec4 current, vec3 viewer)
{
    vec4 emission = material.emission;
    vec4 ambient = material.ambient;
    vec4 diffuse = material.diffuse;
    vec4 specular = material.specular;
    int mode = material.colorMode;
    if (mode == OSGRT_GL_AMBIENT_AND_DIFFUSE || mode == OSGRT_GL_AMBIENT) ambient = current;
    if (mode == OSGRT_GL_AMBIENT_AND_DIFFUSE || mode == OSGRT_GL_DIFFUSE) diffuse = current;
    if (mode == OSGRT_GL_SPECULAR) specular = current;
    if (mode == OSGRT_GL_EMISSION) emission = current;
    float shininess = clamp(material.shininess, 0.0, 128.0);

    // Two-sided lighting turns the normal on back faces (front material kept, §4.2 and §9).
    bool twoSided = (drawable.flags & OSGRT_DRAWABLE_FLAG_TWO_SIDED) != 0;
    vec3 normal = (twoSided && !point.frontFacing) ? -point.shadingNormal : point.shadingNormal;

    vec3 color = emission.rgb + ambient.rgb * drawable.lightModelAmbient.rgb;
    // A compile-time bound lets the compiler unroll the loop (and drop it without lights).
#ifdef OSGRT_SCENE_LIGHT_COUNT
    for (int i = 0; i < OSGRT_SCENE_LIGHT_COUNT; ++i)
#else
    for (int i = 0; i < osgrt_lightCount; ++i)
#endif
    {
        SceneLight light = fetchLight(i);
        vec4 position = osgrt_worldLightPosition(light);
        vec3 toLight;
        float attenuation = 1.0;
        if (position.w == 0.0)
            toLight = normalize(position.xyz);
        else
        {
            vec3 offset = position.xyz - point.position;
            float distance = length(offset);
            toLight = offset / distance;
            attenuation = 1.0 / (light.constantAttenuation + light.linearAttenuation * distance +
                                 light.quadraticAttenuation * distance * distance);
        }
        float spot = 1.0;
#if defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_SPOT_LIGHTS)
        if (light.spotCutoff != 180.0)
        {
            float cosine = dot(-toLight, osgrt_worldSpotDirection(light));
            spot = cosine >= cos(radians(light.spotCutoff))
                       ? osgrt_power(max(cosine, 0.0), light.spotExponent)
                       : 0.0;
        }
#endif
        float lambert = dot(normal, toLight);
        vec3 halfway = normalize(toLight + viewer);
        float highlight =
            lambert > 0.0 ? osgrt_power(max(dot(normal, halfway), 0.0), shininess) : 0.0;
        color += attenuation * spot *
                 (ambient.rgb * light.ambient.rgb + max(lambert, 0.0) * diffuse.rgb * light.diffuse.rgb +
                  highlight * specular.rgb * light.specular.rgb);
    }
    // §4.2: GL clamps the lit colour (the float framebuffer would not).
    return vec4(clamp(color, 0.0, 1.0), diffuse.a);
}

/// §4.4 TexEnv with the RGBA rows of the table: the packed texels are RGBA8 expansions and the
/// layout records no base format, so RGB/luminance textures use the RGBA rows (same RGB result
/// except for DECAL on luminance; alpha differs for REPLACE on formats without alpha).
vec4 osgrt_applyTexEnv(int mode, vec4 fragment, vec4 texel, vec4 envColor)
{
    vec4 result;
    if (mode == OSGRT_GL_REPLACE)
        result = texel;
    else if (mode == OSGRT_GL_DECAL)
        result = vec4(mix(fragment.rgb, texel.rgb, texel.a), fragment.a);
    else if (mode == OSGRT_GL_BLEND)
        result = vec4(mix(fragment.rgb, envColor.rgb, texel.rgb), fragment.a * texel.a);
    else if (mode == OSGRT_GL_ADD)
        result = vec4(fragment.rgb + texel.rgb, fragment.a * texel.a);
    else // GL_MODULATE
        result = fragment * texel;
    return clamp(result, 0.0, 1.0);
}

/// shade(point, V) of §4: lit or unlit colour, then unit-0 texture.
vec4 shadeSurface(SurfacePoint point, vec3 viewer)
{
    SceneDrawable drawable = fetchDrawable(point.drawable);
    SceneMaterial material = fetchMaterial(drawable.materialIndex);
    vec4 current = osgrt_currentColor(material, point);
    vec4 color = (drawable.flags & OSGRT_DRAWABLE_FLAG_LIGHTING) != 0
                     ? osgrt_litColor(drawable, material, point, current, viewer)
                     : clamp(current, 0.0, 1.0);
#if defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_TEXTURES)
    if (drawable.textureIndex >= 0)
    {
#ifdef OSGRT_LOD_CONES
        vec4 texel = sampleSceneTextureLod(drawable.textureIndex, point.texCoord, point.textureLod);
#else
        vec4 texel = sampleSceneTexture(drawable.textureIndex, point.texCoord);
#endif
        color = osgrt_applyTexEnv(material.texEnvMode, color, texel, material.texEnvColor);
    }
#endif
    return color;
}
