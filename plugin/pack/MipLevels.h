#ifndef OSGRT_PACK_MIPLEVELS_H
#define OSGRT_PACK_MIPLEVELS_H

#include <osg/GL>

namespace osgrt
{

/// Width and height of one mipmap level.
struct MipLevelExtent
{
    int width = 1;
    int height = 1;
};

/// True for the minification filters that read mipmap levels (GL_*_MIPMAP_*): a texture with one
/// of them gets its levels packed; GL_NEAREST and GL_LINEAR read level 0 only, as GL does.
bool usesMipmaps(GLenum minFilter);

/// GL's full chain below a width x height level 0: 1 + floor(log2(max(width, height))) levels.
int mipLevelCount(int width, int height);

/// Level `level`: max(1, width >> level) x max(1, height >> level) (GL 4.6, 8.14.3).
MipLevelExtent mipLevelExtent(int width, int height, int level);

/// Box filter from one RGBA8 level (width x height, row 0 first) to the next: texel (i, j) of the
/// next level is the mean, rounded to nearest, of the source texels s in
/// [floor(i W / w), floor((i + 1) W / w)) and t likewise (W, w: source and destination widths).
/// For even sizes that is the 2 x 2 box of gluBuild2DMipmaps and glGenerateMipmap; for odd ones
/// every source texel still counts (in exactly one destination texel), none is dropped.
void boxFilterMipLevel(const unsigned char* source, int width, int height, unsigned char* next);

} // namespace osgrt

#endif
