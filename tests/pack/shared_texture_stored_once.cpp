// A texture used by three drawables is one directory entry with its texels stored once; two
// texture objects over one image with the same sampling are one entry; with different wrap
// modes they are two entries sharing one copy of the texels.

#include "CollectTestSupport.h"
#include "PackTestScene.h"
#include "SceneLayoutDecoder.h"

#include <pack/ScenePacker.h>

#include <osg/Texture2D>

namespace
{

osgrt::CollectedScene threeTexturedDrawables(const osg::ref_ptr<osg::Texture>& a,
                                             const osg::ref_ptr<osg::Texture>& b,
                                             const osg::ref_ptr<osg::Texture>& c)
{
    osgrt::CollectedScene scene;
    osgrt_test::addTexturedTriangles(scene, {a, b, c});
    return scene;
}

bool pack(const osgrt::CollectedScene& scene, osgrt::PackedScene& packed)
{
    std::string error;
    const bool ok = osgrt::packScene(scene, 1 << 20, packed, error);
    if (!ok) FAIL("packScene failed: " + error);
    return ok;
}

} // namespace

int main()
{
    const osg::ref_ptr<osg::Texture> texture = osgrt_test::makeTestTexture(
        GL_RGBA, 5, 3, 7, osg::Texture::REPEAT, osg::Texture::REPEAT, osg::Texture::LINEAR);

    // One osg::Texture on three drawables.
    {
        osgrt::PackedScene packed;
        if (pack(threeTexturedDrawables(texture, texture, texture), packed))
        {
            CHECK_EQ(packed.textureCount, 1);
            CHECK_EQ(packed.stats.textureImages, 1u);
            CHECK_EQ(packed.stats.texturesShared, 2u);
            CHECK_EQ(packed.buffer(osgrt::PackedBufferId::textureTexels).slotCount, 15u);
            CHECK_EQ(packed.stats.bytes(osgrt::PackedBufferId::textureTexels), 60u);
            const osgrt_test::SceneLayoutDecoder decoder(packed);
            for (int d = 0; d < 3; ++d)
                CHECK_EQ(decoder.drawable(d).textureIndex, 0);
        }
    }

    // Another Texture2D over the same image with the same sampling: still one entry.
    {
        osg::ref_ptr<osg::Texture2D> twin =
            new osg::Texture2D(const_cast<osg::Image*>(texture->getImage(0)));
        twin->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
        twin->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
        twin->setFilter(osg::Texture::MIN_FILTER, texture->getFilter(osg::Texture::MIN_FILTER));
        osgrt::PackedScene packed;
        if (pack(threeTexturedDrawables(texture, twin.get(), texture), packed))
        {
            CHECK_EQ(packed.textureCount, 1);
            CHECK_EQ(packed.buffer(osgrt::PackedBufferId::textureTexels).slotCount, 15u);
        }
    }

    // Same image, other wrap mode: two entries, one copy of the texels.
    {
        osg::ref_ptr<osg::Texture2D> clamped =
            new osg::Texture2D(const_cast<osg::Image*>(texture->getImage(0)));
        clamped->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
        clamped->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
        clamped->setFilter(osg::Texture::MIN_FILTER, texture->getFilter(osg::Texture::MIN_FILTER));
        osgrt::PackedScene packed;
        if (pack(threeTexturedDrawables(texture, clamped.get(), texture), packed))
        {
            CHECK_EQ(packed.textureCount, 2);
            CHECK_EQ(packed.stats.textureImages, 1u);
            CHECK_EQ(packed.buffer(osgrt::PackedBufferId::textureTexels).slotCount, 15u);
            const osgrt_test::SceneLayoutDecoder decoder(packed);
            const osgrt_test::DecodedTexture first = decoder.texture(0),
                                             second = decoder.texture(1);
            CHECK_EQ(first.texelOffset, second.texelOffset);
            CHECK_EQ(first.wrapS, GL_REPEAT);
            CHECK_EQ(second.wrapS, GL_CLAMP_TO_EDGE);
            CHECK_EQ(decoder.drawable(0).textureIndex, decoder.drawable(2).textureIndex);
            CHECK(decoder.drawable(0).textureIndex != decoder.drawable(1).textureIndex);
        }
    }
    return osgrt_test::finishChecks("shared_texture_stored_once");
}
