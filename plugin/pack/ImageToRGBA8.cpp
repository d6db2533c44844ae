#include "pack/ImageToRGBA8.h"

#include <osg/GL>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#ifndef GL_RG
#define GL_RG 0x8227
#endif

namespace osgrt
{

namespace
{

/// Where each of R, G, B, A comes from in a source pixel: a component index, or -1 for the
/// constant GL substitutes (0 for colour, 1 for alpha).
struct ComponentMap
{
    int source[4];
};

bool componentMap(GLenum pixelFormat, ComponentMap& map)
{
    switch (pixelFormat)
    {
    case GL_RGBA:
        map = {{0, 1, 2, 3}};
        return true;
    case GL_RGB:
        map = {{0, 1, 2, -1}};
        return true;
    case GL_BGRA:
        map = {{2, 1, 0, 3}};
        return true;
    case GL_BGR:
        map = {{2, 1, 0, -1}};
        return true;
    case GL_LUMINANCE:
        map = {{0, 0, 0, -1}};
        return true;
    case GL_LUMINANCE_ALPHA:
        map = {{0, 0, 0, 1}};
        return true;
    case GL_ALPHA:
        map = {{-1, -1, -1, 0}};
        return true;
    case GL_RED:
        map = {{0, -1, -1, -1}};
        return true;
    case GL_RG:
        map = {{0, 1, -1, -1}};
        return true;
    default:
        return false;
    }
}

std::string hex(GLenum value)
{
    std::ostringstream text;
    text << "0x" << std::hex << value;
    return text.str();
}

unsigned char toByte(const unsigned char* component, GLenum dataType)
{
    switch (dataType)
    {
    case GL_UNSIGNED_BYTE:
        return *component;
    case GL_UNSIGNED_SHORT:
    {
        std::uint16_t value;
        std::memcpy(&value, component, sizeof(value));
        // 65535 maps to 255: v * 255 / 65535 = v / 257, rounded.
        return static_cast<unsigned char>((unsigned(value) * 2u + 257u) / 514u);
    }
    default: // GL_FLOAT, the only other accepted type
    {
        float value;
        std::memcpy(&value, component, sizeof(value));
        if (!(value > 0.0f)) return 0; // also NaN
        if (value >= 1.0f) return 255;
        return static_cast<unsigned char>(std::lround(value * 255.0f));
    }
    }
}

unsigned int componentBytes(GLenum dataType)
{
    return dataType == GL_UNSIGNED_BYTE ? 1u : dataType == GL_UNSIGNED_SHORT ? 2u : 4u;
}

} // namespace

bool canConvertImageToRGBA8(const osg::Image& image, std::string& reason)
{
    const std::string name = image.getFileName().empty() ? std::string("an unnamed image")
                                                         : "'" + image.getFileName() + "'";
    ComponentMap map;
    if (!image.data() || image.s() <= 0 || image.t() <= 0)
        reason = name + " has no pixel data";
    else if (image.isCompressed())
        reason = name + " is compressed (pixel format " + hex(image.getPixelFormat()) +
                 "); only uncompressed images are packed";
    else if (image.r() != 1)
        reason = name + " is a 3-D image (" + std::to_string(image.r()) + " slices)";
    else if (!componentMap(image.getPixelFormat(), map))
        reason = name + " has pixel format " + hex(image.getPixelFormat()) +
                 ", not RGB(A), BGR(A), LUMINANCE(_ALPHA), ALPHA, RED or RG";
    else if (image.getDataType() != GL_UNSIGNED_BYTE && image.getDataType() != GL_UNSIGNED_SHORT &&
             image.getDataType() != GL_FLOAT)
        reason = name + " has data type " + hex(image.getDataType()) +
                 ", not GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_FLOAT";
    else
        return true;
    return false;
}

void convertImageToRGBA8(const osg::Image& image, unsigned char* out)
{
    ComponentMap map;
    componentMap(image.getPixelFormat(), map);
    const GLenum dataType = image.getDataType();
    const unsigned int bytes = componentBytes(dataType);
    const unsigned int components = osg::Image::computeNumComponents(image.getPixelFormat());
    const unsigned int pixelBytes = bytes * components;
    for (int t = 0; t < image.t(); ++t)
    {
        const unsigned char* row = image.data(0, t);
        for (int s = 0; s < image.s(); ++s, out += 4)
        {
            const unsigned char* pixel = row + std::size_t(s) * pixelBytes;
            for (int c = 0; c < 4; ++c)
            {
                const int from = map.source[c];
                out[c] = from < 0 ? (c == 3 ? 255 : 0) : toByte(pixel + from * bytes, dataType);
            }
        }
    }
}

} // namespace osgrt
