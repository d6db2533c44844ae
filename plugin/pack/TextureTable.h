#ifndef OSGRT_PACK_TEXTURETABLE_H
#define OSGRT_PACK_TEXTURETABLE_H

#include <osg/Image>
#include <osg/Texture>
#include <osg/Vec4>
#include <osg/ref_ptr>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace osgrt
{

/// One distinct image whose texels go into osgrt_textureTexels.
struct PackedTextureImage
{
    osg::ref_ptr<const osg::Image> image;
    /// First texel in the texel buffer.
    std::size_t texelOffset = 0;
};

/// One texture directory record (shaders/scene_layout.glsl): which image, how it is sampled.
struct PackedTexture
{
    int imageIndex = 0;
    int width = 0;
    int height = 0;
    GLenum filter = GL_LINEAR;
    GLenum wrapS = GL_REPEAT;
    GLenum wrapT = GL_REPEAT;
    osg::Vec4 borderColor;
};

/// Collects the distinct textures of a scene, deduplicated twice: drawables sharing an
/// osg::Texture share a directory entry, textures with equal sampling over the same osg::Image
/// share one too, and every image's texels are stored once whatever samples it.
///
/// Packed: GL_TEXTURE_2D textures, and GL_TEXTURE_1D ones (as one row; T wrapping is then
/// GL_CLAMP_TO_EDGE because GL ignores t for them). Rejected, with the reason: other targets
/// (rectangle, 3-D, arrays, cube maps), textures without an image (render targets, subload
/// callbacks), and images canConvertImageToRGBA8 refuses.
///
/// Only level 0 is packed; the magnification filter decides nearest or bilinear sampling.
class TextureTable
{
public:
    /// Directory index for `texture`, or -1 with `reason` set when it cannot be packed (the
    /// reason is returned again for every later drawable using the same texture).
    int add(const osg::Texture& texture, std::string& reason);

    const std::vector<PackedTexture>& textures() const { return _textures; }
    const std::vector<PackedTextureImage>& images() const { return _images; }
    /// Texels of all distinct images.
    std::size_t texelCount() const { return _texelCount; }
    /// add() calls answered with an entry an earlier call created.
    unsigned int sharedCount() const { return _shared; }

private:
    int addAccepted(const osg::Texture& texture, const osg::Image& image);
    int imageIndex(const osg::Image& image);

    struct Known
    {
        int index;
        std::string reason;
    };
    std::map<const osg::Texture*, Known> _byTexture;
    using SamplingKey = std::array<std::uintptr_t, 8>;
    std::map<SamplingKey, int> _bySampling;
    std::map<const osg::Image*, int> _byImage;
    std::vector<PackedTexture> _textures;
    std::vector<PackedTextureImage> _images;
    std::size_t _texelCount = 0;
    unsigned int _shared = 0;
};

} // namespace osgrt

#endif
