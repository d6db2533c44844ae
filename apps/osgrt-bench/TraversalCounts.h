#ifndef OSGRT_BENCH_TRAVERSALCOUNTS_H
#define OSGRT_BENCH_TRAVERSALCOUNTS_H

#include "image/FloatImage.h"

#include <cstdint>
#include <string>

namespace osgrt::bench
{

/// What the reflection rays of one view cost, per ray, from the plugin's debug=traversal-counts
/// capture (shaders/traversal_counters.glsl): the timed renders carry no counters, so these
/// explain a time rather than change it.
struct TraversalCounts
{
    std::uint64_t rays = 0;           ///< all rays of the mirror pixels (first rays and bounces)
    double stepsPerRay = 0.0;         ///< iterations of the BVH walk (spheres: drawables)
    double nodeFetchesPerRay = 0.0;   ///< BVH nodes read (2 slots each)
    double triangleTestsPerRay = 0.0; ///< ray/triangle tests
};

/// Sums the capture's pixels that pass 2 wrote (alpha < 0; -alpha rays each). False (error set)
/// when no pixel was written.
bool readTraversalCounts(const reference::FloatImage& capture, TraversalCounts& counts,
                         std::string& error);

} // namespace osgrt::bench

#endif
