#include "pack/SharedVertexTable.h"

#include "pack/OctahedralNormal.h"

#include <array>
#include <cstring>
#include <unordered_map>

namespace osgrt
{

namespace
{

/// A vertex as the shader reads it: the position's bits and the normal's code.
using VertexKey = std::array<std::uint32_t, 4>;

struct VertexKeyHash
{
    std::size_t operator()(const VertexKey& key) const
    {
        // FNV-1a over the four words: positions on a grid differ in few bits.
        std::uint64_t hash = 14695981039346656037ull;
        for (std::uint32_t word : key)
        {
            hash ^= word;
            hash *= 1099511628211ull;
        }
        return std::size_t(hash ^ (hash >> 32));
    }
};

VertexKey keyOf(const osg::Vec3f& position, std::uint32_t normal)
{
    VertexKey key{};
    std::memcpy(key.data(), position.ptr(), 3 * sizeof(float));
    key[3] = normal;
    return key;
}

} // namespace

SharedVertexTable shareVertices(const BottomLevel& bottom)
{
    SharedVertexTable table;
    for (const GeometryTriangles& geometry : bottom.geometries)
    {
        std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> indices;
        indices.reserve(geometry.positions.size() / 2);
        for (int source : geometry.bvh.order)
            for (std::size_t v = 0; v < 3; ++v)
            {
                const std::size_t corner = 3 * std::size_t(source) + v;
                const osg::Vec3f& position = geometry.positions[corner];
                const std::uint32_t normal = encodeOctahedralNormal(geometry.normals[corner]);
                const auto inserted =
                    indices.emplace(keyOf(position, normal), std::uint32_t(table.positions.size()));
                if (inserted.second)
                {
                    table.positions.push_back(position);
                    table.normals.push_back(normal);
                }
                table.corners.push_back(inserted.first->second);
            }
    }
    return table;
}

} // namespace osgrt
