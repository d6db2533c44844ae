#ifndef OSGRT_PACK_IMAGETORGBA8_H
#define OSGRT_PACK_IMAGETORGBA8_H

#include <osg/Image>

#include <string>

namespace osgrt
{

/// True when convertImageToRGBA8 can convert `image`; otherwise false with `reason` saying why.
///
/// Accepted pixel formats: GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE,
/// GL_LUMINANCE_ALPHA, GL_ALPHA, GL_RED, GL_RG; data types GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT
/// (16-bit PNGs; rounded to 8 bits) and GL_FLOAT (clamped to [0, 1], so HDR values are lost).
/// Rejected: compressed images (DXT/S3TC, ETC, ...), packed types (GL_UNSIGNED_SHORT_5_6_5,
/// GL_UNSIGNED_INT_8_8_8_8, ...), signed and integer types, half floats, depth/stencil and
/// integer pixel formats, 3-D images, and images without data or with a zero size.
bool canConvertImageToRGBA8(const osg::Image& image, std::string& reason);

/// Writes level 0 of `image` (which canConvertImageToRGBA8 accepted) to `out` as
/// s() * t() RGBA8 texels, row t = 0 first, expanded the way GL expands unsized formats
/// (LUMINANCE L -> L,L,L,1; ALPHA A -> 0,0,0,A; RED R -> R,0,0,1; RG -> R,G,0,1; RGB -> R,G,B,1).
/// The image's packing and row length are honoured.
void convertImageToRGBA8(const osg::Image& image, unsigned char* out);

} // namespace osgrt

#endif
