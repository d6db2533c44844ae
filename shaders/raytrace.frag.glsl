#version 330 compatibility
// raytrace.frag.glsl: pass 2's fragment shader (docs/shading-model.md §5 and §8). It runs on the
// rasterized fragments of the drawables of the reflective graph; the primary hit is the
// fragment itself (depth 0), the reflected ray is traced through the packed scene.
#include "debug_output.glsl"
#include "lighting.glsl"
#include "scene_layout.glsl"
#include "scene_trace.glsl"
#include "shared_values.glsl"
// lod=cones: the reflection starts with this pixel's ray cone (ray_cones.glsl), in a program
// for a scene with textures.
#pragma import_defines(OSGRT_LOD_CONES)
#pragma import_defines(OSGRT_DISABLE_SCENE_FEATURES, OSGRT_SCENE_HAS_TEXTURES)

/// The render mode, an OSGRT_MODE_* code (shared_values.glsl): the two fixed-lighting modes
/// come first, so shader lighting is every code from OSGRT_MODE_SHADER_REFLECTIVE on.
uniform int osgrt_renderMode;
/// Per pass-2 copy: its index in the packed scene, whose record holds the rest (its
/// coefficient k among them: 0 for the non-reflective ones the "all" modes draw).
uniform int osgrt_drawableIndex;

in vec3 osgrt_worldPosition;
in vec3 osgrt_worldNormal;
in vec4 osgrt_vertexColor;
in vec2 osgrt_texCoord;

void main()
{
    bool shaderLighting = osgrt_renderMode >= OSGRT_MODE_SHADER_REFLECTIVE;
    SceneDrawable drawable = fetchDrawable(osgrt_drawableIndex);
    float k = drawable.reflectionCoefficient;
    bool reflects = k > 0.0 && osgrt_maxDepth >= 1;
    // Fixed lighting: pass 1 already holds the fragment's colour; without a reflection there
    // is nothing to add (fixed-all's non-reflective objects only read their coefficient).
    if (!shaderLighting && !reflects) discard;

    vec3 position = osgrt_worldPosition;
    vec3 direction = normalize(position - osgrt_eyePosition());
    // The triangle's plane from the screen-space derivatives of the position, turned to the
    // viewer: n_f of §5.1 (its sign from the derivatives is not the winding, so it is set by
    // the view direction; gl_FrontFacing is GL's exact facing decision).
    vec3 planeNormal = normalize(cross(dFdx(position), dFdy(position)));
    vec3 facingNormal = dot(planeNormal, direction) < 0.0 ? planeNormal : -planeNormal;
    vec3 geometricNormal = gl_FrontFacing ? facingNormal : -facingNormal;

    SurfacePoint point;
    point.drawable = osgrt_drawableIndex;
    point.position = position;
    bool useFlatNormal = (drawable.flags & OSGRT_DRAWABLE_FLAG_NORMALS_GENERATED) != 0 ||
                         dot(osgrt_worldNormal, osgrt_worldNormal) == 0.0;
    point.shadingNormal = useFlatNormal ? geometricNormal : normalize(osgrt_worldNormal);
    point.frontFacing = gl_FrontFacing;
    point.hasColor = drawable.colorOffset >= 0;
    point.color = osgrt_vertexColor;
    point.texCoord = osgrt_texCoord;
    point.textureLod = -1.0;
#if defined(OSGRT_LOD_CONES) && (defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_TEXTURES))
    // Before any branch that is not uniform: the cone takes screen-space derivatives.
    vec3 facingShadingNormal = gl_FrontFacing ? point.shadingNormal : -point.shadingNormal;
    osgrt_reflectionCone = osgrt_mirrorPixelCone(position, osgrt_eyePosition(), direction,
                                                 facingShadingNormal, !useFlatNormal);
#endif

    vec3 reflection = vec3(0.0);
    if (reflects)
    {
        vec3 origin;
        vec3 reflected;
        reflectRay(position, direction, point.shadingNormal, geometricNormal, gl_FrontFacing,
                   origin, reflected);
        int rays;
        RayHit firstHit;
        reflection = traceReflection(origin, reflected, rays, firstHit);
        if (osgrt_debugOutput != OSGRT_DEBUG_OFF)
        {
            gl_FragColor = debugOutputValue(origin, reflected, rays, firstHit);
            return;
        }
    }
    // Debug output describes reflection rays only; the all-object modes' other fragments keep
    // pass 1's colour.
    if (osgrt_debugOutput != OSGRT_DEBUG_OFF) discard;

    if (!shaderLighting)
    {
        // Blended over pass 1 with alpha k: (1 - k) pass1 + k trace.
        gl_FragColor = vec4(reflection, k);
        return;
    }
    // §8: pass 1's Gouraud colour must not leak in; alpha 1 replaces it through the same blend.
    // §4.2 non-local viewer for the rasterized point: eye-space +z.
    vec3 viewer = normalize(osgrt_eyeToWorldDirection(vec3(0.0, 0.0, 1.0)));
    vec3 local = shadeSurface(point, viewer).rgb;
    gl_FragColor = vec4(reflects ? mix(local, reflection, k) : local, 1.0);
}
