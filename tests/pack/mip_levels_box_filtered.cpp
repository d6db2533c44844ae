// Mipmap levels at pack time: a texture whose minification filter mipmaps gets GL's full chain
// (max(1, size >> l) down to 1 x 1), each level the rounded 2 x 2 box mean of the one above,
// checked against means worked out here from the image's bytes (odd sizes: every source texel
// counted once); a GL_LINEAR texture gets level 0 only, also when it shares an image with a
// mipmapped one, and the stats count the added texels.

#include "CollectTestSupport.h"
#include "PackTestScene.h"
#include "SceneLayoutDecoder.h"

#include <pack/ScenePacker.h>

#include <osg/Texture2D>

#include <array>
#include <string>
#include <vector>

namespace
{

using Texel = std::array<unsigned char, 4>;

/// An RGBA8 image whose texel (s, t) channel c is `value(s, t, c)`.
template <typename Value> osg::ref_ptr<osg::Image> makeImage(int width, int height, Value value)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(width, height, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
            for (int c = 0; c < 4; ++c)
                image->data(s, t)[c] = (unsigned char)(value(s, t, c));
    return image;
}

osg::ref_ptr<osg::Texture> makeTexture(osg::Image* image, osg::Texture::FilterMode minFilter)
{
    osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
    texture->setFilter(osg::Texture::MIN_FILTER, minFilter);
    return texture;
}

/// Rounded mean of the given bytes: (sum + n / 2) / n.
unsigned char mean(const std::vector<int>& values)
{
    int sum = 0;
    for (int v : values)
        sum += v;
    const int n = int(values.size());
    return (unsigned char)((sum + n / 2) / n);
}

bool pack(const osgrt::CollectedScene& scene, osgrt::PackedScene& packed)
{
    std::string error;
    const bool ok = osgrt::packScene(scene, 1 << 20, packed, error);
    if (!ok) FAIL("packScene failed: " + error);
    return ok;
}

void checkLevelExtents(const osgrt_test::SceneLayoutDecoder& decoder,
                       const osgrt_test::DecodedTexture& texture,
                       const std::vector<std::array<int, 2>>& extents)
{
    CHECK_EQ(texture.levelCount, int(extents.size()));
    if (texture.levelCount != int(extents.size())) return;
    int offset = texture.texelOffset;
    for (int level = 0; level < texture.levelCount; ++level)
    {
        const osgrt_test::DecodedTexture at = decoder.textureLevel(texture, level);
        CHECK_EQ(at.width, extents[std::size_t(level)][0]);
        CHECK_EQ(at.height, extents[std::size_t(level)][1]);
        // Each level right after the one above it.
        CHECK_EQ(at.texelOffset, offset);
        offset += at.width * at.height;
    }
}

} // namespace

