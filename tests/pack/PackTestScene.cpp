#include "PackTestScene.h"

#include <osg/TexGen>
#include <osg/Texture2D>

#include <algorithm>
#include <cstring>

#ifndef GL_RG
#define GL_RG 0x8227
#endif

namespace osgrt_test
{

namespace
{

/// Channel c (0 R, 1 G, 2 B, 3 A) of texel (s, t) of image `seed`.
unsigned char channel(int seed, int s, int t, int c)
{
    return static_cast<unsigned char>((seed * 37 + s * 53 + t * 101 + c * 71 + 13) & 255);
}

/// For each component in memory order, the channel it stores.
std::vector<int> storedChannels(GLenum pixelFormat)
{
    switch (pixelFormat)
    {
    case GL_RGBA:
        return {0, 1, 2, 3};
    case GL_RGB:
        return {0, 1, 2};
    case GL_BGRA:
        return {2, 1, 0, 3};
    case GL_BGR:
        return {2, 1, 0};
    case GL_LUMINANCE:
        return {0};
    case GL_LUMINANCE_ALPHA:
        return {0, 3};
    case GL_ALPHA:
        return {3};
    case GL_RED:
        return {0};
    case GL_RG:
        return {0, 1};
    default:
        return {};
    }
}

void store(unsigned char* component, GLenum dataType, unsigned char byte)
{
    if (dataType == GL_UNSIGNED_BYTE)
        *component = byte;
    else if (dataType == GL_UNSIGNED_SHORT)
    {
        const unsigned short value = static_cast<unsigned short>(std::min(65535, byte * 257 + 100));
        std::memcpy(component, &value, sizeof(value));
    }
    else
    {
        const float value = (byte + 0.3f) / 255.0f;
        std::memcpy(component, &value, sizeof(value));
    }
}

osg::Vec3d corner(int v)
{
    switch (v)
    {
    case 0:
        return osg::Vec3d(0.0, 0.0, 0.0);
    case 1:
        return osg::Vec3d(1.25, 0.1, 0.3);
    default:
        return osg::Vec3d(0.2, 0.9, -0.4);
    }
}

osgrt::MaterialValues materialA()
{
    osgrt::MaterialValues m;
    m.ambient.set(0.2f, 0.2f, 0.2f, 1.0f);
    m.diffuse.set(0.8f, 0.7f, 0.6f, 1.0f);
    return m;
}

osgrt::MaterialValues materialB()
{
    osgrt::MaterialValues m;
    m.diffuse.set(0.1f, 0.1f, 0.12f, 1.0f);
    m.specular.set(1.0f, 1.0f, 1.0f, 1.0f);
    m.shininess = 64.0f;
    return m;
}

osgrt::MaterialValues materialC()
{
    osgrt::MaterialValues m;
    m.diffuse.set(0.5f, 0.5f, 0.5f, 1.0f);
    m.emission.set(0.05f, 0.0f, 0.0f, 1.0f);
    m.colorMode = osg::Material::AMBIENT_AND_DIFFUSE;
    return m;
}

/// A drawable of `triangles` triangles with positions, normals and a bound; optional texcoords
/// and colours. `d` varies the values between drawables.
osgrt::CollectedDrawable makeDrawable(const std::string& name, int d, int triangles,
                                      const osg::Vec3d& offset, bool texCoords, bool colors)
{
    osgrt::CollectedDrawable drawable;
    drawable.name = name;
    for (int t = 0; t < triangles; ++t)
        for (int v = 0; v < 3; ++v)
        {
            const osg::Vec3d base(d * 2.0 + 0.0123 * d, t * 0.75, 0.03125 * d);
            drawable.positions.push_back(base + corner(v) + offset);
            osg::Vec3d normal(0.1 * d, 0.2 * t - 0.3, 1.0);
            normal += osg::Vec3d(0.05, -0.05, 0.0) * v;
            normal.normalize();
            drawable.normals.push_back(normal);
            if (texCoords)
                drawable.texCoords.push_back(
                    osg::Vec2(0.25f * t + 0.5f * v - 0.3f, 1.1f - 0.4f * v + 0.07f * d));
            if (colors)
                drawable.colors.push_back(
                    osg::Vec4(0.1f * v + 0.2f, 0.3f + 0.05f * t, 0.9f - 0.1f * d, 1.0f));
        }
    for (const osg::Vec3d& p : drawable.positions)
        drawable.worldBound.expandBy(p);
    drawable.material = materialA();
    drawable.lightingEnabled = true;
    return drawable;
}

} // namespace

osg::ref_ptr<osg::Image> makeTestImage(GLenum pixelFormat, GLenum dataType, int width, int height,
                                       int seed)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    // Packing 4, so narrow RGB rows carry padding the packer must skip.
    image->allocateImage(width, height, 1, pixelFormat, dataType, 4);
    std::memset(image->data(), 0xEE, image->getTotalSizeInBytes());
    const std::vector<int> channels = storedChannels(pixelFormat);
    const std::size_t componentBytes = dataType == GL_UNSIGNED_BYTE    ? 1
                                       : dataType == GL_UNSIGNED_SHORT ? 2
                                                                       : 4;
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
        {
            unsigned char* pixel = image->data(s, t);
            for (std::size_t k = 0; k < channels.size(); ++k)
                store(pixel + k * componentBytes, dataType, channel(seed, s, t, channels[k]));
        }
    image->setFileName("test-image-" + std::to_string(seed));
    return image;
}

