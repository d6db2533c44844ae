#include "pack/MipLevels.h"

#include <algorithm>

namespace osgrt
{

bool usesMipmaps(GLenum minFilter)
{
    switch (minFilter)
    {
    case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST:
    case GL_NEAREST_MIPMAP_LINEAR:
    case GL_LINEAR_MIPMAP_LINEAR:
        return true;
    default:
        return false;
    }
}

int mipLevelCount(int width, int height)
{
    int levels = 1;
    for (int size = std::max(width, height); size > 1; size >>= 1)
        ++levels;
    return levels;
}

MipLevelExtent mipLevelExtent(int width, int height, int level)
{
    MipLevelExtent extent;
    extent.width = std::max(1, width >> level);
    extent.height = std::max(1, height >> level);
    return extent;
}

void boxFilterMipLevel(const unsigned char* source, int width, int height, unsigned char* next)
{
    const MipLevelExtent to = mipLevelExtent(width, height, 1);
    for (int j = 0; j < to.height; ++j)
    {
        const int t0 = j * height / to.height, t1 = (j + 1) * height / to.height;
        for (int i = 0; i < to.width; ++i)
        {
            const int s0 = i * width / to.width, s1 = (i + 1) * width / to.width;
            const int count = (s1 - s0) * (t1 - t0);
            for (int c = 0; c < 4; ++c)
            {
                int sum = 0;
                for (int t = t0; t < t1; ++t)
                    for (int s = s0; s < s1; ++s)
                        sum += source[4 * (t * width + s) + c];
                next[4 * (j * to.width + i) + c] = (unsigned char)((sum + count / 2) / count);
            }
        }
    }
}

} // namespace osgrt
