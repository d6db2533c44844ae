// IEEE 754 binary16 conversions for the exr tests. They are written out here, not taken
// from OpenEXR, so the tests check the plugin's half data against an independent decoder.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace osgrt_test
{

/** Decodes a binary16 value: normal, subnormal, zero, infinity or NaN. */
inline float halfToFloat(std::uint16_t h)
{
    const std::uint32_t sign = std::uint32_t(h & 0x8000u) << 16;
    const std::uint32_t exponent = (h >> 10) & 0x1fu;
    const std::uint32_t mantissa = h & 0x3ffu;
    if (exponent == 0)
    {
        // Zero or subnormal: mantissa * 2^-24, exact in float.
        const float magnitude = float(mantissa) * (1.0f / 16777216.0f);
        return sign ? -magnitude : magnitude;
    }
    std::uint32_t bits = 0;
    if (exponent == 0x1f)
        bits = sign | 0x7f800000u | (mantissa << 13);
    else
        bits = sign | ((exponent - 15 + 127) << 23) | (mantissa << 13);
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

/** Encodes a float that binary16 represents exactly (zero or a normal half). Returns false
 * for any other value, so a test can never feed rounded data as if it were exact. */
inline bool exactFloatToHalf(float f, std::uint16_t& h)
{
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    const std::uint16_t sign = std::uint16_t((bits >> 16) & 0x8000u);
    if ((bits & 0x7fffffffu) == 0)
    {
        h = sign;
        return true;
    }
    const int exponent = int((bits >> 23) & 0xffu) - 127 + 15;
    const std::uint32_t mantissa = bits & 0x7fffffu;
    if (exponent < 1 || exponent > 30 || (mantissa & 0x1fffu) != 0) return false;
    h = std::uint16_t(sign | (exponent << 10) | (mantissa >> 13));
    return true;
}

/** The largest error of rounding x to the nearest binary16: half a unit in the last place,
 * which is 2^-11 relative for normal halves (|x| >= 2^-14) and half the subnormal
 * spacing, 2^-25, absolute below that. */
inline float halfRoundingBound(float x)
{
    const float magnitude = std::fabs(x);
    const float smallestNormal = 1.0f / 16384.0f;
    return magnitude >= smallestNormal ? magnitude / 2048.0f : 1.0f / 33554432.0f;
}

} // namespace osgrt_test
