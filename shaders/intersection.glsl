// intersection.glsl: the ray/triangle tests and the bounding-sphere cull.
//
// Five tests, chosen by the tracer (scene_trace.glsl, intersectTriangle) from a uniform:
//   intersectBarycentric     plane, then Ericson's barycentric inside test (the 2013 design)
//   intersectGeometric       plane, then the inside-outside test with edge cross products
//   intersectMollerTrumbore  Moller & Trumbore 1997: barycentrics and t by Cramer's rule
//   intersectWatertight      Woop, Benthin & Wald, JCGT 2013: sheared 2D edge functions
//   intersectBaldwinWeber    Baldwin & Weber, JCGT 2016: one precomputed affine transform
// The first four take the vertices a, b, c; intersectBaldwinWeber takes the three rows that
// plugin/pack/BaldwinWeberTransform.cpp precomputes per triangle.
//
// The contract, common to all five:
// - A hit lies in the open interval 0 < t < tMax along origin + t * direction. tMax is the
//   closest hit found so far, so a farther triangle is rejected as early as possible; t > 0
//   means a surface through the origin itself is not hit (the self-intersection offset of
//   reflectRay moves the origin off the surface it leaves).
// - Two-sided: a hit on either face counts. GL draws both faces unless culling is enabled
//   (which OSG does not do by default), and a mirror must show what the rasterizer shows
//   (docs/shading-model.md §7); the caller tells the faces apart with the geometric normal.
//   Only rays parallel to the triangle's plane (and degenerate triangles) are rejected.
// - Any direction length: t is the parameter of origin + t * direction, not a distance. Inside
//   an instance the tracer passes the world ray taken into the stored frame, whose direction is
//   not unit (scene_layout.glsl, osgrt_instances), so every test solves for the parameter and
//   none normalises the direction.
// - Outputs: t and st = (s, t), the barycentric weights of b and c; the point is
//   (1 - s - t) a + s b + t c. The outputs are unspecified when the test returns false.
// - Edges and vertices are inclusive (weights >= 0, s + t <= 1), so a ray through an edge
//   shared by two triangles hits at least one of them (docs/shading-model.md §6). For the
//   plane-based tests and Moller-Trumbore this holds up to float rounding: the two triangles
//   evaluate the edge with different arithmetic, and a ray within rounding of the edge can
//   miss both. intersectWatertight evaluates a shared edge bit-identically (negated) from both
//   sides, so no ray passes between two triangles that share an edge.

/// Plane step of the barycentric and geometric tests: the ray meets the plane of the triangle
/// (point a, normal n = (b - a) x (c - a)) at l = ((a - o) . n) / (d . n).
bool osgrt_rayPlane(vec3 origin, vec3 direction, vec3 a, vec3 normal, float tMax, out float l)
{
    float denominator = dot(direction, normal);
    l = 0.0;
    if (denominator == 0.0) return false;
    l = dot(a - origin, normal) / denominator;
    return l > 0.0 && l < tMax;
}

/// Barycentric inside test after Ericson, Real-Time Collision Detection §3.4, with u = b - a,
/// v = c - a, w = P - a (the thesis printed the t formula under the name s; this is the
/// corrected pair).
bool intersectBarycentric(vec3 origin, vec3 direction, vec3 a, vec3 b, vec3 c, float tMax,
                          out float l, out vec2 st)
{
    st = vec2(0.0);
    vec3 u = b - a;
    vec3 v = c - a;
    if (!osgrt_rayPlane(origin, direction, a, cross(u, v), tMax, l)) return false;
    vec3 w = origin + l * direction - a;
    float uu = dot(u, u);
    float uv = dot(u, v);
    float vv = dot(v, v);
    float wu = dot(w, u);
    float wv = dot(w, v);
    float denominator = uv * uv - uu * vv;
    if (denominator == 0.0) return false;
    float s = (uv * wv - vv * wu) / denominator;
    float t = (uv * wu - uu * wv) / denominator;
    st = vec2(s, t);
    return s >= 0.0 && t >= 0.0 && s + t <= 1.0;
}

