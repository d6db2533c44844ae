#include "floor/CheckerImage.h"

namespace osgrt
{

osg::ref_ptr<osg::Image> createCheckerImage()
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->setName("raytrace floor checker");
    image->allocateImage(checkerImageSize, checkerImageSize, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    image->setInternalTextureFormat(GL_RGBA8);
    const int cellSize = checkerImageSize / checkerCellsPerImage;
    for (int row = 0; row < checkerImageSize; ++row)
        for (int column = 0; column < checkerImageSize; ++column)
        {
            const bool light = ((row / cellSize) + (column / cellSize)) % 2 == 0;
            unsigned char* texel = image->data(column, row);
            texel[0] = texel[1] = texel[2] = light ? checkerLightLevel : checkerDarkLevel;
            texel[3] = 255;
        }
    return image;
}

} // namespace osgrt
