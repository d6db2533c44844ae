#include "pack/PackedScene.h"

namespace osgrt
{

std::vector<const PackedBuffer*> PackedScene::buffers() const
{
    return {&sceneRecords,    &trianglePositions, &triangleNormals,
            &vertexTexCoords, &vertexColors,      &textureTexels};
}

} // namespace osgrt