/// Geometric (inside-outside) test: P is inside when, for every edge, (edge x (P - edge start))
/// points the same way as the normal; it exits at the first edge that fails. The three edge
/// products divided by |n|^2 are the barycentric weights of the opposite vertices, so the
/// interpolation weights come for free.
bool intersectGeometric(vec3 origin, vec3 direction, vec3 a, vec3 b, vec3 c, float tMax,
                        out float l, out vec2 st)
{
    st = vec2(0.0);
    vec3 normal = cross(b - a, c - a);
    if (!osgrt_rayPlane(origin, direction, a, normal, tMax, l)) return false;
    vec3 p = origin + l * direction;
    float weightC = dot(cross(b - a, p - a), normal);
    if (weightC < 0.0) return false;
    float weightA = dot(cross(c - b, p - b), normal);
    if (weightA < 0.0) return false;
    float weightB = dot(cross(a - c, p - c), normal);
    if (weightB < 0.0) return false;
    float area = dot(normal, normal);
    st = vec2(weightB, weightC) / area;
    return true;
}

/// Moller & Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection" (JGT 1997), the
/// two-sided variant: solves o + t d = a + s (b - a) + t' (c - a) by Cramer's rule with the
/// triple products sharing the cross products p and q. The paper rejects |det| < EPSILON; an
/// absolute epsilon depends on the scene's scale (it would drop small triangles), so only
/// det = 0 (ray parallel to the plane) is rejected, as the plane-based tests do.
bool intersectMollerTrumbore(vec3 origin, vec3 direction, vec3 a, vec3 b, vec3 c, float tMax,
                             out float t, out vec2 st)
{
    t = 0.0;
    st = vec2(0.0);
    vec3 edge1 = b - a;
    vec3 edge2 = c - a;
    vec3 p = cross(direction, edge2);
    float det = dot(edge1, p);
    if (det == 0.0) return false;
    float inverseDet = 1.0 / det;
    vec3 fromA = origin - a;
    float s = dot(fromA, p) * inverseDet;
    if (s < 0.0 || s > 1.0) return false;
    vec3 q = cross(fromA, edge1);
    float r = dot(direction, q) * inverseDet;
    if (r < 0.0 || s + r > 1.0) return false;
    t = dot(edge2, q) * inverseDet;
    st = vec2(s, r);
    return t > 0.0 && t < tMax;
}

/// The 2D edge function p.x q.y - p.y q.x of two sheared vertices, evaluated with the operands
/// in a fixed order (lexicographic on the coordinates) and negated when swapped. The triangle
/// on the other side of a shared edge evaluates it as (q, p); the fixed order makes that the
/// same float expression on the same inputs, so the two results are exact negatives even when
/// the compiler contracts a product and the subtraction into an FMA (which GLSL 3.30 allows and
/// cannot forbid: `precise` is GLSL 4.00). Without the order, an FMA rounds the two sides
/// differently and both can come out negative: a hole.
float osgrt_edgeFunction(vec2 p, vec2 q)
{
    bool swapped = p.x > q.x || (p.x == q.x && p.y > q.y);
    vec2 first = swapped ? q : p;
    vec2 second = swapped ? p : q;
    float value = first.x * second.y - first.y * second.x;
    return swapped ? -value : value;
}

/// A vertex relative to the ray origin, permuted so that the ray runs along +z (kz is the
/// direction's largest axis) and sheared so that it becomes the z axis: x and y are the 2D
/// coordinates of the edge test, z is the distance along the ray scaled by 1 / d[kz].
vec3 osgrt_shearVertex(vec3 vertex, vec3 origin, int kx, int ky, int kz, vec3 shear)
{
    vec3 relative = vertex - origin;
    return vec3(relative[kx] - shear.x * relative[kz], relative[ky] - shear.y * relative[kz],
                shear.z * relative[kz]);
}

