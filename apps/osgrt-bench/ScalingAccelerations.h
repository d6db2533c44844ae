#ifndef OSGRT_BENCH_SCALINGACCELERATIONS_H
#define OSGRT_BENCH_SCALINGACCELERATIONS_H

#include "pack/PackStats.h"
#include "pack/TriangleLayout.h"

#include <string>
#include <vector>

namespace osgrt::bench
{

/// One acceleration structure of the plugin as the scaling measurement sees it.
struct ScalingAcceleration
{
    std::string name;   ///< the CSV's accel column
    std::string option; ///< the raytrace option selecting it
    /// Everything the plugin uploads for this structure, per triangle.
    double (*packedBytesPerTriangle)(const PackStats& stats);
    /// The plugin's build time of this structure; -1 when it builds none.
    double (*buildMilliseconds)(const PackStats& stats);
    /// How the plugin packs the triangles under `option` (disable=shared-vertices changes it),
    /// so that the bytes come from the packing the render uses.
    TriangleLayout triangleLayout = TriangleLayout::SharedVertices;
};

/// Every structure the plugin offers, in allAccelerationStructures()' order; after bvh, bvh with
/// each tracer speed-up disabled ("bvh-without-stack-links": accel=bvh disable=stack-links).
std::vector<ScalingAcceleration> scalingAccelerations();

} // namespace osgrt::bench

#endif
