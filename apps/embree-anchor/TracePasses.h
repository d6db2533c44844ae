#ifndef OSGRT_ANCHOR_TRACEPASSES_H
#define OSGRT_ANCHOR_TRACEPASSES_H

#include "AnchorRays.h"
#include "EmbreeScene.h"
#include "EmbreeTracer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

namespace osgrt::anchor
{

/// A ray as the tracers hand it to Embree: rebased on the scene's origin, unit direction, float.
struct FloatRay
{
    float origin[3];
    float direction[3];
};

/// The rays rebased and converted before any clock starts, so that a rate measures traversal
/// and intersection only.
inline std::vector<FloatRay> toFloatRays(const EmbreeScene& scene,
                                         const std::vector<AnchorRay>& rays)
{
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
    return local;
}

/// Items (rays, or packets of rays) a thread takes at a time from the shared counter: big
/// enough to amortise the counter, small enough to balance two to dozens of threads.
constexpr std::size_t chunkRays = 1024;

/// The timing both tracers share: `threads` std::threads take chunks of `chunkItems` of the
/// `items` in turn and call traceChunk(first, last) on them; the whole batch is traced again
/// until minSeconds have passed. Fills result's threads, passes and seconds, and raysPerSecond
/// from `rays` per pass.
template <class TraceChunk>
void runTimedPasses(std::size_t items, std::size_t chunkItems, std::size_t rays, unsigned threads,
                    double minSeconds, AnchorTraceResult& result, const TraceChunk& traceChunk)
{
    result.threads = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    if (items == 0) return;
    const auto start = std::chrono::steady_clock::now();
    do
    {
        std::atomic<std::size_t> nextChunk{0};
        auto worker = [&]()
        {
            for (;;)
            {
                const std::size_t first = nextChunk.fetch_add(chunkItems);
                if (first >= items) return;
                traceChunk(first, std::min(items, first + chunkItems));
            }
        };
        std::vector<std::thread> workers;
        for (unsigned t = 0; t < result.threads; ++t)
            workers.emplace_back(worker);
        for (std::thread& thread : workers)
            thread.join();
        ++result.passes;
        result.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } while (result.seconds < minSeconds);
    result.raysPerSecond =
        result.seconds > 0.0 ? double(rays) * result.passes / result.seconds : 0.0;
}

} // namespace osgrt::anchor

#endif
