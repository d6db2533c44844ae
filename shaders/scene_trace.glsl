// scene_trace.glsl: closest hit over the packed scene and the reflection loop of
// docs/shading-model.md §5 (trace, reflect, self-intersection offset).
#include "intersection.glsl"
#include "lighting.glsl"
#include "ray_cones.glsl"
#include "ray_offset.glsl"
#include "scene_layout.glsl"
#include "shared_values.glsl"
#include "traversal_counters.glsl"
// The scene's features, as in lighting.glsl: a hit fetches no colours or texcoords in a scene
// that has none.
#pragma import_defines(OSGRT_DISABLE_SCENE_FEATURES)
#pragma import_defines(OSGRT_SCENE_HAS_TEXTURES, OSGRT_SCENE_HAS_VERTEX_COLORS)
// lod=cones: the bounce loop carries a ray cone (ray_cones.glsl).
#pragma import_defines(OSGRT_LOD_CONES)

/// Bounce limit (docs/shading-model.md §5 maxDepth; 0 = no reflections). At most
/// OSGRT_MAX_BOUNCES, the loop bound GLSL needs to be constant.
uniform int osgrt_maxDepth;
/// The ray/triangle test, an OSGRT_METHOD_* code (shared_values.glsl). The vertex tests are
/// switchable at run time; Baldwin-Weber needs the scene packed with its rows, so the layout
/// uniform osgrt_triangleLayout, not this one, selects it (see intersectTriangle).
uniform int osgrt_intersectionMethod;
/// An OSGRT_ACCELERATION_* code: the two-level BVH (bvh_traverse.glsl) or every drawable whose
/// bounding sphere the ray can reach, all its triangles (switchable at run time).
uniform int osgrt_accelerationStructure;
/// What a ray that hits nothing returns: the camera's clear colour.
uniform vec4 osgrt_backgroundColor;

struct RayHit
{
    float t;
    int triangle;
    /// The drawable (instance) whose copy of the triangle was hit.
    int drawable;
    /// Weights of vertices 1 and 2 (intersection.glsl).
    vec2 st;
};

/// The one ray/triangle entry point of the tracer: triangle `index` of the packed scene with the
/// selected test, under intersection.glsl's contract (0 < t < tMax, either face, st = weights of
/// vertices 1 and 2, any direction length: inside an instance origin and direction are in the
/// stored frame and the direction is not unit, t stays the world ray's parameter). A scene packed
/// with Baldwin-Weber rows holds no vertices, so its layout alone decides the test; otherwise the
/// method uniform picks one of the four vertex tests.
bool intersectTriangle(vec3 origin, vec3 direction, int index, float tMax, out float t, out vec2 st)
{
    if (osgrt_baldwinWeberLayout())
    {
        vec4 row0, row1, row2;
        fetchBaldwinWeberRows(index, row0, row1, row2);
        return intersectBaldwinWeber(origin, direction, row0, row1, row2, tMax, t, st);
    }
    SceneTriangle triangle = fetchTriangle(index);
    if (osgrt_intersectionMethod == OSGRT_METHOD_WATERTIGHT)
        return intersectWatertight(origin, direction, triangle.position0, triangle.position1,
                                   triangle.position2, tMax, t, st);
    if (osgrt_intersectionMethod == OSGRT_METHOD_MOLLER_TRUMBORE)
        return intersectMollerTrumbore(origin, direction, triangle.position0, triangle.position1,
                                       triangle.position2, tMax, t, st);
    if (osgrt_intersectionMethod == OSGRT_METHOD_GEOMETRIC)
        return intersectGeometric(origin, direction, triangle.position0, triangle.position1,
                                  triangle.position2, tMax, t, st);
    return intersectBarycentric(origin, direction, triangle.position0, triangle.position1,
                                triangle.position2, tMax, t, st);
}

/// The triangle loop of both acceleration structures: tests triangles first .. first + count - 1
/// of drawable instance `drawable` with the ray (origin, direction) in its stored frame and
/// keeps in `hit` the nearest below hit.t; ties go to the lower packed triangle (strict <).
/// Returns true when one of them is nearer than hit.t was.
bool nearestInTriangles(vec3 origin, vec3 direction, int first, int count, int drawable,
                        inout RayHit hit)
{
    bool found = false;
    osgrt_countWork(osgrt_triangleTests, count);
    for (int i = first; i < first + count; ++i)
    {
        float t;
        vec2 st;
        if (intersectTriangle(origin, direction, i, hit.t, t, st))
        {
            hit.t = t;
            hit.triangle = i;
            hit.drawable = drawable;
            hit.st = st;
            found = true;
        }
    }
    return found;
}

