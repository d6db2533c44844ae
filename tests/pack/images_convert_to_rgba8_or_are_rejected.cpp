// Every accepted pixel format and data type converts to the RGBA8 GL would make of it, row
// padding skipped; compressed, packed-type, half-float, 3-D and empty images are refused with
// a reason naming the problem, and so are textures of targets other than 1-D and 2-D, or
// without an image, each of which packs its drawable untextured.

#include "CollectTestSupport.h"
#include "PackTestScene.h"

#include <pack/ImageToRGBA8.h>
#include <pack/TextureTable.h>

#include <osg/Texture1D>
#include <osg/Texture2D>
#include <osg/Texture3D>
#include <osg/TextureRectangle>

#include <cmath>
#include <vector>

#ifndef GL_RG
#define GL_RG 0x8227
#endif

namespace
{

void checkConverts(GLenum format, GLenum type, const char* name)
{
    const int width = 3, height = 2, seed = 11;
    const osg::ref_ptr<osg::Image> image =
        osgrt_test::makeTestImage(format, type, width, height, seed);
    std::string reason;
    CHECK(osgrt::canConvertImageToRGBA8(*image, reason));
    std::vector<unsigned char> out(4 * width * height);
    osgrt::convertImageToRGBA8(*image, out.data());
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
        {
            const unsigned char* texel = &out[4 * (t * width + s)];
            const osgrt_test::Texel got = {texel[0], texel[1], texel[2], texel[3]};
            const osgrt_test::Texel expected = osgrt_test::expectedTexel(format, seed, s, t);
            osgrt_test::report(got == expected, __FILE__, __LINE__,
                               std::string(name) + " texel (" + std::to_string(s) + "," +
                                   std::to_string(t) + ") converts as GL expands it");
        }
}

void checkRejected(const osg::Image& image, const std::string& expectedReason)
{
    std::string reason;
    CHECK(!osgrt::canConvertImageToRGBA8(image, reason));
    osgrt_test::report(reason.find(expectedReason) != std::string::npos, __FILE__, __LINE__,
                       "reason '" + reason + "' mentions '" + expectedReason + "'");
}

void checkTextureRejected(const osg::Texture& texture, const std::string& expectedReason)
{
    osgrt::TextureTable table;
    std::string reason;
    CHECK_EQ(table.add(texture, reason), -1);
    osgrt_test::report(reason.find(expectedReason) != std::string::npos, __FILE__, __LINE__,
                       "reason '" + reason + "' mentions '" + expectedReason + "'");
    // Asking again gives the same answer, without a new entry.
    std::string again;
    CHECK_EQ(table.add(texture, again), -1);
    CHECK_EQ(again, reason);
    CHECK(table.textures().empty());
}

} // namespace

int main()
{
    const GLenum formats[] = {GL_RGBA,  GL_RGB, GL_BGRA, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                              GL_ALPHA, GL_RED, GL_RG};
    const char* formatNames[] = {"RGBA",  "RGB", "BGRA", "BGR", "LUMINANCE", "LUMINANCE_ALPHA",
                                 "ALPHA", "RED", "RG"};
    const GLenum types[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT};
    const char* typeNames[] = {"/ubyte", "/ushort", "/float"};
    for (int f = 0; f < 9; ++f)
        for (int t = 0; t < 3; ++t)
            checkConverts(formats[f], types[t],
                          (std::string(formatNames[f]) + typeNames[t]).c_str());

    // Floats outside [0, 1] clamp, NaN becomes 0.
    {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(1, 1, 1, GL_RGBA, GL_FLOAT);
        float* f = reinterpret_cast<float*>(image->data());
        f[0] = -0.5f;
        f[1] = 7.0f;
        f[2] = std::nanf("");
        f[3] = 0.5f;
        unsigned char out[4];
        osgrt::convertImageToRGBA8(*image, out);
        CHECK_EQ(int(out[0]), 0);
        CHECK_EQ(int(out[1]), 255);
        CHECK_EQ(int(out[2]), 0);
        CHECK_EQ(int(out[3]), 128);
    }

    {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(4, 4, 1, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_UNSIGNED_BYTE);
        checkRejected(*image, "is compressed");
    }
    {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(2, 2, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5);
        checkRejected(*image, "data type 0x8363");
    }
    {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(2, 2, 1, GL_RGBA, GL_HALF_FLOAT);
        checkRejected(*image, "data type 0x140b");
    }
    {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(2, 2, 3, GL_RGBA, GL_UNSIGNED_BYTE);
        checkRejected(*image, "3-D image (3 slices)");
    }
    {
        osg::ref_ptr<osg::Image> image = new osg::Image;
        image->allocateImage(2, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE);
        checkRejected(*image, "pixel format 0x1902");
    }
    checkRejected(*osg::ref_ptr<osg::Image>(new osg::Image), "has no pixel data");

    const osg::ref_ptr<osg::Image> rgb =
        osgrt_test::makeTestImage(GL_RGB, GL_UNSIGNED_BYTE, 2, 2, 5);
    checkTextureRejected(*osg::ref_ptr<osg::Texture>(new osg::TextureRectangle(rgb.get())),
                         "only 2-D and 1-D textures");
    checkTextureRejected(*osg::ref_ptr<osg::Texture>(new osg::Texture3D),
                         "only 2-D and 1-D textures");
    checkTextureRejected(*osg::ref_ptr<osg::Texture>(new osg::Texture2D), "has no image");
    checkTextureRejected(*osg::ref_ptr<osg::Texture>(new osg::Texture1D(rgb.get())),
                         "is 1-D but its image has 2 rows");

    // A 1-D texture packs as one row and ignores T wrapping.
    {
        const osg::ref_ptr<osg::Image> row =
            osgrt_test::makeTestImage(GL_RGBA, GL_UNSIGNED_BYTE, 5, 1, 6);
        osg::ref_ptr<osg::Texture1D> texture = new osg::Texture1D(row.get());
        texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_BORDER);
        osgrt::TextureTable table;
        std::string reason;
        CHECK_EQ(table.add(*texture, reason), 0);
        if (!table.textures().empty())
        {
            CHECK_EQ(table.textures()[0].height, 1);
            CHECK_EQ(int(table.textures()[0].wrapT), GL_CLAMP_TO_EDGE);
        }
    }
    return osgrt_test::finishChecks("images_convert_to_rgba8_or_are_rejected");
}
