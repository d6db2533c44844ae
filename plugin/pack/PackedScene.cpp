#include "pack/PackedScene.h"

namespace osgrt
{

std::vector<const PackedBuffer*> PackedScene::buffers() const
{
    return {&sceneRecords,    &trianglePositions, &triangleNormals,
            &vertexTexCoords, &vertexColors,      &textureTexels};
}

std::vector<TextureBufferRequirement> PackedScene::requirements() const
{
    std::vector<TextureBufferRequirement> result;
    for (const PackedBuffer* buffer : buffers())
        result.push_back(buffer->requirement);
    return result;
}

} // namespace osgrt
