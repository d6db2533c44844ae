#include "TextureSamplingReference.h"

#include <algorithm>
#include <cmath>

namespace osgrt_test
{

namespace
{

int modulo(int a, int n)
{
    const int m = a % n;
    return m < 0 ? m + n : m;
}

/// Table 8.20 applied to integer texel coordinate i; false where the texel is the border.
bool wrapCoordinate(GLenum wrap, int size, int& i)
{
    switch (wrap)
    {
    case GL_REPEAT:
        i = modulo(i, size);
        return true;
    case GL_MIRRORED_REPEAT:
    {
        const int a = modulo(i, 2 * size) - size;
        i = (size - 1) - (a >= 0 ? a : -(1 + a));
        return true;
    }
    case GL_CLAMP_TO_EDGE:
        i = std::clamp(i, 0, size - 1);
        return true;
    default: // GL_CLAMP_TO_BORDER and GL_CLAMP: coordinates outside the image are the border
        return i >= 0 && i < size;
    }
}

osg::Vec4d texelOrBorder(const SamplingParameters& p, const TexelLookup& texel, int i, int j)
{
    if (!wrapCoordinate(p.wrapS, p.width, i) || !wrapCoordinate(p.wrapT, p.height, j))
        return p.border;
    return texel(i, j);
}

} // namespace

osg::Vec4d referenceSample(const SamplingParameters& p, const TexelLookup& texel, double u,
                           double v)
{
    // GL_CLAMP (compatibility profile) clamps the texture coordinate to [0, 1] first.
    if (p.wrapS == GL_CLAMP) u = std::clamp(u, 0.0, 1.0);
    if (p.wrapT == GL_CLAMP) v = std::clamp(v, 0.0, 1.0);
    const double x = u * p.width, y = v * p.height;
    if (p.filter == GL_NEAREST)
    {
        int i = int(std::floor(x)), j = int(std::floor(y));
        // For NEAREST, GL_CLAMP's texel range is clamp(coord, 0, size - 1).
        if (p.wrapS == GL_CLAMP) i = std::min(i, p.width - 1);
        if (p.wrapT == GL_CLAMP) j = std::min(j, p.height - 1);
        return texelOrBorder(p, texel, i, j);
    }
    const int i0 = int(std::floor(x - 0.5)), j0 = int(std::floor(y - 0.5));
    const double alpha = (x - 0.5) - i0, beta = (y - 0.5) - j0;
    return texelOrBorder(p, texel, i0, j0) * ((1 - alpha) * (1 - beta)) +
           texelOrBorder(p, texel, i0 + 1, j0) * (alpha * (1 - beta)) +
           texelOrBorder(p, texel, i0, j0 + 1) * ((1 - alpha) * beta) +
           texelOrBorder(p, texel, i0 + 1, j0 + 1) * (alpha * beta);
}

} // namespace osgrt_test
