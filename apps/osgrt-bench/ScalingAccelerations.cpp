#include "ScalingAccelerations.h"

namespace osgrt::bench
{

std::vector<ScalingAcceleration> scalingAccelerations()
{
    // The plugin traces every drawable whose bounding sphere the ray can reach, all of its
    // triangles: it has no other structure and no option to choose one.
    return {{"spheres", "", [](const PackStats& stats) { return stats.totalBytesPerTriangle(); },
             [](const PackStats&) { return -1.0; }}};
}

} // namespace osgrt::bench
