#include "ScalingAccelerations.h"

#include "options/RaytraceOptions.h"

namespace osgrt::bench
{
namespace
{

double perTriangle(std::size_t bytes, const PackStats& stats)
{
    return stats.triangles == 0 ? 0.0 : double(bytes) / double(stats.triangles);
}

// The plugin packs both levels of the BVH whichever structure traces; accel=spheres reads
// everything but the BVH nodes (it does read the instance records), so its bytes leave the
// nodes out: what a build with spheres alone would upload.
double spheresBytes(const PackStats& stats)
{
    const std::size_t nodes = stats.bytes(PackedBufferId::bvhNodes) +
                              std::size_t(stats.topLevelNodes) * stats.bytesPerNode;
    return perTriangle(stats.totalBytes() - nodes, stats);
}

double bvhBytes(const PackStats& stats)
{
    return perTriangle(stats.totalBytes(), stats);
}

double bvhBuild(const PackStats& stats)
{
    return stats.bvhBuildMilliseconds;
}

double noBuild(const PackStats&)
{
    return -1.0;
}

} // namespace

std::vector<ScalingAcceleration> scalingAccelerations()
{
    std::vector<ScalingAcceleration> accels;
    for (AccelerationStructure accel : allAccelerationStructures())
    {
        const std::string name = accelerationStructureName(accel);
        const bool bvh = accel == AccelerationStructure::Bvh;
        accels.push_back(
            {name, "accel=" + name, bvh ? &bvhBytes : &spheresBytes, bvh ? &bvhBuild : &noBuild});
        // The BVH once more with each speed-up compiled out, in the same run and rounds, so
        // that what each gives is a ratio measured side by side (docs/tracer-speedups.md).
        if (bvh)
            for (TracerSpeedUp speedUp : allTracerSpeedUps())
            {
                const std::string off = tracerSpeedUpName(speedUp);
                accels.push_back(
                    {name + "-without-" + off, "accel=" + name + " disable=" + off, &bvhBytes,
                     &bvhBuild,
                     triangleLayoutFor(false, speedUp == TracerSpeedUp::SharedVertices)});
            }
    }
    return accels;
}

} // namespace osgrt::bench
