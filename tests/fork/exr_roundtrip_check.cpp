// exr_roundtrip_float_and_8bit: writes images of each data type the exr plugin accepts with
// osgDB::writeImageFile, reads them back with osgDB::readImageFile and compares them with what
// was written. It proves
//   osg-patches/0002-exr-build-with-OpenEXR-3.patch: the fork has a working exr plugin built
//     against OpenEXR 3 (Debian's build has none);
//   osg-patches/0003-exr-writer-8-bit-rows-and-errors.patch: 8-bit images (also with padded
//     rows) are written, every data type keeps its row order, and a failed write or a corrupt
//     file is an error result instead of std::terminate.
// Usage: exr_roundtrip_check WORK_DIR; WORK_DIR is created if needed and its files are left
// there to inspect (a crash must not lose them, and must not litter /tmp).

#include "half_float.h"
#include "image_components.h"
#include "loaded_library.h"

#include <osg/Image>
#include <osg/ref_ptr>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

int failures = 0;

void check(bool ok, const std::string& what)
{
    std::cout << (ok ? "ok:   " : "FAIL: ") << what << std::endl;
    if (!ok) ++failures;
}

// A component value of pixel (s, t), component c, in the image's own scale: any float for
// GL_FLOAT, an exactly representable float for GL_HALF_FLOAT, an integer 0..255 for
// GL_UNSIGNED_BYTE.
using Pattern = std::function<float(int s, int t, int c)>;

struct Case
{
    std::string name;
    GLenum pixelFormat;
    GLenum dataType;
    int packing;
    Pattern pattern;
};

const int width = 7; // odd, so 8-bit RGB rows need padding at packing 4
const int height = 5;

osg::ref_ptr<osg::Image> makeImage(const Case& c)
{
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(width, height, 1, c.pixelFormat, c.dataType, c.packing);
    std::memset(image->data(), 0xcd, image->getTotalSizeInBytes()); // poison the row padding
    const int components = int(osg::Image::computeNumComponents(c.pixelFormat));
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
            for (int k = 0; k < components; ++k)
            {
                const float v = c.pattern(s, t, k);
                unsigned char* p = image->data(s, t);
                if (c.dataType == GL_FLOAT)
                    std::memcpy(p + k * sizeof(float), &v, sizeof(float));
                else if (c.dataType == GL_HALF_FLOAT)
                {
                    std::uint16_t h = 0;
                    if (!osgrt_test::exactFloatToHalf(v, h))
                    {
                        std::cerr << c.name << ": pattern value " << v << " is not a half\n";
                        std::exit(2);
                    }
                    std::memcpy(p + k * sizeof h, &h, sizeof h);
                }
                else
                    p[k] = static_cast<unsigned char>(v);
            }
    return image;
}

// What the exr file must hold for a written component: integer data normalised to [0,1].
float expectedValue(const Case& c, int s, int t, int k)
{
    const float v = c.pattern(s, t, k);
    return c.dataType == GL_UNSIGNED_BYTE ? v / 255.0f : v;
}

bool hasVaryingAlpha(const Case& c)
{
    if (osg::Image::computeNumComponents(c.pixelFormat) < 4) return false;
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
            if (expectedValue(c, s, t, 3) != 1.0f) return true;
    return false;
}

// Largest |read - expected| over the image relative to the allowed bound, comparing read row
// t with written row rowOf(t); > 1 means out of bounds. Float input may round to the
// nearest half; half input must come back bit-exact (half -> float -> half is lossless).
float worstError(const Case& c, const osg::Image& read, const std::function<int(int)>& rowOf,
                 std::string& where)
{
    const int components = int(osg::Image::computeNumComponents(read.getPixelFormat()));
    float worst = 0.0f;
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
            for (int k = 0; k < 4; ++k)
            {
                const int written = int(osg::Image::computeNumComponents(c.pixelFormat));
                const float expected = k < written ? expectedValue(c, s, rowOf(t), k) : 1.0f;
                float actual = 1.0f; // an RGB result carries alpha 1 implicitly
                if (k < components && !osgrt_test::readComponent(read, s, t, k, actual))
                {
                    where = "unreadable data type";
                    return INFINITY;
                }
                const float bound =
                    c.dataType == GL_HALF_FLOAT ? 0.0f : osgrt_test::halfRoundingBound(expected);
                const float error = std::fabs(actual - expected);
                const float ratio = bound > 0.0f ? error / bound : (error > 0.0f ? INFINITY : 0.0f);
                if (ratio > worst || std::isnan(actual))
                {
                    worst = std::isnan(actual) ? INFINITY : ratio;
                    std::ostringstream os;
                    os << "pixel (" << s << "," << t << ") component " << k << ": read " << actual
                       << ", expected " << expected << " +- " << bound;
                    where = os.str();
                }
            }
    return worst;
}

