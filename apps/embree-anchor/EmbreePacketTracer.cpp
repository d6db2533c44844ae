#include "EmbreePacketTracer.h"

#include "TracePasses.h"

#include <limits>

namespace osgrt::anchor
{

namespace
{

constexpr std::size_t lanesPerPacket = RayPackets8::width;

// rtcIntersect8 wants its valid mask and ray packet 32-byte aligned.
struct alignas(32) ValidMask8
{
    int lanes[lanesPerPacket];
};

void tracePackets(RTCScene scene, const std::vector<FloatRay>& rays,
                  const std::vector<std::int32_t>& lanes, std::vector<AnchorHit>& hits,
                  std::size_t firstPacket, std::size_t lastPacket)
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (std::size_t p = firstPacket; p < lastPacket; ++p)
    {
        ValidMask8 valid;
        alignas(32) RTCRayHit8 query;
        for (std::size_t l = 0; l < lanesPerPacket; ++l)
        {
            const std::int32_t index = lanes[p * lanesPerPacket + l];
            const bool on = index >= 0 && std::size_t(index) < rays.size();
            valid.lanes[l] = on ? -1 : 0;
            const FloatRay& ray = rays[on ? std::size_t(index) : 0];
            query.ray.org_x[l] = ray.origin[0];
            query.ray.org_y[l] = ray.origin[1];
            query.ray.org_z[l] = ray.origin[2];
            query.ray.dir_x[l] = ray.direction[0];
            query.ray.dir_y[l] = ray.direction[1];
            query.ray.dir_z[l] = ray.direction[2];
            query.ray.tnear[l] = 0.0f;
            query.ray.tfar[l] = std::numeric_limits<float>::infinity();
            query.ray.time[l] = 0.0f;
            query.ray.mask[l] = 0xFFFFFFFFu;
            query.ray.id[l] = unsigned(l);
            query.ray.flags[l] = 0;
            query.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
            query.hit.primID[l] = RTC_INVALID_GEOMETRY_ID;
            query.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect8(valid.lanes, scene, &context, &query);
        for (std::size_t l = 0; l < lanesPerPacket; ++l)
        {
            if (!valid.lanes[l]) continue;
            AnchorHit& hit = hits[std::size_t(lanes[p * lanesPerPacket + l])];
            if (query.hit.geomID[l] == RTC_INVALID_GEOMETRY_ID)
            {
                hit = AnchorHit();
                continue;
            }
            hit.drawable = std::int32_t(query.hit.geomID[l]);
            hit.triangle = std::int32_t(query.hit.primID[l]);
            hit.t = query.ray.tfar[l];
        }
    }
}

} // namespace

AnchorTraceResult traceFirstHits8(const EmbreeScene& scene, const std::vector<AnchorRay>& rays,
                                  const RayPackets8& packets, unsigned threads, double minSeconds)
{
    AnchorTraceResult result;
    result.hits.assign(rays.size(), AnchorHit());
    const std::vector<FloatRay> local =
        scene.valid() ? toFloatRays(scene, rays) : std::vector<FloatRay>();
    std::size_t traced = 0;
    for (std::int32_t index : packets.lanes)
        if (index >= 0 && std::size_t(index) < local.size()) ++traced;
    runTimedPasses(traced > 0 ? packets.packetCount() : 0, chunkRays / lanesPerPacket, traced,
                   threads, minSeconds, result,
                   [&](std::size_t first, std::size_t last) {
                       tracePackets(scene.handle(), local, packets.lanes, result.hits, first, last);
                   });
    return result;
}

} // namespace osgrt::anchor
