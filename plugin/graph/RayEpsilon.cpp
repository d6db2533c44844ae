#include "graph/RayEpsilon.h"

#include <algorithm>
#include <cmath>

namespace osgrt
{

double rayEpsilon(const CollectedScene& scene)
{
    double largest = 0.0;
    for (const CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& position : drawable.positions)
            for (int axis = 0; axis < 3; ++axis)
                largest = std::max(largest, std::fabs(position[axis]));
    return std::ldexp(largest, -16);
}

} // namespace osgrt
