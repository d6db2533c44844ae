#include "pack/OctahedralNormal.h"

#include "pack/SceneLayout.h"

#include <algorithm>
#include <cmath>

namespace osgrt
{

namespace
{

float signNotZero(float value)
{
    return value >= 0.f ? 1.f : -1.f;
}

std::uint32_t packCode(int x, int y)
{
    return (std::uint32_t(std::uint16_t(std::int16_t(x)))) |
           (std::uint32_t(std::uint16_t(std::int16_t(y))) << 16);
}

int clampCoordinate(float value)
{
    const float scale = float(layout::octahedralNormalScale);
    return int(std::clamp(value, -scale, scale));
}

} // namespace

osg::Vec3f decodeOctahedralNormal(std::uint32_t code)
{
    if (code == std::uint32_t(layout::octahedralZeroNormal)) return osg::Vec3f(0.f, 0.f, 0.f);
    const float scale = float(layout::octahedralNormalScale);
    const float x = std::max(-1.f, float(std::int16_t(code & 0xffffu)) / scale);
    const float y = std::max(-1.f, float(std::int16_t(code >> 16)) / scale);
    osg::Vec3f n(x, y, 1.f - std::fabs(x) - std::fabs(y));
    if (n.z() < 0.f)
        n.set((1.f - std::fabs(y)) * signNotZero(x), (1.f - std::fabs(x)) * signNotZero(y), n.z());
    n.normalize();
    return n;
}

std::uint32_t encodeOctahedralNormal(const osg::Vec3f& normal)
{
    const float l1 = std::fabs(normal.x()) + std::fabs(normal.y()) + std::fabs(normal.z());
    if (!(l1 > 0.f) || !std::isfinite(l1)) return std::uint32_t(layout::octahedralZeroNormal);
    float x = normal.x() / l1;
    float y = normal.y() / l1;
    if (normal.z() < 0.f)
    {
        const float folded = (1.f - std::fabs(y)) * signNotZero(x);
        y = (1.f - std::fabs(x)) * signNotZero(y);
        x = folded;
    }
    const float scale = float(layout::octahedralNormalScale);
    const int x0 = clampCoordinate(std::floor(x * scale));
    const int y0 = clampCoordinate(std::floor(y * scale));
    osg::Vec3f unit = normal;
    unit.normalize();
    std::uint32_t best = packCode(x0, y0);
    float bestCosine = -2.f;
    for (int dx = 0; dx <= 1; ++dx)
        for (int dy = 0; dy <= 1; ++dy)
        {
            const std::uint32_t code =
                packCode(clampCoordinate(float(x0 + dx)), clampCoordinate(float(y0 + dy)));
            const float cosine = decodeOctahedralNormal(code) * unit;
            if (cosine > bestCosine)
            {
                bestCosine = cosine;
                best = code;
            }
        }
    return best;
}

} // namespace osgrt
