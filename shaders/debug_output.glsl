// debug_output.glsl: what pass 2 writes instead of the reflection when the plugin's debug=
// option is set (plugin/options/README.md), so that other tracers can be checked ray by ray
// against the GPU's. Values go unblended into the float colour buffer.
#include "scene_layout.glsl"
#include "scene_trace.glsl"
#include "shared_values.glsl"
#include "traversal_counters.glsl"

/// The debug= value, an OSGRT_DEBUG_* code (shared_values.glsl).
uniform int osgrt_debugOutput;

/// The debug value of the reflection ray leaving a mirror fragment from `origin`, given what
/// traceReflection (scene_trace.glsl) returned for it: the number of rays it cast and the first
/// ray's hit. Alpha is minus that number: pass 1 and the clear colour never write a negative
/// alpha, so alpha < 0 marks the pixels pass 2 wrote.
///   first-hit:            drawable, triangle within the drawable (stage 1's numbering), t;
///                         -1, -1, -1 when the ray hits nothing
///   reflection-origin:    the origin in world coordinates (the rebasing undone in float)
///   reflection-direction: the unit direction
///   traversal-counts:     traversal steps, BVH nodes fetched, ray/triangle tests, summed over
///                         all the rays (traversal_counters.glsl)
vec4 debugOutputValue(vec3 origin, vec3 direction, int rayCount, RayHit firstHit)
{
    float rays = -float(rayCount);
#ifdef OSGRT_TRAVERSAL_COUNTERS
    if (osgrt_debugOutput == OSGRT_DEBUG_TRAVERSAL_COUNTS)
        return vec4(float(osgrt_traversalSteps), float(osgrt_nodeFetches),
                    float(osgrt_triangleTests), rays);
#endif
    if (osgrt_debugOutput == OSGRT_DEBUG_REFLECTION_ORIGIN)
        return vec4(origin + osgrt_sceneOrigin, rays);
    if (osgrt_debugOutput != OSGRT_DEBUG_FIRST_HIT) return vec4(direction, rays);
    if (firstHit.triangle < 0) return vec4(-1.0, -1.0, -1.0, rays);
    // The drawable is the instance hit; the BVH reordered its geometry's triangles, the source
    // index restores stage 1's numbering (instances of one geometry number them alike).
    return vec4(float(firstHit.drawable), float(fetchTriangleSource(firstHit.triangle)),
                firstHit.t, rays);
}
