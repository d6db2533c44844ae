#ifndef OSGRT_ANCHOR_RAYPACKETS_H
#define OSGRT_ANCHOR_RAYPACKETS_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace osgrt::anchor
{

/// Rays grouped 8 at a time for rtcIntersect8 (EmbreePacketTracer.h): lane l of packet p traces
/// rays[lanes[8 p + l]], or nothing where that is -1 (a partial packet: the lane is off in the
/// valid mask). A packet is worth as much as its rays are coherent, so whoever knows where the
/// rays come from groups them (osgrt-bench: 4x2 pixel tiles). Each ray belongs in one packet at
/// most. No Embree type here, so that a build without Embree can still group rays.
struct RayPackets8
{
    static constexpr std::size_t width = 8;
    std::vector<std::int32_t> lanes; ///< a multiple of 8 entries

    std::size_t packetCount() const { return lanes.size() / width; }
};

/// `rays` rays in their own order, 8 at a time; the last packet partial unless 8 divide it.
inline RayPackets8 packetsInOrder(std::size_t rays)
{
    RayPackets8 packets;
    const std::size_t count = (rays + RayPackets8::width - 1) / RayPackets8::width;
    packets.lanes.assign(count * RayPackets8::width, -1);
    for (std::size_t i = 0; i < rays; ++i)
        packets.lanes[i] = std::int32_t(i);
    return packets;
}

} // namespace osgrt::anchor

#endif
