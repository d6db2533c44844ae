#ifndef OSGRT_REFERENCE_REFLECTIONTRACER_H
#define OSGRT_REFERENCE_REFLECTIONTRACER_H

#include "Ray.h"
#include "RayCones.h"
#include "SurfacePoint.h"
#include "SurfaceShader.h"
#include "TraceScene.h"

#include <osg/Vec3d>
#include <osg/Vec4>

namespace osgrt::reference
{

/// trace(ray, depth) of docs/shading-model.md and the reflected-ray construction it shares with
/// the rasterized reflective fragment (depth 0).
class ReflectionTracer
{
public:
    /// maxDepth: the deepest recursion level that may still be shaded; a hit at depth d reflects
    /// only while d < maxDepth, so maxDepth = 0 gives no reflections at all.
    ReflectionTracer(const TraceScene& scene, const SurfaceShader& shader,
                     const osg::Vec4& clearColour, int maxDepth);

    /// RGB seen along `ray`, which starts at recursion level `depth` >= 1:
    ///   no hit:                          the clear colour
    ///   hit with k > 0, depth < maxDepth: (1 - k) shade(hit) + k trace(reflect(ray, hit), depth+1)
    ///   otherwise:                       shade(hit)
    /// A secondary hit is shaded with VP_e = -ray.direction: its viewer is where the ray came
    /// from.
    osg::Vec3d trace(const Ray& ray, int depth) const;
    /// The same with lod=cones: `cone` arrives at the ray's origin, widens by its spread over the
    /// hit distance, sets the hit's texture level of detail, and a reflection adds the hit
    /// triangle's curvature spread (RayCones.h).
    osg::Vec3d trace(const Ray& ray, int depth, RayCone cone) const;

    /// The ray reflected at `point`, hit by `incoming`:
    ///   n_f = geometric normal turned to the side the ray arrives from (the front normal when
    ///         point.frontFacing), n_r = the shading normal turned the same way,
    ///   r   = d - 2 (n_r . d) n_r, or d - 2 (n_f . d) n_f when that r would not leave the
    ///         surface (r . n_f <= 0: an interpolated normal tilted past the plane at grazing
    ///         incidence),
    ///   origin = point + epsilon n_f with epsilon = 2^-16 M (M: TraceScene::sceneScale).
    Ray reflectedRay(const SurfacePoint& point, const Ray& incoming) const;

    /// epsilon above.
    double offsetDistance() const { return _offset; }
    int maxDepth() const { return _maxDepth; }

private:
    osg::Vec3d trace(const Ray& ray, int depth, RayCone* cone) const;

    const TraceScene& _scene;
    const SurfaceShader& _shader;
    osg::Vec3d _clearColour;
    int _maxDepth;
    double _offset;
};

} // namespace osgrt::reference

#endif
