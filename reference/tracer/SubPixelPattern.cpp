#include "SubPixelPattern.h"

#include <cmath>
#include <cstdint>

namespace osgrt::reference
{

namespace
{

/// SplitMix64's finaliser: a bijective 64-bit mix, enough to decorrelate neighbouring keys.
std::uint64_t mix(std::uint64_t z)
{
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/// A uniform double in [0, 1) from the top 53 bits.
double unitInterval(std::uint64_t bits)
{
    return double(bits >> 11) * 0x1p-53;
}

/// Changing it changes every supersampled reference: the committed ones record it indirectly,
/// through the hash of this file.
constexpr std::uint64_t patternSeed = 0x6f7367525431ull; // "osgRT1"

int squareRoot(int n)
{
    int side = int(std::lround(std::sqrt(double(n))));
    return side * side == n ? side : 0;
}

} // namespace

bool SubPixelPattern::isValidCount(int samplesPerPixel)
{
    return samplesPerPixel >= 1 && samplesPerPixel <= maxSamplesPerPixel &&
           squareRoot(samplesPerPixel) > 0;
}

std::string SubPixelPattern::validCountText()
{
    return "a square number of samples per pixel in 1.." + std::to_string(maxSamplesPerPixel) +
           " (1, 4, 9, 16, ..., 64, ...)";
}

SubPixelPattern::SubPixelPattern(int samplesPerPixel) : _side(squareRoot(samplesPerPixel)) {}

osg::Vec2d SubPixelPattern::offset(int column, int row, int index) const
{
    if (_side == 1) return osg::Vec2d(0.5, 0.5);
    const std::uint64_t pixel =
        mix(patternSeed ^ ((std::uint64_t(std::uint32_t(row)) << 32) | std::uint32_t(column)));
    const std::uint64_t first = mix(pixel ^ (std::uint64_t(index) << 1));
    const std::uint64_t second = mix(pixel ^ ((std::uint64_t(index) << 1) | 1u));
    const int stratumX = index % _side, stratumY = index / _side;
    return osg::Vec2d((stratumX + unitInterval(first)) / _side,
                      (stratumY + unitInterval(second)) / _side);
}

} // namespace osgrt::reference
