#include "pack/TextureTable.h"

#include "pack/ImageToRGBA8.h"
#include "pack/MipLevels.h"

#include <cstring>
#include <sstream>

namespace osgrt
{

namespace
{

std::uintptr_t bitsOf(float value)
{
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    return bits;
}

std::string describe(const osg::Texture& texture)
{
    std::ostringstream text;
    text << texture.className();
    if (!texture.getName().empty()) text << " '" << texture.getName() << "'";
    return text.str();
}

} // namespace

int TextureTable::add(const osg::Texture& texture, std::string& reason)
{
    const auto known = _byTexture.find(&texture);
    if (known != _byTexture.end())
    {
        reason = known->second.reason;
        if (known->second.index >= 0) ++_shared;
        return known->second.index;
    }

    int index = -1;
    const GLenum target = texture.getTextureTarget();
    const osg::Image* image = texture.getNumImages() > 0 ? texture.getImage(0) : nullptr;
    if (target != GL_TEXTURE_2D && target != GL_TEXTURE_1D)
    {
        std::ostringstream text;
        text << describe(texture) << " has target 0x" << std::hex << target
             << "; only 2-D and 1-D textures are packed";
        reason = text.str();
    }
    else if (!image)
        reason = describe(texture) + " has no image (a render target or a subloaded texture)";
    else if (target == GL_TEXTURE_1D && image->t() != 1)
        reason =
            describe(texture) + " is 1-D but its image has " + std::to_string(image->t()) + " rows";
    else if (canConvertImageToRGBA8(*image, reason))
        index = addAccepted(texture, *image);
    else
        reason = describe(texture) + ": " + reason;

    _byTexture[&texture] = Known{index, index >= 0 ? std::string() : reason};
    return index;
}

int TextureTable::addAccepted(const osg::Texture& texture, const osg::Image& image)
{
    PackedTexture entry;
    entry.width = image.s();
    entry.height = image.t();
    // The magnification filter is only ever GL_NEAREST or GL_LINEAR.
    entry.filter = texture.getFilter(osg::Texture::MAG_FILTER);
    entry.minFilter = texture.getFilter(osg::Texture::MIN_FILTER);
    entry.wrapS = texture.getWrap(osg::Texture::WRAP_S);
    entry.wrapT = texture.getTextureTarget() == GL_TEXTURE_1D
                      ? GLenum(GL_CLAMP_TO_EDGE)
                      : GLenum(texture.getWrap(osg::Texture::WRAP_T));
    const osg::Vec4d& border = texture.getBorderColor();
    entry.borderColor =
        osg::Vec4(float(border.r()), float(border.g()), float(border.b()), float(border.a()));

    const SamplingKey key{reinterpret_cast<std::uintptr_t>(&image),
                          entry.filter,
                          entry.minFilter,
                          entry.wrapS,
                          entry.wrapT,
                          bitsOf(entry.borderColor.r()),
                          bitsOf(entry.borderColor.g()),
                          bitsOf(entry.borderColor.b()),
                          bitsOf(entry.borderColor.a())};
    const auto same = _bySampling.find(key);
    if (same != _bySampling.end())
    {
        ++_shared;
        return same->second;
    }

    entry.imageIndex = imageIndex(image);
    if (usesMipmaps(entry.minFilter))
    {
        PackedTextureImage& packed = _images[std::size_t(entry.imageIndex)];
        if (!packed.mipmapped)
        {
            packed.mipmapped = true;
            layOutImages();
        }
        entry.levelCount = int(packed.levels.size());
    }
    _textures.push_back(entry);
    _bySampling[key] = int(_textures.size()) - 1;
    return int(_textures.size()) - 1;
}

int TextureTable::imageIndex(const osg::Image& image)
{
    const auto found = _byImage.find(&image);
    if (found != _byImage.end()) return found->second;
    PackedTextureImage packed;
    packed.image = &image;
    _images.push_back(packed);
    _byImage[&image] = int(_images.size()) - 1;
    layOutImages();
    return int(_images.size()) - 1;
}

void TextureTable::layOutImages()
{
    _texelCount = 0;
    _mipTexelCount = 0;
    _levelRecordCount = 0;
    for (PackedTextureImage& packed : _images)
    {
        const int width = packed.image->s(), height = packed.image->t();
        const int levels = packed.mipmapped ? mipLevelCount(width, height) : 1;
        packed.texelOffset = _texelCount;
        packed.firstLevelRecord = _levelRecordCount;
        packed.levels.clear();
        for (int level = 0; level < levels; ++level)
        {
            const MipLevelExtent extent = mipLevelExtent(width, height, level);
            packed.levels.push_back(PackedTextureLevel{_texelCount, extent.width, extent.height});
            const std::size_t texels = std::size_t(extent.width) * std::size_t(extent.height);
            _texelCount += texels;
            if (level > 0) _mipTexelCount += texels;
        }
        _levelRecordCount += packed.levels.size();
    }
}

} // namespace osgrt