/// Woop, Benthin & Wald, "Watertight Ray/Triangle Intersection" (JCGT 2(1), 2013): per ray, the
/// axis kz of the direction's largest component, kx and ky after it (swapped when d[kz] < 0, to
/// keep the winding), and the shear (d[kx] / d[kz], d[ky] / d[kz], 1 / d[kz]); the vertices are
/// transformed into that ray space, where the ray is the z axis, and the 2D edge functions
/// U, V, W (the unnormalised barycentrics of a, b, c) decide the hit.
///
/// Two-sided, with the paper's conservative rule: reject only when the edge functions have
/// differing signs; an edge function of exactly 0 (the ray through that edge or a vertex) is
/// accepted with either sign. The paper recomputes such an edge function in double to get its
/// exact sign; this shader must compile as GLSL 3.30 on contexts without fp64 (doubles are
/// GL 4.0 / ARB_gpu_shader_fp64), so it stays in float: a ray exactly through a shared edge
/// hits both triangles (at the same t, up to rounding; the tracer keeps the first), which is
/// still watertight because osgrt_edgeFunction gives the two triangles exactly negated values
/// for their shared edge. A U, V or W that rounds to 0 although its exact value is not is
/// accepted too, so a hit may be reported up to one rounding outside an edge, never inside a
/// gap.
bool intersectWatertight(vec3 origin, vec3 direction, vec3 a, vec3 b, vec3 c, float tMax,
                         out float t, out vec2 st)
{
    t = 0.0;
    st = vec2(0.0);
    vec3 magnitude = abs(direction);
    int kz = magnitude.x > magnitude.y ? (magnitude.x > magnitude.z ? 0 : 2)
                                       : (magnitude.y > magnitude.z ? 1 : 2);
    int kx = kz == 2 ? 0 : kz + 1;
    int ky = kx == 2 ? 0 : kx + 1;
    if (direction[kz] < 0.0)
    {
        int swap = kx;
        kx = ky;
        ky = swap;
    }
    vec3 shear = vec3(direction[kx], direction[ky], 1.0) / direction[kz];

    vec3 sheared0 = osgrt_shearVertex(a, origin, kx, ky, kz, shear);
    vec3 sheared1 = osgrt_shearVertex(b, origin, kx, ky, kz, shear);
    vec3 sheared2 = osgrt_shearVertex(c, origin, kx, ky, kz, shear);
    float u = osgrt_edgeFunction(sheared2.xy, sheared1.xy);
    float v = osgrt_edgeFunction(sheared0.xy, sheared2.xy);
    float w = osgrt_edgeFunction(sheared1.xy, sheared0.xy);
    if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) return false;
    float det = u + v + w;
    if (det == 0.0) return false;
    float scaledT = u * sheared0.z + v * sheared1.z + w * sheared2.z;
    float inverseDet = 1.0 / det;
    t = scaledT * inverseDet;
    st = vec2(v, w) * inverseDet;
    return t > 0.0 && t < tMax;
}

/// Baldwin & Weber, "Fast Ray-Triangle Intersections by Coordinate Transformation" (JCGT 5(3),
/// 2016), the 12-float variant. row0..row2 are the affine map M (world -> triangle space) that
/// sends a to the origin, b to (1, 0, 0), c to (0, 1, 0) and the normal n = (b - a) x (c - a)
/// to (0, 0, 1): M = [b - a, c - a, n]^-1 with translation -M a, precomputed in double on the
/// CPU (plugin/pack/BaldwinWeberTransform.h). Triangle space z is the signed distance to the
/// plane in units of n, so the ray meets the plane at t = -z(o) / z(d), and x, y of the hit
/// are directly the weights of b and c: one plane step and two dot products per triangle,
/// nothing recomputed from vertices. row2.xyz = n / |n|^2 keeps the orientation of n, which is
/// how the tracer gets the geometric normal from the rows alone.
///
/// Edges are inclusive; each triangle has its own rounded matrix, so two triangles sharing an
/// edge evaluate it with different arithmetic and a ray within rounding of the edge can miss
/// both (as for the plane-based tests).
bool intersectBaldwinWeber(vec3 origin, vec3 direction, vec4 row0, vec4 row1, vec4 row2, float tMax,
                           out float t, out vec2 st)
{
    t = 0.0;
    st = vec2(0.0);
    float directionZ = dot(row2.xyz, direction);
    if (directionZ == 0.0) return false;
    float originZ = dot(row2.xyz, origin) + row2.w;
    t = -originZ / directionZ;
    if (!(t > 0.0 && t < tMax)) return false;
    vec3 hit = origin + t * direction;
    st = vec2(dot(row0.xyz, hit) + row0.w, dot(row1.xyz, hit) + row1.w);
    return st.x >= 0.0 && st.y >= 0.0 && st.x + st.y <= 1.0;
}

/// Bounding-sphere cull (the design's): false when the ray cannot meet the sphere before tMax.
/// direction must be unit length.
bool rayMayHitSphere(vec3 origin, vec3 direction, vec3 centre, float radius, float tMax)
{
    vec3 toCentre = centre - origin;
    float along = dot(toCentre, direction);
    float centreDistance2 = dot(toCentre, toCentre);
    float radius2 = radius * radius;
    if (along < 0.0 && centreDistance2 > radius2) return false; // behind, origin outside
    float rayDistance2 = centreDistance2 - along * along;
    if (rayDistance2 > radius2) return false;
    // Nearest point of the sphere along the ray beyond the closest hit so far.
    return along - sqrt(radius2 - rayDistance2) < tMax;
}