#include "bvh_traverse.glsl"

/// Closest hit with t > 0 over every drawable whose bounding sphere the ray can reach (the
/// instance record's world sphere), each tested triangle by triangle in its stored frame; ties
/// go to the lower drawable and packed triangle (strict <). direction: unit.
bool closestHitSpheres(vec3 origin, vec3 direction, inout RayHit hit)
{
    for (int d = 0; d < osgrt_drawableCount; ++d)
    {
        osgrt_countWork(osgrt_traversalSteps, 1);
        SceneInstance instance = fetchInstance(d);
        if (!rayMayHitSphere(origin, direction, instance.sphereCentre, instance.sphereRadius,
                             hit.t))
            continue;
        // Only the triangle range: the full record costs three more fetches.
        ivec4 range =
            floatBitsToInt(osgrt_record(osgrt_drawableRecordsStart + d * OSGRT_DRAWABLE_SLOTS +
                                      OSGRT_DRAWABLE_RANGES));
        nearestInTriangles(instancePointToStored(instance, origin),
                           instanceVectorToStored(instance, direction), range.x, range.y, d, hit);
    }
    return hit.triangle >= 0;
}

/// Closest hit with t > 0 (t: distance along the unit `direction`, in world units) through the
/// structure osgrt_accelerationStructure selects. Where two surfaces meet the ray at exactly the
/// same t, which one wins depends on the structure's visiting order.
bool closestHit(vec3 origin, vec3 direction, out RayHit hit)
{
    hit.t = 3.0e38;
    hit.triangle = -1;
    hit.drawable = -1;
    hit.st = vec2(0.0);
    if (osgrt_accelerationStructure == OSGRT_ACCELERATION_SPHERES)
        return closestHitSpheres(origin, direction, hit);
    return traverseBvh(origin, direction, hit);
}

/// The surface a ray hit, interpolated as §3 says; also returns the geometric normal.
SurfacePoint surfaceAtHit(RayHit hit, vec3 origin, vec3 direction, out vec3 geometricNormal)
{
    SceneDrawable drawable = fetchDrawable(hit.drawable);
    SceneInstance instance = fetchInstance(hit.drawable);
    vec3 w = vec3(1.0 - hit.st.x - hit.st.y, hit.st.x, hit.st.y);
    // The instances of one geometry share the sign of their matrices' determinant, so the
    // stored winding mapped to world is the winding collect gave every one of them.
    geometricNormal = fetchTriangleGeometricNormal(hit.triangle, instance);

    SurfacePoint point;
    point.drawable = hit.drawable;
    point.position = origin + hit.t * direction;
    vec3 normal0, normal1, normal2;
    fetchVertexNormals(hit.triangle, normal0, normal1, normal2);
    vec3 normal = instanceNormalToWorld(instance, w.x * normal0 + w.y * normal1 + w.z * normal2);
    point.shadingNormal = dot(normal, normal) > 0.0 ? normalize(normal) : geometricNormal;
    point.frontFacing = dot(geometricNormal, direction) < 0.0;
    point.hasColor = false;
    point.color = vec4(0.0);
#if defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_VERTEX_COLORS)
    point.hasColor = drawable.colorOffset >= 0;
    if (point.hasColor)
        point.color = w.x * fetchVertexColor(drawable, hit.triangle, 0) +
                      w.y * fetchVertexColor(drawable, hit.triangle, 1) +
                      w.z * fetchVertexColor(drawable, hit.triangle, 2);
#endif
    point.texCoord = vec2(0.0);
    point.textureLod = -1.0;
#if defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_TEXTURES)
    if (drawable.texCoordOffset >= 0)
        point.texCoord = w.x * fetchTexCoord(drawable, hit.triangle, 0) +
                         w.y * fetchTexCoord(drawable, hit.triangle, 1) +
                         w.z * fetchTexCoord(drawable, hit.triangle, 2);
#endif
    return point;
}