void roundTrip(const Case& c, const std::string& dir)
{
    const std::string file = dir + "/" + c.name + ".exr";
    osg::ref_ptr<osg::Image> written = makeImage(c);
    const bool saved = osgDB::writeImageFile(*written, file);
    check(saved, c.name + ": osgDB::writeImageFile(" + file + ")");
    if (!saved) return;
    osg::ref_ptr<osg::Image> read = osgDB::readRefImageFile(file);
    check(read.valid(), c.name + ": osgDB::readRefImageFile(" + file + ")");
    if (!read) return;

    check(read->s() == width && read->t() == height && read->r() == 1,
          c.name + ": size " + std::to_string(read->s()) + "x" + std::to_string(read->t()));
    check(read->getDataType() == GL_HALF_FLOAT, c.name + ": read back as GL_HALF_FLOAT");
    // The reader drops an alpha channel that is 1 everywhere and keeps any other.
    const GLenum format = hasVaryingAlpha(c) ? GL_RGBA : GL_RGB;
    check(read->getPixelFormat() == format,
          c.name + ": read back as " + (format == GL_RGBA ? "GL_RGBA" : "GL_RGB"));
    if (read->s() != width || read->t() != height) return;

    std::string where;
    const float worst = worstError(
        c, *read, [](int t) { return t; }, where);
    std::string flippedWhere;
    const bool flipped =
        worst > 1.0f && worstError(
                            c, *read, [](int t) { return height - 1 - t; }, flippedWhere) <= 1.0f;
    const std::string bound = c.dataType == GL_HALF_FLOAT
                                  ? "bit-exact"
                                  : "within half rounding (2^-11 relative, 2^-25 below 2^-14)";
    const std::string problem = worst <= 1.0f ? std::string()
                                : flipped     ? std::string(" (rows came back upside down)")
                                              : " (worst: " + where + ")";
    check(worst <= 1.0f, c.name + ": values " + bound + ", rows in order" + problem);
}

void writeToMissingDirectoryFails(const std::string& dir)
{
    const Case c{"rgb-ubyte", GL_RGB, GL_UNSIGNED_BYTE, 1, [](int, int, int) { return 128.0f; }};
    osg::ref_ptr<osg::Image> image = makeImage(c);
    const std::string file = dir + "/no-such-directory/image.exr";
    check(!osgDB::writeImageFile(*image, file), "write to " + file + " returns false");

    osgDB::ReaderWriter* rw = osgDB::Registry::instance()->getReaderWriterForExtension("exr");
    if (!rw) return;
    const osgDB::ReaderWriter::WriteResult result = rw->writeImage(*image, file, nullptr);
    check(result.status() == osgDB::ReaderWriter::WriteResult::ERROR_IN_WRITING_FILE,
          "the exr plugin reports ERROR_IN_WRITING_FILE for " + file);
    check(result.message().find(file) != std::string::npos,
          "its message names the file: '" + result.message() + "'");

    osg::ref_ptr<osg::Image> uintImage = new osg::Image;
    uintImage->allocateImage(width, height, 1, GL_RGB, GL_UNSIGNED_INT);
    const osgDB::ReaderWriter::WriteResult typeResult =
        rw->writeImage(*uintImage, dir + "/rgb-uint.exr", nullptr);
    check(!typeResult.success() && !typeResult.message().empty(),
          "an unsupported data type is a failed write with a reason: '" + typeResult.message() +
              "'");
}

void writeBytes(const std::string& file, const std::vector<char>& bytes)
{
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
}