int main()
{
    // 4 x 2: level 1 is 2 x 1, level 2 is 1 x 1. The values make most means round.
    const auto even = [](int s, int t, int c) { return 10 + 37 * s + 101 * t + 3 * c + s * t; };
    osg::ref_ptr<osg::Image> evenImage = makeImage(4, 2, even);
    // 5 x 3: level 1 is 2 x 1 (texel 0 covers s 0..1, texel 1 covers s 2..4, both t 0..2),
    // level 2 is 1 x 1.
    const auto odd = [](int s, int t, int c) { return 200 - 31 * s - 17 * t + 5 * c; };
    osg::ref_ptr<osg::Image> oddImage = makeImage(5, 3, odd);

    {
        osgrt::CollectedScene scene;
        osgrt_test::addTexturedTriangles(
            scene, {makeTexture(evenImage.get(), osg::Texture::LINEAR_MIPMAP_LINEAR),
                    makeTexture(oddImage.get(), osg::Texture::NEAREST_MIPMAP_NEAREST),
                    makeTexture(evenImage.get(), osg::Texture::LINEAR)});
        osgrt::PackedScene packed;
        if (pack(scene, packed))
        {
            const osgrt_test::SceneLayoutDecoder decoder(packed);
            CHECK_EQ(packed.textureCount, 3);
            const osgrt_test::DecodedTexture evenTexture = decoder.texture(0);
            const osgrt_test::DecodedTexture oddTexture = decoder.texture(1);
            const osgrt_test::DecodedTexture linearTexture = decoder.texture(2);
            CHECK_EQ(evenTexture.minFilter, int(GL_LINEAR_MIPMAP_LINEAR));
            CHECK_EQ(oddTexture.minFilter, int(GL_NEAREST_MIPMAP_NEAREST));
            checkLevelExtents(decoder, evenTexture, {{4, 2}, {2, 1}, {1, 1}});
            checkLevelExtents(decoder, oddTexture, {{5, 3}, {2, 1}, {1, 1}});
            // Same image, GL_LINEAR: the same texels, no levels of its own to read.
            CHECK_EQ(linearTexture.minFilter, int(GL_LINEAR));
            CHECK_EQ(linearTexture.levelCount, 1);
            CHECK_EQ(linearTexture.texelOffset, evenTexture.texelOffset);

            for (int c = 0; c < 4; ++c)
            {
                if (evenTexture.levelCount != 3 || oddTexture.levelCount != 3) break;
                const osgrt_test::DecodedTexture even1 = decoder.textureLevel(evenTexture, 1);
                const osgrt_test::DecodedTexture even2 = decoder.textureLevel(evenTexture, 2);
                unsigned char level1[2];
                for (int i = 0; i < 2; ++i)
                {
                    level1[i] = mean({even(2 * i, 0, c), even(2 * i + 1, 0, c), even(2 * i, 1, c),
                                      even(2 * i + 1, 1, c)});
                    CHECK_EQ(int(decoder.texel(even1, i, 0)[std::size_t(c)]), int(level1[i]));
                }
                CHECK_EQ(int(decoder.texel(even2, 0, 0)[std::size_t(c)]),
                         int(mean({level1[0], level1[1]})));

                const osgrt_test::DecodedTexture odd1 = decoder.textureLevel(oddTexture, 1);
                const osgrt_test::DecodedTexture odd2 = decoder.textureLevel(oddTexture, 2);
                std::vector<int> left, right;
                for (int t = 0; t < 3; ++t)
                    for (int s = 0; s < 5; ++s)
                        (s < 2 ? left : right).push_back(odd(s, t, c));
                const unsigned char oddLevel1[2] = {mean(left), mean(right)};
                for (int i = 0; i < 2; ++i)
                    CHECK_EQ(int(decoder.texel(odd1, i, 0)[std::size_t(c)]), int(oddLevel1[i]));
                CHECK_EQ(int(decoder.texel(odd2, 0, 0)[std::size_t(c)]),
                         int(mean({oddLevel1[0], oddLevel1[1]})));
            }

            // Levels add 2 + 1 texels to each image: 6 texels, 24 bytes.
            const osgrt::PackStats& stats = packed.stats;
            CHECK_EQ(stats.mipmappedImages, 2u);
            CHECK_EQ(stats.mipTexels, 6u);
            CHECK_EQ(stats.texels, 8u + 15u + 6u);
            CHECK(stats.report().find("\n    mipmap levels               24 bytes  2 images with "
                                      "levels, 6 texels\n") != std::string::npos);
        }
    }

    // Textures that do not mipmap get no levels at all.
    {
        osgrt::CollectedScene scene;
        osgrt_test::addTexturedTriangles(scene,
                                         {makeTexture(evenImage.get(), osg::Texture::LINEAR),
                                          makeTexture(oddImage.get(), osg::Texture::NEAREST)});
        osgrt::PackedScene packed;
        if (pack(scene, packed))
        {
            const osgrt_test::SceneLayoutDecoder decoder(packed);
            checkLevelExtents(decoder, decoder.texture(0), {{4, 2}});
            checkLevelExtents(decoder, decoder.texture(1), {{5, 3}});
            CHECK_EQ(packed.stats.mipTexels, 0u);
            CHECK_EQ(packed.stats.mipmappedImages, 0u);
            CHECK_EQ(packed.buffer(osgrt::PackedBufferId::textureTexels).slotCount, 8u + 15u);
        }
    }
    return osgrt_test::finishChecks("mip_levels_box_filtered");
}