/// §5.1: the reflected direction off a point, and the §5.2 offset origin. shadingNormal and
/// geometricNormal are as stored (not turned); frontFacing is GL's decision for the point.
/// The origin moves by offsetRayOrigin (ray_offset.glsl), which scales with the point's own
/// float precision: a fixed epsilon from the world's largest coordinate skips near hits in
/// rebased scenes far from the origin (tests/intersection, self_intersection).
void reflectRay(vec3 position, vec3 direction, vec3 shadingNormal, vec3 geometricNormal,
                bool frontFacing, out vec3 newOrigin, out vec3 newDirection)
{
    vec3 facingNormal = frontFacing ? geometricNormal : -geometricNormal;
    vec3 reflectingNormal = frontFacing ? shadingNormal : -shadingNormal;
    newDirection = reflect(direction, reflectingNormal);
    // Grazing incidence on a curved mirror: the shading normal tilts past the plane.
    if (dot(newDirection, facingNormal) <= 0.0) newDirection = reflect(direction, facingNormal);
    newDirection = normalize(newDirection);
    newOrigin = offsetRayOrigin(position, facingNormal);
}

/// lod=cones: the cone of the ray traceReflection starts with (the caller sets it: the mirror
/// pixel's, osgrt_mirrorPixelCone); the loop widens it along each ray and by each mirror. A
/// program compiled for a scene without textures carries none of it.
RayCone osgrt_reflectionCone;

/// trace(ray, 1) of §5, iteratively. The recursion
///     trace_j = (1 - k_j) local_j + k_j trace_(j+1)
/// is linear, so it is accumulated front to back with the product of the coefficients seen so
/// far (`weight`): no stack of hits is needed, unlike the 2013 design, which stored up to 30 hits
/// and lit them walking back. The result is the same sum.
/// It also returns what debug_output.glsl describes: `rays`, how many rays it cast (the first
/// and one per bounce), and `firstHit`, the first ray's hit (triangle -1: it hit nothing).
vec3 traceReflection(vec3 origin, vec3 direction, out int rays, out RayHit firstHit)
{
    vec3 color = vec3(0.0);
    float weight = 1.0;
    rays = 0;
    for (int depth = 1; depth <= OSGRT_MAX_BOUNCES; ++depth)
    {
        rays = depth;
        RayHit hit;
        bool hitSomething = closestHit(origin, direction, hit);
        if (depth == 1) firstHit = hit;
        if (!hitSomething)
        {
            color += weight * osgrt_backgroundColor.rgb;
            break;
        }
        vec3 geometricNormal;
        SurfacePoint point = surfaceAtHit(hit, origin, direction, geometricNormal);
#if defined(OSGRT_LOD_CONES) && (defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_TEXTURES))
        osgrt_reflectionCone.width += osgrt_reflectionCone.spread * hit.t;
        SceneInstance hitInstance = fetchInstance(hit.drawable);
        SceneDrawable hitDrawable = fetchDrawable(hit.drawable);
        if (hitDrawable.textureIndex >= 0 && hitDrawable.texCoordOffset >= 0)
        {
            SceneTexture hitTexture = fetchTexture(hitDrawable.textureIndex);
            if (osgrt_lodMatters(hitTexture))
                point.textureLod =
                    osgrt_coneTextureLod(hit.triangle, hitDrawable, hitTexture, hitInstance,
                                         direction, geometricNormal, osgrt_reflectionCone.width);
        }
#endif
        // §4.2: a point reached by a reflection is lit for a viewer at the ray's origin.
        vec3 local = shadeSurface(point, -direction).rgb;
        float k = fetchDrawable(point.drawable).reflectionCoefficient;
        if (k > 0.0 && depth < osgrt_maxDepth)
        {
            color += weight * (1.0 - k) * local;
            weight *= k;
#if defined(OSGRT_LOD_CONES) && (defined(OSGRT_DISABLE_SCENE_FEATURES) || defined(OSGRT_SCENE_HAS_TEXTURES))
            osgrt_reflectionCone.spread += osgrt_coneCurvatureSpread(
                hit.triangle, hitInstance, direction, geometricNormal, point.frontFacing,
                osgrt_reflectionCone.width);
#endif
            reflectRay(point.position, direction, point.shadingNormal, geometricNormal,
                       point.frontFacing, origin, direction);
            continue;
        }
        color += weight * local;
        break;
    }
    return color;
}