Texel expectedTexel(GLenum pixelFormat, int seed, int s, int t)
{
    const unsigned char r = channel(seed, s, t, 0), g = channel(seed, s, t, 1),
                        b = channel(seed, s, t, 2), a = channel(seed, s, t, 3);
    switch (pixelFormat)
    {
    case GL_RGBA:
    case GL_BGRA:
        return {r, g, b, a};
    case GL_RGB:
    case GL_BGR:
        return {r, g, b, 255};
    case GL_LUMINANCE:
        return {r, r, r, 255};
    case GL_LUMINANCE_ALPHA:
        return {r, r, r, a};
    case GL_ALPHA:
        return {0, 0, 0, a};
    case GL_RED:
        return {r, 0, 0, 255};
    case GL_RG:
        return {r, g, 0, 255};
    default:
        return {0, 0, 0, 0};
    }
}

osg::ref_ptr<osg::Texture> makeTestTexture(GLenum pixelFormat, int width, int height, int seed,
                                           osg::Texture::WrapMode wrapS,
                                           osg::Texture::WrapMode wrapT,
                                           osg::Texture::FilterMode magFilter,
                                           osg::Texture::FilterMode minFilter)
{
    osg::ref_ptr<osg::Texture2D> texture =
        new osg::Texture2D(makeTestImage(pixelFormat, GL_UNSIGNED_BYTE, width, height, seed));
    texture->setWrap(osg::Texture::WRAP_S, wrapS);
    texture->setWrap(osg::Texture::WRAP_T, wrapT);
    texture->setFilter(osg::Texture::MAG_FILTER, magFilter);
    texture->setFilter(osg::Texture::MIN_FILTER, minFilter);
    texture->setName("texture-" + std::to_string(seed));
    return texture;
}

