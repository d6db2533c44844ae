#ifndef OSGRT_GRAPH_RAYEPSILON_H
#define OSGRT_GRAPH_RAYEPSILON_H

#include "collect/CollectedScene.h"

namespace osgrt
{

/// docs/shading-model.md §5.2: 2^-16 times the largest |x|, |y| or |z| of any world vertex (the
/// reference uses the same number, so both make the same self-intersection decisions).
double rayEpsilon(const CollectedScene& scene);

} // namespace osgrt

#endif
