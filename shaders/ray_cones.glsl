// ray_cones.glsl: texture level of detail along reflection rays by ray cones (lod=cones; the
// graph sets OSGRT_LOD_CONES). Akenine-Moller et al., "Texture Level of Detail Strategies for
// Real-Time Ray Tracing", Ray Tracing Gems (2019) ch. 20, and "Improved Shader and Texture Level
// of Detail Using Ray Cones", JCGT 10(1) 2021. reference/tracer/RayCones.cpp is the same in
// double, and the two must stay alike (raytrace.ray_cones_match_reference compares them).
//
// A cone is a width (world units, across the ray at the current point) and a spread angle
// (radians; negative: converging). For a mirror pixel (raytrace.frag.glsl, osgrt_mirrorPixelCone):
//   spread0 = (|d(dir)/dx| + |d(dir)/dy|) / 2   the angle between neighbouring pixels' view rays
//                                               (dir: the unit view ray; screen derivatives)
//   width0  = spread0 * |P - eye|               width 0 at the eye, the pixel's width at P
//   beta0   = 2 sqrt(|dN/dx|^2 + |dN/dy|^2) sign(dN/dx . dP/dx + dN/dy . dP/dy)
//             (RTG eq. 32: N the unit shading normal turned to the viewer, P the position; 0 for
//             flat-shaded mirrors), and the reflected cone leaves with spread0 + beta0.
// Along a reflected ray to a hit at distance t: width += spread * t. At the hit:
//   lod = 0.5 log2(texelArea / worldArea) + log2(|width|) - log2(|d . n_g|)
//   (RTG eq. 34: texelArea = w h |(t1 - t0) x (t2 - t0)| of the hit triangle's texcoords on
//   level 0, worldArea = |(p1 - p0) x (p2 - p0)| of its world vertices, n_g its geometric normal,
//   both computed at hit time from the packed triangle), and sampleSceneTextureLod samples with
//   GL's filters (scene_layout.glsl).
// At a reflective hit the spread changes by the surface's curvature (JCGT 2021 eq. for
// isotropic curvature, fast form): beta = 2 k |width| / |d . n_g|, k the triangle's curvature
// estimated from its interpolated normals: the mean over its three edges of
// (n_j - n_i) . (p_j - p_i) / |p_j - p_i|^2, normals unit and turned to the side the ray
// arrives from (convex: k > 0, the cone widens; concave: k < 0; flat or flat-shaded: 0).
// The Baldwin-Weber layout holds no vertices: there the hit's lod is -1 (level 0 with the
// magnification filter, as lod=off) and k = 0.
#include "scene_layout.glsl"

struct RayCone
{
    float width;
    float spread;
};

/// The cone leaving a rasterized mirror pixel; every argument is the fragment's own, and the
/// derivatives are taken here, so it must be called in uniform control flow.
RayCone osgrt_mirrorPixelCone(vec3 position, vec3 eye, vec3 viewDirection, vec3 facingNormal,
                              bool curved)
{
    RayCone cone;
    float spread = 0.5 * (length(dFdx(viewDirection)) + length(dFdy(viewDirection)));
    vec3 dndx = dFdx(facingNormal), dndy = dFdy(facingNormal);
    vec3 dpdx = dFdx(position), dpdy = dFdy(position);
    float beta = 2.0 * sqrt(dot(dndx, dndx) + dot(dndy, dndy)) *
                 sign(dot(dndx, dpdx) + dot(dndy, dpdy));
    cone.width = spread * length(position - eye);
    cone.spread = spread + (curved ? beta : 0.0);
    return cone;
}

/// The world vertices of the hit triangle as its instance places it.
void osgrt_worldTriangle(int triangle, SceneInstance instance, out vec3 p0, out vec3 p1,
                         out vec3 p2)
{
    SceneTriangle stored = fetchTriangle(triangle);
    p0 = instancePointToWorld(instance, stored.position0);
    p1 = instancePointToWorld(instance, stored.position1);
    p2 = instancePointToWorld(instance, stored.position2);
}

/// True when a level of detail can change what `texture` returns: it has levels, or its
/// minification filter is not its magnification filter. A LINEAR/LINEAR texture (the bundled
/// scenes') reads level 0 bilinearly at any lod, so its hits skip the computation.
bool osgrt_lodMatters(SceneTexture texture)
{
    return texture.levelCount > 1 || texture.minFilter != texture.magFilter;
}

/// RTG eq. 34 at a hit of `drawable`, textured with `texture`, with cone width `width`; -1
/// (magnification) where the layout holds no vertices.
float osgrt_coneTextureLod(int triangle, SceneDrawable drawable, SceneTexture texture,
                           SceneInstance instance, vec3 direction, vec3 geometricNormal,
                           float width)
{
    if (osgrt_baldwinWeberLayout()) return -1.0;
    vec3 p0, p1, p2;
    osgrt_worldTriangle(triangle, instance, p0, p1, p2);
    vec2 t0, t1, t2;
    fetchTriangleTexCoords(drawable, triangle, t0, t1, t2);
    vec2 a = t1 - t0, b = t2 - t0;
    float texelArea = float(texture.width) * float(texture.height) * abs(a.x * b.y - b.x * a.y);
    float worldArea = length(cross(p1 - p0, p2 - p0));
    float cosine = abs(dot(direction, geometricNormal));
    // log2 of 0 is undefined in GLSL: the smallest normal float stands in (lod -> -inf or +inf).
    const float tiny = 1.17549435e-38;
    return 0.5 * log2(max(texelArea, tiny) / max(worldArea, tiny)) + log2(max(abs(width), tiny)) -
           log2(max(cosine, tiny));
}

/// The spread a reflection at the hit adds (see the top), 0 where the layout holds no vertices.
float osgrt_coneCurvatureSpread(int triangle, SceneInstance instance, vec3 direction,
                                vec3 geometricNormal, bool frontFacing, float width)
{
    if (osgrt_baldwinWeberLayout()) return 0.0;
    vec3 p[3];
    osgrt_worldTriangle(triangle, instance, p[0], p[1], p[2]);
    vec3 stored0, stored1, stored2;
    fetchVertexNormals(triangle, stored0, stored1, stored2);
    vec3 n[3];
    n[0] = instanceNormalToWorld(instance, stored0);
    n[1] = instanceNormalToWorld(instance, stored1);
    n[2] = instanceNormalToWorld(instance, stored2);
    float side = frontFacing ? 1.0 : -1.0;
    for (int i = 0; i < 3; ++i)
        n[i] = dot(n[i], n[i]) > 0.0 ? side * normalize(n[i]) : side * geometricNormal;
    float k = 0.0;
    for (int i = 0; i < 3; ++i)
    {
        int j = i == 2 ? 0 : i + 1;
        vec3 edge = p[j] - p[i];
        float length2 = dot(edge, edge);
        if (length2 > 0.0) k += dot(n[j] - n[i], edge) / length2;
    }
    k /= 3.0;
    return 2.0 * k * abs(width) / max(abs(dot(direction, geometricNormal)), 1.0e-5);
}
