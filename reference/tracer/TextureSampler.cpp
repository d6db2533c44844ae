#include "TextureSampler.h"

#include <osg/Texture2D>

#include <algorithm>
#include <cmath>

namespace osgrt::reference
{

namespace
{

TexelFormat texelFormatOf(const osg::Image& image)
{
    switch (image.getPixelFormat())
    {
    case GL_ALPHA:
        return TexelFormat::Alpha;
    case GL_LUMINANCE:
        return TexelFormat::Luminance;
    case GL_LUMINANCE_ALPHA:
        return TexelFormat::LuminanceAlpha;
    case GL_RED:
    case GL_RG:
        return TexelFormat::Rgb;
    default:
        break;
    }
    return osg::Image::computeNumComponents(image.getPixelFormat()) >= 4 ? TexelFormat::Rgba
                                                                         : TexelFormat::Rgb;
}

} // namespace

TextureSampler::TextureSampler(const osg::Texture* texture)
{
    if (!texture) return;
    const osg::Texture2D* texture2D = dynamic_cast<const osg::Texture2D*>(texture);
    if (!texture2D)
    {
        _unsupportedReason = std::string(texture->className()) + " is not sampled (only Texture2D)";
        return;
    }
    const osg::Image* image = texture2D->getImage();
    if (!image || image->s() <= 0 || image->t() <= 0 || !image->data())
    {
        _unsupportedReason = "Texture2D \"" + texture->getName() + "\" has no image data";
        return;
    }
    _image = image;
    _format = texelFormatOf(*image);
    _wrapS = texture->getWrap(osg::Texture::WRAP_S);
    _wrapT = texture->getWrap(osg::Texture::WRAP_T);
    // The magnification filter is only ever NEAREST or LINEAR.
    _nearest = texture->getFilter(osg::Texture::MAG_FILTER) == osg::Texture::NEAREST;
    _minFilter = texture->getFilter(osg::Texture::MIN_FILTER);
    _borderColour = texture->getBorderColor();
    switch (_minFilter)
    {
    case osg::Texture::NEAREST_MIPMAP_NEAREST:
    case osg::Texture::LINEAR_MIPMAP_NEAREST:
    case osg::Texture::NEAREST_MIPMAP_LINEAR:
    case osg::Texture::LINEAR_MIPMAP_LINEAR:
        buildLevels();
        break;
    default:
        break;
    }
}

void TextureSampler::buildLevels()
{
    int width = _image->s(), height = _image->t();
    for (int level = 1; width > 1 || height > 1; ++level)
    {
        Level next;
        next.width = std::max(1, width / 2);
        next.height = std::max(1, height / 2);
        next.texels.resize(std::size_t(next.width) * std::size_t(next.height));
        for (int j = 0; j < next.height; ++j)
        {
            const int t0 = j * height / next.height, t1 = (j + 1) * height / next.height;
            for (int i = 0; i < next.width; ++i)
            {
                const int s0 = i * width / next.width, s1 = (i + 1) * width / next.width;
                osg::Vec4d sum;
                for (int t = t0; t < t1; ++t)
                    for (int s = s0; s < s1; ++s)
                        sum += levelTexel(level - 1, s, t);
                next.texels[std::size_t(j) * std::size_t(next.width) + std::size_t(i)] =
                    sum / double((s1 - s0) * (t1 - t0));
            }
        }
        width = next.width;
        height = next.height;
        _levels.push_back(std::move(next));
    }
}

osg::Vec4d TextureSampler::levelTexel(int level, int i, int j) const
{
    if (level == 0) return texel(i, j);
    if (i < 0 || j < 0) return _borderColour;
    const Level& at = _levels[std::size_t(level - 1)];
    return at.texels[std::size_t(j) * std::size_t(at.width) + std::size_t(i)];
}

osg::Vec4d TextureSampler::texel(int i, int j) const
{
    if (i < 0 || j < 0) return _borderColour;
    osg::Vec4d value(_image->getColor(unsigned(i), unsigned(j)));
    // osg::Image::getColor fills missing components with 1; a GL RED or RG texel has 0 there.
    if (_image->getPixelFormat() == GL_RED) value.set(value.x(), 0.0, 0.0, 1.0);
    if (_image->getPixelFormat() == GL_RG) value.set(value.x(), value.y(), 0.0, 1.0);
    return value;
}

double TextureSampler::wrapCoordinate(double s, osg::Texture::WrapMode wrap)
{
    switch (wrap)
    {
    case osg::Texture::REPEAT:
        return s - std::floor(s);
    case osg::Texture::MIRROR:
    {
        const double whole = std::floor(s);
        const double fraction = s - whole;
        return std::fmod(whole, 2.0) == 0.0 ? fraction : 1.0 - fraction;
    }
    case osg::Texture::CLAMP:
        return std::clamp(s, 0.0, 1.0);
    case osg::Texture::CLAMP_TO_EDGE:
    case osg::Texture::CLAMP_TO_BORDER:
        break;
    }
    return s;
}

int TextureSampler::wrapIndex(int i, int size, osg::Texture::WrapMode wrap)
{
    switch (wrap)
    {
    case osg::Texture::REPEAT:
        return ((i % size) + size) % size;
    case osg::Texture::CLAMP_TO_EDGE:
    case osg::Texture::MIRROR:
        return std::clamp(i, 0, size - 1);
    case osg::Texture::CLAMP:
    case osg::Texture::CLAMP_TO_BORDER:
        break;
    }
    return i < 0 || i >= size ? -1 : i;
}

osg::Vec4d TextureSampler::nearest(int level, double s, double t) const
{
    const int width = level == 0 ? _image->s() : _levels[std::size_t(level - 1)].width;
    const int height = level == 0 ? _image->t() : _levels[std::size_t(level - 1)].height;
    int i = int(std::floor(wrapCoordinate(s, _wrapS) * width));
    int j = int(std::floor(wrapCoordinate(t, _wrapT) * height));
    // GL 2.1 (3.22): i = W - 1 where the wrapped s is 1, which CLAMP and MIRRORED_REPEAT reach;
    // CLAMP_TO_BORDER leaves s = 1 outside the image, on the border.
    if (_wrapS != osg::Texture::CLAMP_TO_BORDER) i = std::min(i, width - 1);
    if (_wrapT != osg::Texture::CLAMP_TO_BORDER) j = std::min(j, height - 1);
    return levelTexel(level, wrapIndex(i, width, _wrapS), wrapIndex(j, height, _wrapT));
}

osg::Vec4d TextureSampler::bilinear(int level, double s, double t) const
{
    const int width = level == 0 ? _image->s() : _levels[std::size_t(level - 1)].width;
    const int height = level == 0 ? _image->t() : _levels[std::size_t(level - 1)].height;
    const double u = wrapCoordinate(s, _wrapS) * width - 0.5;
    const double v = wrapCoordinate(t, _wrapT) * height - 0.5;
    const double i0 = std::floor(u), j0 = std::floor(v);
    const double alpha = u - i0, beta = v - j0;

    const int is[2] = {wrapIndex(int(i0), width, _wrapS), wrapIndex(int(i0) + 1, width, _wrapS)};
    const int js[2] = {wrapIndex(int(j0), height, _wrapT), wrapIndex(int(j0) + 1, height, _wrapT)};
    return levelTexel(level, is[0], js[0]) * ((1.0 - alpha) * (1.0 - beta)) +
           levelTexel(level, is[1], js[0]) * (alpha * (1.0 - beta)) +
           levelTexel(level, is[0], js[1]) * ((1.0 - alpha) * beta) +
           levelTexel(level, is[1], js[1]) * (alpha * beta);
}

osg::Vec4d TextureSampler::filtered(int level, bool nearestFilter, double s, double t) const
{
    return nearestFilter ? nearest(level, s, t) : bilinear(level, s, t);
}

osg::Vec4d TextureSampler::sample(const osg::Vec2d& st) const
{
    return formatted(filtered(0, _nearest, st.x(), st.y()));
}

osg::Vec4d TextureSampler::sample(const osg::Vec2d& st, double lod) const
{
    if (!(lod > 0.0)) return sample(st);
    const double s = st.x(), t = st.y();
    switch (_minFilter)
    {
    case osg::Texture::NEAREST:
    case osg::Texture::LINEAR:
        return formatted(filtered(0, _minFilter == osg::Texture::NEAREST, s, t));
    default:
        break;
    }
    const bool nearestInLevel = _minFilter == osg::Texture::NEAREST_MIPMAP_NEAREST ||
                                _minFilter == osg::Texture::NEAREST_MIPMAP_LINEAR;
    const int last = levelCount() - 1;
    if (_minFilter == osg::Texture::NEAREST_MIPMAP_NEAREST ||
        _minFilter == osg::Texture::LINEAR_MIPMAP_NEAREST)
    {
        const int level = lod <= 0.5 ? 0 : std::min(int(std::ceil(lod + 0.5)) - 1, last);
        return formatted(filtered(level, nearestInLevel, s, t));
    }
    const double clamped = std::min(lod, double(last));
    const int level0 = int(std::floor(clamped));
    const int level1 = std::min(level0 + 1, last);
    const osg::Vec4d upper = filtered(level0, nearestInLevel, s, t);
    if (level1 == level0) return formatted(upper);
    const double fraction = clamped - double(level0);
    return formatted(upper * (1.0 - fraction) + filtered(level1, nearestInLevel, s, t) * fraction);
}

osg::Vec4d TextureSampler::formatted(osg::Vec4d value) const
{
    switch (_format)
    {
    case TexelFormat::Alpha:
        value.set(0.0, 0.0, 0.0, value.w());
        break;
    case TexelFormat::Luminance:
    case TexelFormat::Rgb:
        value.w() = 1.0;
        break;
    case TexelFormat::LuminanceAlpha:
    case TexelFormat::Rgba:
        break;
    }
    return value;
}

} // namespace osgrt::reference
