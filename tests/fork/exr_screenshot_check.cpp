// Checks a screenshot osgviewer saved as .exr (osgviewer_xvfb_screenshot_exr): it has the
// window's size, shows the scene and not only osgViewer's clear colour, and is upright.
// Together with the script it proves
// osg-patches/0004-ScreenCaptureHandler-capture-file-from-environment.patch (the file is where
// OSG_SCREEN_CAPTURE_FILE said) and osg-patches/0003-exr-writer-8-bit-rows-and-errors.patch
// (the 8-bit capture was written, bottom row last).
// Usage: exr_screenshot_check FILE.exr WIDTH HEIGHT top-left|top-right|bottom-left|bottom-right
// The last argument names the image quadrant the scene covers most (the scene's header
// comment says which); the opposite quadrant must show mostly clear colour.

#include "image_components.h"
#include "loaded_library.h"

#include <osg/Image>
#include <osg/ref_ptr>
#include <osgDB/ReadFile>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{

// osgViewer::View's default camera clear colour.
const float clearColour[3] = {0.2f, 0.2f, 0.4f};

// A pixel is clear colour within 8-bit quantisation plus half rounding (~1/255), and scene
// when some channel is clearly away from it.
bool isClear(const float rgb[3])
{
    for (int c = 0; c < 3; ++c)
        if (std::fabs(rgb[c] - clearColour[c]) > 2.0f / 255.0f) return false;
    return true;
}

bool isScene(const float rgb[3])
{
    for (int c = 0; c < 3; ++c)
        if (std::fabs(rgb[c] - clearColour[c]) > 0.1f) return true;
    return false;
}

struct Counts
{
    int pixels = 0;
    int scene = 0;
    int clear = 0;
    double sceneFraction() const { return pixels ? double(scene) / pixels : 0.0; }
};

} // namespace

int main(int argc, char** argv)
{
    if (argc != 5)
    {
        std::cerr << "usage: " << argv[0]
                  << " FILE.exr WIDTH HEIGHT top-left|top-right|bottom-left|bottom-right\n";
        return 2;
    }
    const std::string file = argv[1];
    const int width = std::atoi(argv[2]);
    const int height = std::atoi(argv[3]);
    const std::string corner = argv[4];
    const bool top = corner == "top-left" || corner == "top-right";
    const bool left = corner == "top-left" || corner == "bottom-left";
    if (!top && !left && corner != "bottom-right")
    {
        std::cerr << "unknown quadrant '" << corner << "'\n";
        return 2;
    }

    osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(file);
    const std::string plugin = osgrt_test::loadedLibraryPath("osgdb_exr.so");
    std::cout << "exr plugin: " << (plugin.empty() ? "none loaded" : plugin) << std::endl;
    if (!image)
    {
        std::cout << "FAIL: cannot read " << file << std::endl;
        return 1;
    }
    int failures = 0;
    std::cout << file << ": " << image->s() << "x" << image->t() << std::endl;
    if (image->s() != width || image->t() != height)
    {
        std::cout << "FAIL: expected the window size " << width << "x" << height << std::endl;
        return 1;
    }

    // Quadrants in screen terms; osg::Image row 0 is the bottom row.
    Counts all, wanted, opposite;
    for (int t = 0; t < height; ++t)
        for (int s = 0; s < width; ++s)
        {
            float rgb[3];
            for (int c = 0; c < 3; ++c)
                if (!osgrt_test::readComponent(*image, s, t, c, rgb[c]))
                {
                    std::cout << "FAIL: unexpected data type " << image->getDataType() << std::endl;
                    return 1;
                }
            const bool pixelTop = t >= height / 2;
            const bool pixelLeft = s < width / 2;
            const bool scene = isScene(rgb);
            const bool clear = isClear(rgb);
            Counts* quadrant = nullptr;
            if (pixelTop == top && pixelLeft == left) quadrant = &wanted;
            if (pixelTop != top && pixelLeft != left) quadrant = &opposite;
            for (Counts* counts : {&all, quadrant})
            {
                if (!counts) continue;
                ++counts->pixels;
                counts->scene += scene;
                counts->clear += clear;
            }
        }

    std::cout << "scene pixels " << all.scene << ", clear-colour pixels " << all.clear << " of "
              << all.pixels << "; scene fraction " << corner << " " << wanted.sceneFraction()
              << ", opposite quadrant " << opposite.sceneFraction() << std::endl;
    // At least 1% of each: the scene was drawn and the frame is a real osgViewer frame.
    if (all.scene * 100 < all.pixels)
    {
        std::cout << "FAIL: (almost) nothing but clear colour: the scene was not drawn"
                  << std::endl;
        ++failures;
    }
    if (all.clear * 100 < all.pixels)
    {
        std::cout << "FAIL: (almost) no clear-colour pixels: not an osgViewer frame" << std::endl;
        ++failures;
    }
    // Upright: the quadrant the scene covers must hold clearly more of it than its opposite.
    if (!(wanted.sceneFraction() > 0.25 && wanted.sceneFraction() > 4.0 * opposite.sceneFraction()))
    {
        std::cout << "FAIL: the scene is not in the " << corner
                  << " quadrant: the image is flipped or wrong" << std::endl;
        ++failures;
    }
    std::cout << (failures ? "screenshot check failed" : "screenshot check passed") << std::endl;
    return failures ? 1 : 0;
}
