// intersection.glsl: the two ray/triangle tests of the 2013 design and the bounding-sphere cull.
// Both tests have the same signature so the tracer can switch between them with a uniform.
//
// Plane step (shared): the ray x = o + l d meets the plane of triangle (a, b, c), normal
// n = (b - a) x (c - a), at l = ((a - o) . n) / (d . n). Unlike the design, back faces are NOT
// rejected (docs/shading-model.md §7: a mirror shows back faces as the rasterizer draws them),
// only rays parallel to the plane (d . n = 0). A hit must lie in (0, tMax): tMax is the closest
// hit found so far, so the inside test is skipped for farther planes.
//
// Outputs: l and (s, t), the weights of b and c; the point is (1 - s - t) a + s b + t c.
// Edges are inclusive (s, t >= 0, s + t <= 1) so a ray through a shared edge hits one of the
// two triangles (docs/shading-model.md §6).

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
