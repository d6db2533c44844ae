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

/// Where one mipmap level's texels are in osgrt_textureTexels.
struct PackedTextureLevel
{
    std::size_t texelOffset = 0;
    int width = 0;
    int height = 0;
};

/// One distinct image whose texels go into osgrt_textureTexels: level 0 and, when some texture
/// sampling it has a mipmapping minification filter, the rest of GL's chain down to 1 x 1,
/// box-filtered at pack time (MipLevels.h), each level right after the one above it.
struct PackedTextureImage
{
    osg::ref_ptr<const osg::Image> image;
    /// First texel of level 0 in the texel buffer.
    std::size_t texelOffset = 0;
    /// True when a texture using the image reads mipmaps.
    bool mipmapped = false;
    /// Level 0 first; one entry when not mipmapped.
    std::vector<PackedTextureLevel> levels;
    /// Index of levels[0] among the level records of all images (levelRecordCount()).
    std::size_t firstLevelRecord = 0;
};

/// One texture directory record (shaders/scene_layout.glsl): which image, how it is sampled.
struct PackedTexture
{
    int imageIndex = 0;
    int width = 0;
    int height = 0;
    /// The magnification filter (GL_NEAREST or GL_LINEAR).
    GLenum filter = GL_LINEAR;
    /// The minification filter as the texture states it.
    GLenum minFilter = GL_LINEAR_MIPMAP_LINEAR;
    /// Levels it samples: its image's levels when minFilter uses mipmaps, else 1 (GL reads level
    /// 0 only under GL_NEAREST and GL_LINEAR, whatever levels exist).
    int levelCount = 1;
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
/// Mipmaps: a texture whose minification filter is GL_*_MIPMAP_* gets its image's full level
/// chain packed (box-filtered from level 0, as glGenerateMipmap would build it; OSG's default
/// minification filter, GL_LINEAR_MIPMAP_LINEAR, is one of them). GL_NEAREST and GL_LINEAR
/// textures get level 0 only, which is all GL reads for them. An image's own stored mipmaps
/// (osg::Image::isMipmap) are not used: the levels are regenerated from level 0. Base/max level
/// and LOD clamps are not modelled (OSG leaves them at GL's defaults).
class TextureTable
{
public:
    /// Directory index for `texture`, or -1 with `reason` set when it cannot be packed (the
    /// reason is returned again for every later drawable using the same texture).
    int add(const osg::Texture& texture, std::string& reason);

    const std::vector<PackedTexture>& textures() const { return _textures; }
    const std::vector<PackedTextureImage>& images() const { return _images; }
    /// Texels of all distinct images, every packed level included.
    std::size_t texelCount() const { return _texelCount; }
    /// The texels of levels 1 and below (part of texelCount()): what mipmapping adds.
    std::size_t mipTexelCount() const { return _mipTexelCount; }
    /// Level records of all images (one per packed level).
    std::size_t levelRecordCount() const { return _levelRecordCount; }
    /// add() calls answered with an entry an earlier call created.
    unsigned int sharedCount() const { return _shared; }

private:
    int addAccepted(const osg::Texture& texture, const osg::Image& image);
    int imageIndex(const osg::Image& image);
    /// Places every image's levels in the texel buffer and the level records, after an image was
    /// added or became mipmapped.
    void layOutImages();

    struct Known
    {
        int index;
        std::string reason;
    };
    std::map<const osg::Texture*, Known> _byTexture;
    using SamplingKey = std::array<std::uintptr_t, 9>;
    std::map<SamplingKey, int> _bySampling;
    std::map<const osg::Image*, int> _byImage;
    std::vector<PackedTexture> _textures;
    std::vector<PackedTextureImage> _images;
    std::size_t _texelCount = 0;
    std::size_t _mipTexelCount = 0;
    std::size_t _levelRecordCount = 0;
    unsigned int _shared = 0;
};

} // namespace osgrt

#endif
