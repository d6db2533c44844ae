#ifndef OSGRT_PACK_FLOATSLOTS_H
#define OSGRT_PACK_FLOATSLOTS_H

#include <osg/Vec3d>
#include <osg/Vec4>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace osgrt
{

/// The float whose bits are `value`'s, as GLSL's intBitsToFloat; the GLSL reader undoes it with
/// floatBitsToInt. memcpy, not arithmetic, so NaN patterns (-1) and denormals (small ints)
/// survive.
inline float intBitsToFloat(std::int32_t value)
{
    float bits;
    std::memcpy(&bits, &value, sizeof(bits));
    return bits;
}

/// Writes vec4 slots into an RGBA32F buffer's floats; slot numbers are relative to `base`.
class FloatSlotWriter
{
public:
    explicit FloatSlotWriter(float* base) : _base(base) {}

    void set(std::size_t slot, float x, float y, float z, float w)
    {
        float* out = _base + 4 * slot;
        out[0] = x;
        out[1] = y;
        out[2] = z;
        out[3] = w;
    }
    void set(std::size_t slot, const osg::Vec4& value)
    {
        set(slot, value.x(), value.y(), value.z(), value.w());
    }
    void setInts(std::size_t slot, std::int32_t x, std::int32_t y, std::int32_t z, std::int32_t w)
    {
        set(slot, intBitsToFloat(x), intBitsToFloat(y), intBitsToFloat(z), intBitsToFloat(w));
    }

private:
    float* _base;
};

/// float(world - origin), the subtraction in double: the rebasing of shaders/scene_layout.glsl.
inline osg::Vec3f rebase(const osg::Vec3d& world, const osg::Vec3d& origin)
{
    const osg::Vec3d local = world - origin;
    return osg::Vec3f(float(local.x()), float(local.y()), float(local.z()));
}

} // namespace osgrt

#endif
