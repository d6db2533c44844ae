// The packet anchor against the single-ray one: for the same rays, rtcIntersect8 (coherent
// flag, EmbreePacketTracer) finds the same first hits as rtcIntersect1 (EmbreeTracer) under the
// tie rule of anchor::sameFirstHit, for every ray, in every way the bench groups rays: in their
// own order with a partial last packet, and in 4x2 pixel tiles (osgrt-bench's
// pixelTilePackets) of an image whose mirror leaves holes, so that lanes are masked off inside
// packets. Rays in no packet stay misses and are not counted. The scene is the 10k scaling
// scene; the rays a pinhole camera's, their reflections in its mirror (the bench's rays:
// coherent, onto the 10k-triangle wall) and random ones.
#include "AnchorRays.h"
#include "EmbreePacketTracer.h"
#include "EmbreeScene.h"
#include "EmbreeTracer.h"
#include "PixelTilePackets.h"
#include "RayPackets.h"

#include "CollectTestSupport.h"
#include "ScalingScene.h"

#include "collect/SceneCollector.h"

#include <osg/BoundingBox>

#include <iostream>
#include <random>
#include <string>
#include <vector>

using namespace osgrt;

namespace
{

double sceneScale(const CollectedScene& scene)
{
    osg::BoundingBoxd box;
    for (const CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& position : drawable.positions)
            box.expandBy(position);
    double scale = 0.0;
    for (int axis = 0; axis < 3; ++axis)
        scale = std::max(scale, 0.5 * (box._max[axis] - box._min[axis]));
    return scale;
}

// The camera rays' mirror reflections where they hit (the scaling scene's mirror fills the
// view): origin off the surface by the tie distance, as the plugin offsets its reflection rays.
// These are the rays the bench traces, coherent in 4x2 tiles. Misses keep the camera ray.
std::vector<anchor::AnchorRay> reflected(const CollectedScene& scene,
                                         const anchor::EmbreeScene& embree,
                                         const std::vector<anchor::AnchorRay>& camera, double tie)
{
    const anchor::AnchorTraceResult first = anchor::traceFirstHits(embree, camera);
    std::vector<anchor::AnchorRay> rays = camera;
    for (std::size_t i = 0; i < camera.size(); ++i)
    {
        const anchor::AnchorHit& hit = first.hits[i];
        if (!hit.hit()) continue;
        const std::vector<osg::Vec3d>& p = scene.drawables[std::size_t(hit.drawable)].positions;
        const std::size_t v = 3 * std::size_t(hit.triangle);
        osg::Vec3d normal = (p[v + 1] - p[v]) ^ (p[v + 2] - p[v]);
        normal.normalize();
        const osg::Vec3d& d = camera[i].direction;
        if (normal * d > 0.0) normal = -normal;
        rays[i].direction = d - normal * (2.0 * (d * normal));
        rays[i].origin = camera[i].origin + d * hit.t + normal * tie;
    }
    return rays;
}

// Counts the rays whose packet hit is not the single-ray hit; prints the first few.
std::size_t differences(const std::string& label, const std::vector<anchor::AnchorHit>& single,
                        const std::vector<anchor::AnchorHit>& packet, double tie)
{
    std::size_t different = 0;
    for (std::size_t i = 0; i < single.size(); ++i)
        if (!anchor::sameFirstHit(single[i], packet[i], tie) && ++different <= 5)
            std::cerr << label << ": ray " << i << ": single (" << single[i].drawable << ", "
                      << single[i].triangle << ", " << single[i].t << "), packet ("
                      << packet[i].drawable << ", " << packet[i].triangle << ", " << packet[i].t
                      << ")" << std::endl;
    return different;
}

void checkInOrder(const std::string& label, const anchor::EmbreeScene& embree,
                  const std::vector<anchor::AnchorRay>& rays, double tie)
{
    const anchor::AnchorTraceResult single = anchor::traceFirstHits(embree, rays);
    const anchor::RayPackets8 packets = anchor::packetsInOrder(rays.size());
    CHECK_EQ(packets.packetCount(), (rays.size() + 7) / 8);
    const anchor::AnchorTraceResult packet = anchor::traceFirstHits8(embree, rays, packets);
    CHECK_EQ(packet.hits.size(), rays.size());
    CHECK(packet.raysPerSecond > 0.0);
    CHECK(packet.passes >= 1u);
    CHECK_EQ(packet.threads, single.threads);
    std::size_t hits = 0;
    for (const anchor::AnchorHit& hit : single.hits)
        if (hit.hit()) ++hits;
    const std::size_t different = differences(label, single.hits, packet.hits, tie);
    std::cout << label << ": " << rays.size() << " rays in " << packets.packetCount()
              << " packets, " << hits << " hit, " << different << " differ; rtcIntersect1 "
              << single.raysPerSecond / 1e6 << " M rays/s, rtcIntersect8 "
              << packet.raysPerSecond / 1e6 << " M rays/s ("
              << (embree.nativeRay8() ? "native" : "emulated") << ")" << std::endl;
    CHECK_EQ(different, std::size_t(0));
    CHECK(hits > rays.size() / 10); // or the comparison proves little
}

// A width x height camera's rays with every third pixel of every fifth row and a corner block
// left out (a mirror that does not fill the image), grouped into 4x2 tiles as the bench does.
void checkTiles(const anchor::EmbreeScene& embree, const std::vector<anchor::AnchorRay>& image,
                int width, int height, double tie)
{
    std::vector<anchor::AnchorRay> rays;
    std::vector<bench::RayPixel> pixels;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
            if ((y % 5 == 0 && x % 3 == 0) || (x < 13 && y < 7)) continue;
            rays.push_back(image[std::size_t(y * width + x)]);
            pixels.push_back({x, y});
        }
    const anchor::RayPackets8 packets = bench::pixelTilePackets(pixels);
    // Every ray in exactly one lane, each lane's pixel in its packet's 4x2 tile.
    std::vector<int> seen(rays.size(), 0);
    std::size_t partial = 0;
    for (std::size_t p = 0; p < packets.packetCount(); ++p)
    {
        int tileX = -1, tileY = -1, used = 0;
        for (std::size_t l = 0; l < 8; ++l)
        {
            const std::int32_t index = packets.lanes[8 * p + l];
            if (index < 0) continue;
            ++used;
            ++seen[std::size_t(index)];
            const bench::RayPixel& pixel = pixels[std::size_t(index)];
            CHECK_EQ(std::size_t((pixel.y % 2) * 4 + pixel.x % 4), l);
            if (tileX < 0)
            {
                tileX = pixel.x / 4;
                tileY = pixel.y / 2;
            }
            CHECK(pixel.x / 4 == tileX && pixel.y / 2 == tileY);
        }
        CHECK(used > 0);
        if (used < 8) ++partial;
    }
    for (int count : seen)
        CHECK_EQ(count, 1);
    CHECK(partial > 0);