osgrt::CollectedScene makeMixedScene(const osg::Vec3d& offset)
{
    osgrt::CollectedScene scene;

    osgrt::CollectedLight headlight;
    headlight.source = osgrt::CollectedLight::Source::Headlight;
    headlight.eyeRelative = true;
    headlight.lightNum = 0;
    headlight.position.set(0.0, 0.0, 1.0, 0.0);
    headlight.ambient.set(0.0f, 0.0f, 0.0f, 1.0f);
    headlight.diffuse.set(1.0f, 1.0f, 1.0f, 1.0f);
    headlight.specular.set(1.0f, 1.0f, 1.0f, 1.0f);
    scene.lights.push_back(headlight);

    osgrt::CollectedLight spot;
    spot.lightNum = 1;
    spot.name = "spot";
    spot.position = osg::Vec4d(osg::Vec3d(3.5, -2.25, 5.125) + offset, 1.0);
    osg::Vec3d direction(-0.5, 0.25, -1.0);
    direction.normalize();
    spot.spotDirection = direction;
    spot.ambient.set(0.1f, 0.1f, 0.1f, 1.0f);
    spot.diffuse.set(0.9f, 0.8f, 0.7f, 1.0f);
    spot.specular.set(0.5f, 0.5f, 0.5f, 1.0f);
    spot.constantAttenuation = 1.0f;
    spot.linearAttenuation = 0.05f;
    spot.quadraticAttenuation = 0.002f;
    spot.spotExponent = 4.0f;
    spot.spotCutoff = 30.0f;
    scene.lights.push_back(spot);

    const osg::ref_ptr<osg::Texture> crateTexture = makeTestTexture(
        GL_RGB, 4, 3, 1, osg::Texture::REPEAT, osg::Texture::REPEAT, osg::Texture::LINEAR);
    const osg::ref_ptr<osg::Texture> decalTexture =
        makeTestTexture(GL_LUMINANCE_ALPHA, 2, 2, 2, osg::Texture::MIRROR, osg::Texture::MIRROR,
                        osg::Texture::NEAREST);

    scene.drawables.push_back(makeDrawable("floor", 0, 2, offset, false, false));

    osgrt::CollectedDrawable mirror = makeDrawable("mirror", 1, 2, offset, false, false);
    mirror.material = materialB();
    mirror.reflectionCoefficient = 0.9f;
    mirror.twoSidedLighting = true;
    scene.drawables.push_back(mirror);

    osgrt::CollectedDrawable crate = makeDrawable("crate", 2, 4, offset, true, false);
    crate.texture = crateTexture;
    scene.drawables.push_back(crate);

    osgrt::CollectedDrawable painted = makeDrawable("painted", 3, 3, offset, false, true);
    painted.material = materialC();
    painted.normalsGenerated = true;
    painted.lightModelAmbient.set(0.3f, 0.25f, 0.2f, 1.0f);
    scene.drawables.push_back(painted);

    osgrt::CollectedDrawable decal = makeDrawable("decal", 4, 1, offset, true, true);
    decal.texture = decalTexture;
    decal.texEnvMode = osg::TexEnv::DECAL;
    decal.texEnvColor.set(0.1f, 0.2f, 0.3f, 0.4f);
    decal.texGen = new osg::TexGen;
    decal.lightingEnabled = false;
    scene.drawables.push_back(decal);

    osgrt::CollectedDrawable crate2 = makeDrawable("crate2", 5, 2, offset, true, false);
    crate2.texture = crateTexture;
    scene.drawables.push_back(crate2);
    return scene;
}

GLenum distinctTextureFormat(int i)
{
    const GLenum formats[] = {GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                              GL_BGR, GL_BGRA, GL_ALPHA};
    return formats[i % 7];
}

std::vector<osg::ref_ptr<osg::Texture>> makeDistinctTextures(int count)
{
    const osg::Texture::WrapMode wraps[] = {osg::Texture::REPEAT, osg::Texture::MIRROR,
                                            osg::Texture::CLAMP_TO_EDGE,
                                            osg::Texture::CLAMP_TO_BORDER, osg::Texture::CLAMP};
    std::vector<osg::ref_ptr<osg::Texture>> textures;
    for (int i = 0; i < count; ++i)
    {
        osg::ref_ptr<osg::Texture> texture = makeTestTexture(
            distinctTextureFormat(i), 1 + (i * 3) % 7, 1 + (i * 2) % 5, 100 + i, wraps[i % 5],
            wraps[(i + 2) % 5], i % 2 ? osg::Texture::NEAREST : osg::Texture::LINEAR);
        texture->setBorderColor(osg::Vec4d(0.125 * (i % 8), 0.5, 1.0 - 0.0625 * i, 0.75));
        textures.push_back(texture);
    }
    return textures;
}

void addTexturedTriangles(osgrt::CollectedScene& scene,
                          const std::vector<osg::ref_ptr<osg::Texture>>& textures)
{
    for (std::size_t i = 0; i < textures.size(); ++i)
    {
        osgrt::CollectedDrawable drawable =
            makeDrawable("textured-" + std::to_string(i), int(scene.drawables.size()), 1,
                         osg::Vec3d(), true, false);
        drawable.texture = textures[i];
        scene.drawables.push_back(drawable);
    }
}

} // namespace osgrt_test
