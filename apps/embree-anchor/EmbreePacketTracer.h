#ifndef OSGRT_ANCHOR_EMBREEPACKETTRACER_H
#define OSGRT_ANCHOR_EMBREEPACKETTRACER_H

#include "AnchorRays.h"
#include "EmbreeScene.h"
#include "EmbreeTracer.h"
#include "RayPackets.h"

#include <vector>

namespace osgrt::anchor
{

/// Traces the rays in packets of 8 (rtcIntersect8 with RTC_INTERSECT_CONTEXT_FLAG_COHERENT, as
/// a renderer tracing coherent rays together would) with the threads, chunks (1024 rays' worth
/// of packets) and minimum time of traceFirstHits, so the two rates compare. Hits are in the
/// rays' order; a ray in no packet (or a lane naming no ray) stays a miss and is not counted
/// in raysPerSecond. Whether the packets run natively: EmbreeScene::nativeRay8().
AnchorTraceResult traceFirstHits8(const EmbreeScene& scene, const std::vector<AnchorRay>& rays,
                                  const RayPackets8& packets, unsigned threads = 0,
                                  double minSeconds = 0.0);

} // namespace osgrt::anchor

#endif
