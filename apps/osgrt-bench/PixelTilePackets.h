#ifndef OSGRT_BENCH_PIXELTILEPACKETS_H
#define OSGRT_BENCH_PIXELTILEPACKETS_H

#include "RayPackets.h"

#include <vector>

namespace osgrt::bench
{

/// Where a read-back ray came from: its pixel's column and row in the capture
/// (GpuReflectionRays::pixels).
struct RayPixel
{
    int x = 0;
    int y = 0;
};

/// Tile width and height of a packet: 4x2 pixels, the 8 rays of a packet as close together as
/// 8 pixels get (8 in a row spread twice as far across the image).
constexpr int packetTileWidth = 4;
constexpr int packetTileHeight = 2;

/// The rays of `pixels` (one per ray, GpuReflectionRays::pixels) in packets of one 4x2 pixel
/// tile each, lane (y mod 2) * 4 + x mod 4; tiles row by row of tiles, so that consecutive
/// packets are neighbours too. A tile only partly covered by rays (the mirror's edge, the
/// image's last column or row) is a partial packet. Every ray is in exactly one packet.
anchor::RayPackets8 pixelTilePackets(const std::vector<RayPixel>& pixels);

} // namespace osgrt::bench

#endif
