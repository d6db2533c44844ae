#ifndef OSGRT_REFERENCE_PATHSIGNATURE_H
#define OSGRT_REFERENCE_PATHSIGNATURE_H

#include "Ray.h"
#include "ReflectionTracer.h"
#include "TraceScene.h"

#include <vector>

namespace osgrt::reference
{

/// The drawables a primary ray meets along the path trace() follows: the primary hit, then the
/// hit of each reflection ray while the surface reflects and the depth allows (the same rule as
/// ReflectionTracer::trace and the renderer's depth 0), -1 for a miss, which ends the path. An
/// empty path: the primary ray hits nothing.
///
/// Sub-samples of one pixel with equal paths see the same surfaces through the same mirrors, so
/// what still differs between them is the shading across those surfaces (texture, lighting), not
/// a geometric edge: the "interior" of docs/texture-lod.md.
std::vector<int> pathDrawables(const TraceScene& scene, const ReflectionTracer& tracer,
                               const Ray& primary);

} // namespace osgrt::reference

#endif
