#ifndef OSGRT_REFERENCE_SURFACEPOINT_H
#define OSGRT_REFERENCE_SURFACEPOINT_H

#include "Ray.h"
#include "TraceScene.h"

#include "collect/CollectedScene.h"

#include <osg/Vec2d>
#include <osg/Vec3d>
#include <osg/Vec4d>

namespace osgrt::reference
{

/// What shading needs to know about a ray's hit: the point, its normals and facing, and the
/// vertex attributes interpolated there.
struct SurfacePoint
{
    osg::Vec3d position;
    /// Unit normal of the triangle's plane on its front side: normalize((b - a) x (c - a)) for
    /// the collector's counter-clockwise winding, i.e. the side GL calls front (FrontFace CCW).
    osg::Vec3d geometricNormal;
    /// Unit interpolated vertex normal, renormalised: normalize(sum w_i n_i). Not flipped; where
    /// the weighted sum vanishes (opposed vertex normals) the geometric normal stands in.
    osg::Vec3d shadingNormal;
    /// The ray arrives on the front side: geometricNormal . direction < 0. This is GL's facing
    /// decision (the sign of the triangle's window-space area) for a ray from the eye, and
    /// gl_FrontFacing's in the pass-2 fragment shader.
    bool frontFacing = true;

    /// Interpolated vertex colour, when the drawable has colours.
    bool hasColour = false;
    osg::Vec4d colour;
    /// Interpolated unit-0 texture coordinate, when the drawable is textured.
    bool hasTexCoord = false;
    osg::Vec2d texCoord;
    /// GL's level of detail for the texture lookup (TextureSampler::sample): <= 0, level 0
    /// magnified, unless the ray cones (RayCones.h) set it at a reflection ray's hit.
    double textureLod = -1.0;
};

/// Interpolates `drawable`'s attributes at `hit` with the hit's barycentric weights.
SurfacePoint describeHit(const CollectedDrawable& drawable, const SurfaceHit& hit, const Ray& ray);

} // namespace osgrt::reference

#endif
