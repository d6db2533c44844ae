// Tries to write an 8-bit RGB image (what osgViewer::ScreenCaptureHandler captures) as .exr
// and says which libosgDB and exr plugin it used. Built without an RPATH, so the caller picks
// the OpenSceneGraph it runs against with LD_LIBRARY_PATH and OSG_LIBRARY_PATH: the stock
// test runs it against Debian's libraries to show that the stock build cannot save an
// 8-bit .exr (osg-patches/0002-exr-build-with-OpenEXR-3.patch and
// osg-patches/0003-exr-writer-8-bit-rows-and-errors.patch fix that), and against the fork
// to show that the probe does tell success from failure.
// Usage: exr_8bit_write_probe FILE.exr
// Exit status: 0 written, 1 not written, 2 usage error.

#include "loaded_library.h"

#include <osg/Image>
#include <osg/ref_ptr>
#include <osgDB/Registry>

#include <cstring>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::cerr << "usage: " << argv[0] << " FILE.exr\n";
        return 2;
    }
    const std::string file = argv[1];

    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(4, 3, 1, GL_RGB, GL_UNSIGNED_BYTE);
    for (unsigned int i = 0; i < image->getTotalSizeInBytes(); ++i)
        image->data()[i] = static_cast<unsigned char>(i * 21);

    const osgDB::ReaderWriter::WriteResult result =
        osgDB::Registry::instance()->writeImage(*image, file, nullptr);

    const std::string plugin = osgrt_test::loadedLibraryPath("osgdb_exr.so");
    std::cout << "libosgDB:   " << osgrt_test::loadedLibraryPath("libosgDB.so") << "\n"
              << "exr plugin: " << (plugin.empty() ? "none loaded" : plugin) << "\n"
              << "write " << file << ": " << (result.success() ? "written" : "failed")
              << (result.message().empty() ? "" : " (" + result.message() + ")") << std::endl;
    return result.success() ? 0 : 1;
}
