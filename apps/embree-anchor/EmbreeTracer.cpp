#include "EmbreeTracer.h"

#include "TracePasses.h"

#include <limits>

namespace osgrt::anchor
{

namespace
{

void traceRange(RTCScene scene, const std::vector<FloatRay>& rays, std::vector<AnchorHit>& hits,
                std::size_t first, std::size_t last)
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (std::size_t i = first; i < last; ++i)
    {
        RTCRayHit query;
        query.ray.org_x = rays[i].origin[0];
        query.ray.org_y = rays[i].origin[1];
        query.ray.org_z = rays[i].origin[2];
        query.ray.dir_x = rays[i].direction[0];
        query.ray.dir_y = rays[i].direction[1];
        query.ray.dir_z = rays[i].direction[2];
        query.ray.tnear = 0.0f;
        query.ray.tfar = std::numeric_limits<float>::infinity();
        query.ray.time = 0.0f;
        query.ray.mask = 0xFFFFFFFFu;
        query.ray.id = 0;
        query.ray.flags = 0;
        query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        query.hit.primID = RTC_INVALID_GEOMETRY_ID;
        query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &query);
        AnchorHit& hit = hits[i];
        if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        {
            hit = AnchorHit();
            continue;
        }
        hit.drawable = std::int32_t(query.hit.geomID);
        hit.triangle = std::int32_t(query.hit.primID);
        hit.t = query.ray.tfar;
    }
}

} // namespace

AnchorTraceResult traceFirstHits(const EmbreeScene& scene, const std::vector<AnchorRay>& rays,
                                 unsigned threads, double minSeconds)
{
    AnchorTraceResult result;
    result.hits.assign(rays.size(), AnchorHit());
    const std::vector<FloatRay> local =
        scene.valid() ? toFloatRays(scene, rays) : std::vector<FloatRay>();
    runTimedPasses(local.size(), chunkRays, local.size(), threads, minSeconds, result,
                   [&](std::size_t first, std::size_t last)
                   { traceRange(scene.handle(), local, result.hits, first, last); });
    return result;
}

} // namespace osgrt::anchor
