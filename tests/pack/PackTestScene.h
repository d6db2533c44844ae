#ifndef OSGRT_TESTS_PACK_PACKTESTSCENE_H
#define OSGRT_TESTS_PACK_PACKTESTSCENE_H

// Hand-built CollectedScenes and test images for the pack tests. The scenes are written
// directly as stage 1's output (no scene graph, no collector), so every value a test expects
// back from the packed buffers is known here.

#include <collect/CollectedScene.h>

#include <osg/Image>
#include <osg/Texture>
#include <osg/Vec3d>

#include <array>
#include <vector>

namespace osgrt_test
{

using Texel = std::array<unsigned char, 4>;

/// An image of the given format and type whose texels encode (seed, s, t) so that no two
/// neighbours or images are alike; GL_UNSIGNED_SHORT and GL_FLOAT images hold values that round
/// back to the same bytes (byte * 257 + 100, (byte + 0.3) / 255).
osg::ref_ptr<osg::Image> makeTestImage(GLenum pixelFormat, GLenum dataType, int width, int height,
                                       int seed);

/// What GL's RGBA8 expansion of texel (s, t) of makeTestImage(pixelFormat, any type, ...,
/// seed) is, worked out from the encoding rather than by reading the image.
Texel expectedTexel(GLenum pixelFormat, int seed, int s, int t);

/// A Texture2D over makeTestImage(pixelFormat, GL_UNSIGNED_BYTE, width, height, seed). The
/// minification filter defaults to GL_LINEAR, which packs level 0 only (OSG's own default,
/// GL_LINEAR_MIPMAP_LINEAR, adds the mipmap levels; the mipmap tests ask for it).
osg::ref_ptr<osg::Texture>
makeTestTexture(GLenum pixelFormat, int width, int height, int seed, osg::Texture::WrapMode wrapS,
                osg::Texture::WrapMode wrapT, osg::Texture::FilterMode magFilter,
                osg::Texture::FilterMode minFilter = osg::Texture::LINEAR);

/// Several drawables and two lights, everything at `offset` from where it would otherwise be:
///  0 "floor"    2 triangles, untextured, material A
///  1 "mirror"   2 triangles, untextured, material B, reflection 0.9, two-sided lighting
///  2 "crate"    4 triangles, texture 0 (RGB 4x3, REPEAT, LINEAR), material A
///  3 "painted"  3 triangles, vertex colours, material C (AMBIENT_AND_DIFFUSE), flat normals
///  4 "decal"    1 triangle, texture 1 (LUMINANCE_ALPHA 2x2, MIRROR, NEAREST), vertex colours,
///               material A with TexEnv DECAL, a TexGen, unlit
///  5 "crate2"   2 triangles, texture 0 again, material A
/// Lights: osgviewer's headlight (eye-relative, directional) and a world spot light.
/// Materials A, B, C, A+DECAL: 4 distinct of 6 drawables.
osgrt::CollectedScene makeMixedScene(const osg::Vec3d& offset = osg::Vec3d());

/// `count` distinct textures cycling through formats (RGB, RGBA, LUMINANCE, LUMINANCE_ALPHA,
/// BGR, BGRA, ALPHA), sizes (1x1 up to 7x5), all wrap modes and both filters.
std::vector<osg::ref_ptr<osg::Texture>> makeDistinctTextures(int count);

/// Appends one textured triangle per texture to `scene` (drawable name "textured-<i>").
void addTexturedTriangles(osgrt::CollectedScene& scene,
                          const std::vector<osg::ref_ptr<osg::Texture>>& textures);

/// The pixel format makeDistinctTextures gave texture i.
GLenum distinctTextureFormat(int i);

} // namespace osgrt_test

#endif
