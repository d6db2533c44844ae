#ifndef OSGRT_REFERENCE_RAYCONES_H
#define OSGRT_REFERENCE_RAYCONES_H

#include "Ray.h"
#include "SurfacePoint.h"
#include "TextureSampler.h"
#include "TraceScene.h"
#include "ViewerCamera.h"

#include "collect/CollectedScene.h"

namespace osgrt::reference
{

/// lod=cones in double: the ray cones of shaders/ray_cones.glsl (Akenine-Moller et al., Ray
/// Tracing Gems 2019 ch. 20; JCGT 2021), with the same formulas, documented there. The GL side
/// takes the mirror pixel's derivatives from the 2 x 2 quad; here they are forward differences
/// to the neighbouring pixels' primary rays, met on the plane of the same triangle (which is what
/// the rasterizer's interpolation extrapolates across a quad).
struct RayCone
{
    double width = 0.0;
    double spread = 0.0;
};

/// The cone that leaves the reflective point `point` of `drawable` seen through pixel (column,
/// row) by the primary ray `ray` (hit `hit`).
RayCone mirrorPixelCone(const ViewerCamera& camera, int column, int row,
                        const CollectedDrawable& drawable, const SurfaceHit& hit,
                        const SurfacePoint& point, const Ray& ray);

/// RTG eq. 34 for a cone of `width` arriving along unit `direction` at triangle `triangle` of
/// textured `drawable`, whose sampler gives level 0's size.
double coneTextureLod(const CollectedDrawable& drawable, std::uint32_t triangle,
                      const TextureSampler& sampler, const osg::Vec3d& direction,
                      const osg::Vec3d& geometricNormal, double width);

/// The spread a reflection off triangle `triangle` adds: 2 k |width| / |d . n_g|, k the mean edge
/// curvature of the interpolated normals turned to the arriving side.
double coneCurvatureSpread(const CollectedDrawable& drawable, std::uint32_t triangle,
                           const osg::Vec3d& direction, const SurfacePoint& point, double width);

} // namespace osgrt::reference

#endif