void corruptFilesAreErrors(const std::string& dir)
{
    // A valid file big enough to have several compressed chunks, then cut in half.
    osg::ref_ptr<osg::Image> big = new osg::Image;
    big->allocateImage(256, 64, 1, GL_RGBA, GL_FLOAT);
    float* f = reinterpret_cast<float*>(big->data());
    for (unsigned int i = 0; i < 256u * 64u * 4u; ++i)
        f[i] = std::sin(float(i) * 0.37f) * 3.0f;
    const std::string whole = dir + "/whole.exr";
    check(osgDB::writeImageFile(*big, whole), "write " + whole);
    std::ifstream in(whole, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

    struct Corrupt
    {
        std::string name;
        std::vector<char> bytes;
    };
    std::vector<Corrupt> corrupt;
    corrupt.push_back(
        {"truncated", std::vector<char>(bytes.begin(), bytes.begin() + bytes.size() / 2)});
    std::vector<char> badHeader = {0x76, 0x2f, 0x31, 0x01}; // EXR magic number, then junk
    for (int i = 0; i < 200; ++i)
        badHeader.push_back(char(i * 7 + 3));
    corrupt.push_back({"bad-header", badHeader});
    corrupt.push_back({"magic-only", std::vector<char>(badHeader.begin(), badHeader.begin() + 4)});

    osgDB::ReaderWriter* rw = osgDB::Registry::instance()->getReaderWriterForExtension("exr");
    for (const Corrupt& c : corrupt)
    {
        const std::string file = dir + "/" + c.name + ".exr";
        writeBytes(file, c.bytes);
        // An uncaught OpenEXR exception would end the process here (std::terminate).
        check(!osgDB::readRefImageFile(file).valid(),
              c.name + " (" + std::to_string(c.bytes.size()) + " bytes): no image, no crash");
        if (rw)
            check(!rw->readImage(file, nullptr).validImage(),
                  c.name + ": the exr plugin returns an error result");
    }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: " << argv[0] << " WORK_DIR\n";
        return 2;
    }
    const std::string dir = argv[1];
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (error)
    {
        std::cerr << "cannot create " << dir << ": " << error.message() << "\n";
        return 2;
    }

    const std::vector<Case> cases = {
        // Values above 1, negative, tiny and large; every row different so a flip shows.
        {"rgba-float", GL_RGBA, GL_FLOAT, 1,
         [](int s, int t, int c)
         {
             switch (c)
             {
             case 0:
                 return -2.5f + 0.75f * float(s) + 0.01f * float(t);
             case 1:
                 return 0.1f + 1.7f * float(t);
             case 2:
                 return std::pow(10.0f, float(s - 3)) * (t % 2 ? -1.0f : 1.0f) * 3.14159f;
             default:
                 return 0.05f + 0.15f * float(t) + 0.01f * float(s);
             }
         }},
        {"rgb-float", GL_RGB, GL_FLOAT, 1,
         [](int s, int t, int c)
         {
             switch (c)
             {
             case 0:
                 return 0.37f * float(t) - 1.0f;
             case 1:
                 return 2.1f * float(s) + 0.001f;
             default:
                 return 0.01f * float((s + 1) * (t + 1));
             }
         }},
        {"rgba-half", GL_RGBA, GL_HALF_FLOAT, 1,
         [](int s, int t, int c)
         {
             switch (c)
             {
             case 0:
                 return 0.25f * float(s - 3) - 0.5f * float(t);
             case 1:
                 return 1.5f * float(t) + 0.125f * float(s);
             case 2:
                 return 64.0f - 2.0f * float(s * t);
             default:
                 return 0.125f * float(t + 1);
             }
         }},
        // Packing 4 with 7 pixels of 3 bytes: each row carries 3 bytes of padding.
        {"rgb-ubyte-padded", GL_RGB, GL_UNSIGNED_BYTE, 4,
         [](int s, int t, int c)
         {
             switch (c)
             {
             case 0:
                 return float(255 * t / (height - 1));
             case 1:
                 return float((40 * s) % 256);
             default:
                 return float((13 * s * t + 7) % 256);
             }
         }},
        {"rgba-ubyte", GL_RGBA, GL_UNSIGNED_BYTE, 1,
         [](int s, int t, int c)
         {
             switch (c)
             {
             case 0:
                 return float(255 - 60 * t);
             case 1:
                 return float(36 * s);
             case 2:
                 return float((s * 29 + t * 53) % 256);
             default:
                 return float(255 - 20 * s - 5 * t);
             }
         }},
    };

    for (const Case& c : cases)
        roundTrip(c, dir);

    const std::string plugin = osgrt_test::loadedLibraryPath("osgdb_exr.so");
    std::cout << "exr plugin: " << (plugin.empty() ? "none loaded" : plugin) << std::endl;
    std::cout << "libosgDB:   " << osgrt_test::loadedLibraryPath("libosgDB.so") << std::endl;
    const char* haveFork = std::getenv("OSGRT_HAVE_FORK");
    const char* prefix = std::getenv("OSGRT_OSG_PREFIX");
    if (haveFork && std::string(haveFork) == "ON" && prefix && *prefix)
        check(plugin.compare(0, std::strlen(prefix), prefix) == 0,
              std::string("the exr plugin is the fork's (under ") + prefix + ")");

    writeToMissingDirectoryFails(dir);
    corruptFilesAreErrors(dir);

    std::cout << (failures ? std::to_string(failures) + " check(s) failed" : "all checks passed")
              << std::endl;
    return failures ? 1 : 0;
}
