#include "pack/PackStats.h"

#include "pack/SceneLayout.h"

#include <iomanip>
#include <sstream>
#include <string>

namespace osgrt
{

std::size_t PackStats::geometryBytes() const
{
    return bytes(PackedBufferId::trianglePositions) + bytes(PackedBufferId::triangleNormals) +
           bytes(PackedBufferId::vertexTexCoords) + bytes(PackedBufferId::vertexColors);
}

std::size_t PackStats::bvhBytes() const
{
    return bytes(PackedBufferId::bvhNodes) + bytes(PackedBufferId::instances);
}

double PackStats::bvhBytesPerTriangle() const
{
    return triangles == 0 ? 0.0 : double(bytes(PackedBufferId::bvhNodes)) / double(triangles);
}

std::size_t PackStats::totalBytes() const
{
    std::size_t total = 0;
    for (const PackedBufferSize& buffer : buffers)
        total += buffer.bytes;
    return total;
}

double PackStats::geometryBytesPerTriangle() const
{
    return triangles == 0 ? 0.0 : double(geometryBytes()) / double(triangles);
}

double PackStats::totalBytesPerTriangle() const
{
    return triangles == 0 ? 0.0 : double(totalBytes()) / double(triangles);
}

namespace
{

/// One block: `depth` 1 for a buffer, 2 for a record block within osgrt_sceneRecords.
void line(std::ostream& out, int depth, const char* block, std::size_t bytes,
          const std::string& what)
{
    out << std::string(std::size_t(2 * depth), ' ') << std::left << std::setw(22 - 2 * depth)
        << block << std::right << std::setw(12) << bytes << " bytes  " << what << "\n";
}

} // namespace

std::string PackStats::report() const
{
    std::ostringstream out;
    out << "packed scene: " << drawables << " drawables, " << triangles << " triangles ("
        << texturedTriangles << " textured, " << coloredTriangles << " with vertex colours), "
        << lights << " lights\n";
    for (PackedBufferId id : packedBufferIds())
    {
        const PackedBufferSize& buffer = buffers[index(id)];
        line(out, 1, packedBufferKind(id).name, buffer.bytes, buffer.contents);
        if (id == PackedBufferId::textureTexels)
            line(out, 2, "mipmap levels", mipTexels * std::size_t(layout::texelSlotBytes),
                 std::to_string(mipmappedImages) + " images with levels, " +
                     std::to_string(mipTexels) + " texels");
        if (id != PackedBufferId::sceneRecords) continue;
        line(out, 2, "lights", lightBytes, std::to_string(lights) + " records");
        line(out, 2, "materials", materialBytes,
             std::to_string(materials) + " distinct, " + std::to_string(materialsMerged) +
                 " drawables reuse one");
        line(out, 2, "drawables", drawableBytes, std::to_string(drawables) + " records");
        line(out, 2, "texture directory", textureDirectoryBytes,
             std::to_string(textures) + " textures, " + std::to_string(texturesShared) +
                 " drawables reuse one, " + std::to_string(texturesRejected) + " rejected");
    }
    out << "  BVH: " << bytesPerNode << " bytes per node, bottom-level depth " << bottomLevelDepth
        << ", top-level depth " << topLevelDepth << "; " << geometries << " geometries ("
        << sharingDrawables << " drawables share one)\n";
    out << "  BVH built in " << std::fixed << std::setprecision(1) << bvhBuildMilliseconds
        << " ms; " << bvhBytesPerTriangle() << " bytes of bottom level per triangle\n";
    out << "  total " << totalBytes() << " bytes; per triangle " << std::fixed
        << std::setprecision(1) << geometryBytesPerTriangle() << " bytes of geometry, "
        << totalBytesPerTriangle() << " bytes in all\n";
    return out.str();
}

} // namespace osgrt
