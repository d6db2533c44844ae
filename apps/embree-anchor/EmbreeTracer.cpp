#include "EmbreeTracer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <thread>

namespace osgrt::anchor
{

namespace
{

struct FloatRay
{
    float origin[3];
    float direction[3];
};

// Big enough to amortise the shared counter, small enough to balance two to dozens of threads.
const std::size_t chunkRays = 1024;

void traceChunks(RTCScene scene, const std::vector<FloatRay>& rays, std::vector<AnchorHit>& hits,
                 std::atomic<std::size_t>& nextChunk)
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (;;)
    {
        const std::size_t first = nextChunk.fetch_add(chunkRays);
        if (first >= rays.size()) return;
        const std::size_t last = std::min(rays.size(), first + chunkRays);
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
}

} // namespace

AnchorTraceResult traceFirstHits(const EmbreeScene& scene, const std::vector<AnchorRay>& rays,
                                 unsigned threads, double minSeconds)
{
    AnchorTraceResult result;
    result.threads = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    result.hits.assign(rays.size(), AnchorHit());
    if (!scene.valid() || rays.empty()) return result;

    std::vector<FloatRay> local(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i)
    {
        const osg::Vec3d origin = rays[i].origin - scene.origin();
        osg::Vec3d direction = rays[i].direction;
        direction.normalize();
        for (int axis = 0; axis < 3; ++axis)
        {
            local[i].origin[axis] = float(origin[axis]);
            local[i].direction[axis] = float(direction[axis]);
        }
    }

    const auto start = std::chrono::steady_clock::now();
    do
    {
        std::atomic<std::size_t> nextChunk{0};
        std::vector<std::thread> workers;
        for (unsigned t = 0; t < result.threads; ++t)
            workers.emplace_back(traceChunks, scene.handle(), std::cref(local),
                                 std::ref(result.hits), std::ref(nextChunk));
        for (std::thread& worker : workers)
            worker.join();
        ++result.passes;
        result.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (result.seconds < minSeconds);
    result.raysPerSecond =
        result.seconds > 0.0 ? double(rays.size()) * result.passes / result.seconds : 0.0;
    return result;
}

} // namespace osgrt::anchor
