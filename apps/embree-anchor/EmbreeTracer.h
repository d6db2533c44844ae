#ifndef OSGRT_ANCHOR_EMBREETRACER_H
#define OSGRT_ANCHOR_EMBREETRACER_H

#include "AnchorRays.h"
#include "EmbreeScene.h"

#include <vector>

namespace osgrt::anchor
{

/// First hits of a ray batch and how fast Embree found them.
struct AnchorTraceResult
{
    std::vector<AnchorHit> hits; ///< one per ray, in the rays' order
    unsigned threads = 0;
    /// Times the whole batch was traced: repeated until minSeconds had passed, so that small
    /// batches still give a stable rate.
    unsigned passes = 0;
    double seconds = 0.0; ///< wall clock of all passes
    double raysPerSecond = 0.0;
};

/// Traces every ray single-ray (rtcIntersect1, one ray at a time, as a renderer without ray
/// packets would) on `threads` std::threads (0: std::thread::hardware_concurrency), which take
/// chunks of the batch in turn. The rays are rebased and converted to float before the clock
/// starts, so the rate measures traversal and intersection only.
AnchorTraceResult traceFirstHits(const EmbreeScene& scene, const std::vector<AnchorRay>& rays,
                                 unsigned threads = 0, double minSeconds = 0.0);

} // namespace osgrt::anchor

#endif
