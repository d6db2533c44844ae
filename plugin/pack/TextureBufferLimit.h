#ifndef OSGRT_PACK_TEXTUREBUFFERLIMIT_H
#define OSGRT_PACK_TEXTUREBUFFERLIMIT_H

#include <osg/GL>

#include <cstddef>
#include <string>
#include <vector>

namespace osgrt
{

/// The smallest GL_MAX_TEXTURE_BUFFER_SIZE any GL 3.1 to 4.6 implementation may report (texels).
constexpr GLint guaranteedMaxTextureBufferSize = 65536;

/// How many texels one buffer texture of the packed scene needs.
struct TextureBufferRequirement
{
    /// Its sampler name, e.g. "osgrt_trianglePositions".
    std::string buffer;
    /// What it holds, e.g. "vertex positions of 4000 triangles".
    std::string contents;
    std::size_t texels = 0;
    /// 16 for RGBA32F, 4 for RGBA8.
    unsigned int bytesPerTexel = 0;
};

/// True when every buffer fits `maxTexels` (GL_MAX_TEXTURE_BUFFER_SIZE), GLSL's int texel
/// indices and an osg::Image (4 GiB). Otherwise false, and `error` names each buffer that does not
/// fit with its texels (and bytes) needed and the maximum, e.g. "buffer texture
/// osgrt_trianglePositions (vertex positions of 4000 triangles) needs 12000 texels (192000 bytes)
/// but GL_MAX_TEXTURE_BUFFER_SIZE is 8192 texels".
bool checkTextureBufferLimit(const std::vector<TextureBufferRequirement>& requirements,
                             GLint maxTexels, std::string& error);

} // namespace osgrt

#endif