    const anchor::AnchorTraceResult single = anchor::traceFirstHits(embree, rays);
    const anchor::AnchorTraceResult packet = anchor::traceFirstHits8(embree, rays, packets);
    const std::size_t different = differences("tiles", single.hits, packet.hits, tie);
    std::cout << "tiles: " << rays.size() << " rays in " << packets.packetCount() << " packets ("
              << partial << " partial), " << different << " differ" << std::endl;
    CHECK_EQ(different, std::size_t(0));

    // Rays in no packet: only the first tile's rays traced, the rest stay misses uncounted.
    anchor::RayPackets8 first;
    first.lanes.assign(packets.lanes.begin(), packets.lanes.begin() + 8);
    std::size_t inFirst = 0;
    for (std::int32_t index : first.lanes)
        if (index >= 0) ++inFirst;
    const anchor::AnchorTraceResult one = anchor::traceFirstHits8(embree, rays, first, 1, 0.0);
    CHECK(one.passes >= 1u && one.raysPerSecond > 0.0);
    CHECK(std::abs(one.raysPerSecond * one.seconds - double(inFirst) * one.passes) <
          1e-6 * inFirst * one.passes);
    for (std::size_t i = 0; i < rays.size(); ++i)
    {
        bool traced = false;
        for (std::int32_t index : first.lanes)
            traced = traced || index == std::int32_t(i);
        if (traced)
            CHECK(anchor::sameFirstHit(one.hits[i], single.hits[i], tie));
        else
            CHECK(!one.hits[i].hit());
    }
}

} // namespace

int main()
{
    osg::ref_ptr<osg::Node> root =
        scenes::makeScalingScene(scenes::scalingSceneQuadsPerTileSide(10000));
    const CollectedScene scene = collectScene(*root);
    const anchor::EmbreeScene embree(scene);
    CHECK(embree.valid());
    if (!embree.valid())
    {
        std::cerr << embree.error() << std::endl;
        return osgrt_test::finishChecks("embree_packets_match_single_rays");
    }
    const double tie = anchor::anchorTieDistance(sceneScale(scene));
    std::cout << "rtcIntersect8 " << (embree.nativeRay8() ? "native" : "emulated")
              << " in this Embree build" << std::endl;

    // A pinhole camera at the scaling scene's eye, looking at its centre: 163x121 rays, so
    // that neither 8 nor the 4x2 tiles divide the image.
    const scenes::ScalingSceneCamera view;
    const int width = 163, height = 121;
    osg::Vec3d forward = view.centre - view.eye;
    forward.normalize();
    osg::Vec3d right = forward ^ view.up;
    right.normalize();
    const osg::Vec3d up = right ^ forward;
    std::vector<anchor::AnchorRay> camera;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
            osg::Vec3d direction = forward + right * (0.8 * (x + 0.5 - 0.5 * width) / width) +
                                   up * (0.6 * (y + 0.5 - 0.5 * height) / height);
            direction.normalize();
            camera.push_back({view.eye, direction});
        }
    checkInOrder("camera", embree, camera, tie);
    const std::vector<anchor::AnchorRay> mirror = reflected(scene, embree, camera, tie);
    checkInOrder("mirror", embree, mirror, tie);

    osg::BoundingBoxd box;
    for (const CollectedDrawable& drawable : scene.drawables)
        for (const osg::Vec3d& position : drawable.positions)
            box.expandBy(position);
    std::mt19937 generator(20261217u);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gaussian;
    std::vector<anchor::AnchorRay> random;
    for (int i = 0; i < 20003; ++i)
    {
        const osg::Vec3d origin(box.xMin() + unit(generator) * (box.xMax() - box.xMin()),
                                box.yMin() + unit(generator) * (box.yMax() - box.yMin()),
                                box.zMin() + unit(generator) * (box.zMax() - box.zMin()));
        osg::Vec3d direction(gaussian(generator), gaussian(generator), gaussian(generator));
        direction.normalize();
        random.push_back({origin, direction});
    }
    checkInOrder("random", embree, random, tie);

    checkTiles(embree, mirror, width, height, tie);
    return osgrt_test::finishChecks("embree_packets_match_single_rays");
}
