// debug_output.glsl: what pass 2 writes instead of the reflection when the plugin's debug=
// option is set (plugin/options/README.md), so that other tracers can be checked ray by ray
// against the GPU's. Values go unblended into the float colour buffer.
#include "scene_layout.glsl"
#include "scene_trace.glsl"

/// Position of the debug= value in allDebugOutputs() (options/RaytraceOptions.h); 0 is off.
uniform int osgrt_debugOutput;

const int OSGRT_DEBUG_OFF = 0;
const int OSGRT_DEBUG_FIRST_HIT = 1;
const int OSGRT_DEBUG_REFLECTION_ORIGIN = 2;

/// How many rays traceReflection casts from this origin: the first and one per bounce, by the
/// same continuation rule (a reflective hit below the depth limit reflects again). `firstHit` is
/// the first ray's hit, valid when `hitSomething`.
int reflectionRayCount(vec3 origin, vec3 direction, out RayHit firstHit, out bool hitSomething)
{
    hitSomething = false;
    for (int depth = 1; depth <= OSGRT_MAX_BOUNCES; ++depth)
    {
        RayHit hit;
        if (!closestHit(origin, direction, hit)) return depth;
        if (depth == 1)
        {
            firstHit = hit;
            hitSomething = true;
        }
        vec3 geometricNormal;
        SurfacePoint point = surfaceAtHit(hit, origin, direction, geometricNormal);
        if (!(fetchDrawable(point.drawable).reflectionCoefficient > 0.0 && depth < osgrt_maxDepth))
            return depth;
        reflectRay(point.position, direction, point.shadingNormal, geometricNormal,
                   point.frontFacing, origin, direction);
    }
    return OSGRT_MAX_BOUNCES;
}

/// The debug value of the reflection ray (origin, direction) leaving a mirror fragment. Alpha is
/// minus the number of rays the reflection traces: pass 1 and the clear colour never write a
/// negative alpha, so alpha < 0 marks the pixels pass 2 wrote.
///   first-hit:            drawable, triangle within the drawable (stage 1's numbering), t;
///                         -1, -1, -1 when the ray hits nothing
///   reflection-origin:    the origin in world coordinates (the rebasing undone in float)
///   reflection-direction: the unit direction
vec4 debugOutputValue(vec3 origin, vec3 direction)
{
    RayHit hit;
    bool hitSomething;
    float rays = -float(reflectionRayCount(origin, direction, hit, hitSomething));
    if (osgrt_debugOutput == OSGRT_DEBUG_REFLECTION_ORIGIN)
        return vec4(origin + osgrt_sceneOrigin, rays);
    if (osgrt_debugOutput != OSGRT_DEBUG_FIRST_HIT) return vec4(direction, rays);
    if (!hitSomething) return vec4(-1.0, -1.0, -1.0, rays);
    // The drawable is the instance hit; the BVH reordered its geometry's triangles, the source
    // index restores stage 1's numbering (instances of one geometry number them alike).
    return vec4(float(hit.drawable), float(fetchTriangleSource(hit.triangle)), hit.t, rays);
}
