#ifndef OSGRT_REFERENCE_TEXTURESAMPLER_H
#define OSGRT_REFERENCE_TEXTURESAMPLER_H

#include <osg/Image>
#include <osg/Texture>
#include <osg/Vec2d>
#include <osg/Vec4d>

#include <string>
#include <vector>

namespace osgrt::reference
{

/// Which of R, G, B, A a texture's base internal format holds, as the texture functions
/// (TexEnvFunction.h) need to know it (GL 2.1 spec, 3.8.13). It is taken from the image's pixel
/// format (OSG's default internal-format mode, USE_IMAGE_DATA_FORMAT, does the same); GL_RED and
/// GL_RG count as RGB with the missing components 0.
enum class TexelFormat
{
    Alpha,
    Luminance,
    LuminanceAlpha,
    Rgb,
    Rgba
};

/// Sampling of a 2-D texture's level-0 image with its magnification filter and wrap modes, as
/// GL 2.1 spec 3.8.8 defines them for a texture of width W and height H at (s, t). GL_NEAREST:
///   i = floor(s W), j = floor(t H) (for CLAMP, s = 1 gives i = W - 1), tau = T[i,j];
/// GL_LINEAR:
///   u = s W, v = t H,  i0 = floor(u - 1/2), j0 = floor(v - 1/2),  alpha = frac(u - 1/2),
///   beta = frac(v - 1/2), i1 = i0 + 1, j1 = j0 + 1,
///   tau = (1-alpha)(1-beta) T[i0,j0] + alpha(1-beta) T[i1,j0] + (1-alpha)beta T[i0,j1]
///         + alpha beta T[i1,j1],
/// with the wrap modes of 3.8.7 applied: REPEAT uses frac(s) and takes the indices mod W;
/// CLAMP_TO_EDGE clamps the indices to [0, W-1]; MIRRORED_REPEAT first maps s to frac(s) or
/// 1 - frac(s) for even or odd floor(s), then clamps to the edge; CLAMP clamps s to [0, 1] and
/// CLAMP_TO_BORDER leaves it, and both take the border colour for indices outside [0, W-1].
///
/// sample(st) is always level 0 with the magnification filter, whatever the minification filter
/// says, as pass 2's sampleSceneTexture (shaders/scene_layout.glsl) does under lod=off.
/// sample(st, lod) is lod=cones: lod <= 0 as sample(st); above 0 the minification filter:
/// GL_NEAREST and GL_LINEAR on level 0, a GL_*_MIPMAP_* filter on the mipmap levels (GL 4.6
/// 8.14.3: MIPMAP_NEAREST the level ceil(lod + 1/2) - 1, MIPMAP_LINEAR the levels floor(lod) and
/// the next blended by frac(lod), lod clamped to the last level; NEAREST_/LINEAR_ inside each).
/// The levels are GL's chain, max(1, W >> l) x max(1, H >> l) down to 1 x 1, built here in
/// double by the box filter the packer uses (plugin/pack/MipLevels.h: texel i of the next level
/// averages source texels floor(i W / w) .. floor((i + 1) W / w) - 1, each axis), without the
/// packer's RGBA8 rounding per level. Image row j is
/// texel row j (t grows with it): glTexImage2D's first row is t = 0, and OSG uploads osg::Image
/// rows in memory order whatever the image's origin says.
class TextureSampler
{
public:
    /// `texture` may be null (no texture). Only osg::Texture2D with an image is sampled.
    explicit TextureSampler(const osg::Texture* texture);

    /// True when there is a texture this sampler can sample.
    bool valid() const { return _image.valid(); }
    /// Why an existing texture cannot be sampled (empty when valid or when there is none).
    const std::string& unsupportedReason() const { return _unsupportedReason; }
    TexelFormat format() const { return _format; }

    /// Filtered RGBA at texture coordinate (s, t); components a format lacks read as GL's
    /// defaults (colour 0 for Alpha, alpha 1 for colour-only formats).
    osg::Vec4d sample(const osg::Vec2d& st) const;
    /// Filtered RGBA at (s, t) with GL's level of detail `lod` (see above).
    osg::Vec4d sample(const osg::Vec2d& st, double lod) const;

    /// Level 0's size (texel counts for the ray cones' texel area).
    int width() const { return _image.valid() ? _image->s() : 0; }
    int height() const { return _image.valid() ? _image->t() : 0; }
    /// Levels the minification filter reads: the full chain when it mipmaps, else 1.
    int levelCount() const { return 1 + int(_levels.size()); }

private:
    /// A mipmap level below level 0, unformatted texels (texel(i, j) values averaged).
    struct Level
    {
        int width = 0;
        int height = 0;
        std::vector<osg::Vec4d> texels;
    };

    osg::Vec4d texel(int i, int j) const;
    osg::Vec4d levelTexel(int level, int i, int j) const;
    osg::Vec4d nearest(int level, double s, double t) const;
    osg::Vec4d bilinear(int level, double s, double t) const;
    osg::Vec4d filtered(int level, bool nearestFilter, double s, double t) const;
    osg::Vec4d formatted(osg::Vec4d value) const;
    void buildLevels();
    /// Index of texel i along an axis of `size` texels under `wrap`, or -1 for "border".
    static int wrapIndex(int i, int size, osg::Texture::WrapMode wrap);
    static double wrapCoordinate(double s, osg::Texture::WrapMode wrap);

    osg::ref_ptr<const osg::Image> _image;
    std::string _unsupportedReason;
    TexelFormat _format = TexelFormat::Rgba;
    osg::Texture::WrapMode _wrapS = osg::Texture::REPEAT;
    osg::Texture::WrapMode _wrapT = osg::Texture::REPEAT;
    bool _nearest = false;
    osg::Texture::FilterMode _minFilter = osg::Texture::LINEAR;
    osg::Vec4d _borderColour;
    std::vector<Level> _levels;
};

} // namespace osgrt::reference

#endif
