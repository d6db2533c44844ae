#ifndef OSGRT_FUZZ_FUZZINPUT_H
#define OSGRT_FUZZ_FUZZINPUT_H

// Reads decisions from fuzzer bytes. When the bytes run out every read returns its smallest
// choice, so any input, also an empty one, describes a complete (if small) structure. A header
// of our own rather than clang's FuzzedDataProvider.h, so the corpus replayers build with gcc.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <string>

namespace osgrt_fuzz
{

class FuzzInput
{
public:
    FuzzInput(const std::uint8_t* data, std::size_t size) : _data(data), _size(size) {}

    bool empty() const { return _position >= _size; }

    std::uint8_t byte() { return empty() ? 0 : _data[_position++]; }

    std::uint32_t u32()
    {
        std::uint32_t value = 0;
        for (int i = 0; i < 4; ++i)
            value = value << 8 | byte();
        return value;
    }

    /// An integer in [low, high], read from as few bytes as the range needs.
    std::uint32_t range(std::uint32_t low, std::uint32_t high)
    {
        const std::uint64_t span = std::uint64_t(high) - low + 1;
        std::uint64_t value = 0;
        for (std::uint64_t covered = 1; covered < span; covered <<= 8)
            value = value << 8 | byte();
        return low + std::uint32_t(value % span);
    }

    bool flag() { return byte() & 1; }

    template <typename T> T pick(std::initializer_list<T> choices)
    {
        return choices.begin()[range(0, std::uint32_t(choices.size() - 1))];
    }

    /// A double that is often one that breaks arithmetic: zero, denormal, huge, NaN, infinite.
    double number()
    {
        switch (range(0, 3))
        {
        case 0:
            return pick<double>({0.0, 1.0, -1.0, 0.5, 2.0, 1e-30, -1e-30, 1e30, 1e300,
                                 std::numeric_limits<double>::denorm_min(),
                                 std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity()});
        case 1:
            return double(std::int8_t(byte())) / 16.0;
        case 2:
            return double(std::int32_t(u32())) / 65536.0;
        default:
        {
            const std::uint64_t bits = std::uint64_t(u32()) << 32 | u32();
            double value;
            std::memcpy(&value, &bits, sizeof(value));
            return value;
        }
        }
    }

    /// A short name, often one a reflect= rule of the same input matches.
    std::string name()
    {
        switch (range(0, 3))
        {
        case 0:
            return pick<const char*>({"", "mirror", "Mirror1", "floor", "glass.osgt", "*", "a:b"});
        default:
        {
            std::string text;
            for (std::uint32_t n = range(0, 8); n > 0; --n)
                text += char(byte());
            return text;
        }
        }
    }

private:
    const std::uint8_t* _data;
    std::size_t _size;
    std::size_t _position = 0;
};

} // namespace osgrt_fuzz

#endif
