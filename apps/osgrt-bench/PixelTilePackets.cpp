#include "PixelTilePackets.h"

#include <map>
#include <utility>

namespace osgrt::bench
{

anchor::RayPackets8 pixelTilePackets(const std::vector<RayPixel>& pixels)
{
    constexpr std::size_t width = anchor::RayPackets8::width;
    static_assert(packetTileWidth * packetTileHeight == int(width), "a tile is one packet");
    // (tile row, tile column) -> the tile's lanes, in the order the map sorts them.
    std::map<std::pair<int, int>, std::vector<std::int32_t>> tiles;
    // A ray whose pixel has no place in a tile (a negative coordinate, or a second ray of one
    // pixel: not from a read-back) goes into a packet of its own, at the end.
    std::vector<std::int32_t> strays;
    for (std::size_t i = 0; i < pixels.size(); ++i)
    {
        const RayPixel& pixel = pixels[i];
        if (pixel.x < 0 || pixel.y < 0)
        {
            strays.push_back(std::int32_t(i));
            continue;
        }
        std::vector<std::int32_t>& lanes =
            tiles[{pixel.y / packetTileHeight, pixel.x / packetTileWidth}];
        if (lanes.empty()) lanes.assign(width, -1);
        const std::size_t lane =
            std::size_t((pixel.y % packetTileHeight) * packetTileWidth + pixel.x % packetTileWidth);
        if (lanes[lane] >= 0)
            strays.push_back(std::int32_t(i));
        else
            lanes[lane] = std::int32_t(i);
    }
    anchor::RayPackets8 packets;
    for (const auto& tile : tiles)
        packets.lanes.insert(packets.lanes.end(), tile.second.begin(), tile.second.end());
    for (std::int32_t stray : strays)
    {
        packets.lanes.push_back(stray);
        packets.lanes.insert(packets.lanes.end(), width - 1, -1);
    }
    return packets;
}

} // namespace osgrt::bench
