#ifndef OSGRT_FLOOR_CHECKERIMAGE_H
#define OSGRT_FLOOR_CHECKERIMAGE_H

#include <osg/Image>
#include <osg/ref_ptr>

namespace osgrt
{

/// The checker texture of floor=COEF: checkerImageSize x checkerImageSize RGBA8 texels in
/// checkerCellsPerImage x checkerCellsPerImage square cells, light and dark alternating, the cell
/// at texel (0, 0) light. A power of two with whole cells at every mip level down to one cell per
/// texel, so a mipmapped floor greys out only where a pixel covers several cells.
constexpr int checkerImageSize = 64;
constexpr int checkerCellsPerImage = 8;
/// The two cells' grey levels (8-bit), far apart so that a mirror's texture filtering shows.
constexpr unsigned char checkerLightLevel = 204; // 0.8
constexpr unsigned char checkerDarkLevel = 77;   // 0.3

osg::ref_ptr<osg::Image> createCheckerImage();

} // namespace osgrt

#endif
