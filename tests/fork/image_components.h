// Reads one colour component of an osg::Image as a float, for the data types the exr
// plugin writes and reads. osg::Image::getColor() cannot be used: it has no GL_HALF_FLOAT.
#pragma once

#include "half_float.h"

#include <osg/Image>

#include <cstdint>
#include <cstring>

namespace osgrt_test
{

/** Component c (0 = first in the pixel format) of pixel (s, t); integer types normalised
 * to [0,1] as OpenGL does. Returns false for a data type it does not know. */
inline bool readComponent(const osg::Image& image, int s, int t, int c, float& value)
{
    const unsigned char* pixel = image.data(s, t);
    switch (image.getDataType())
    {
    case GL_UNSIGNED_BYTE:
        value = float(pixel[c]) / 255.0f;
        return true;
    case GL_HALF_FLOAT:
    {
        std::uint16_t h = 0;
        std::memcpy(&h, pixel + c * sizeof h, sizeof h);
        value = halfToFloat(h);
        return true;
    }
    case GL_FLOAT:
        std::memcpy(&value, pixel + c * sizeof value, sizeof value);
        return true;
    default:
        return false;
    }
}

} // namespace osgrt_test
