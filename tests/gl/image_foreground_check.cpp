// image_foreground_check IMAGE R,G,B [MIN_FRACTION]
//
// Passes when IMAGE holds both the background colour R,G,B (proof that the clear reached the
// buffer) and real foreground, pixels that are neither background nor black (proof that geometry
// was drawn and lit), each on at least MIN_FRACTION of the pixels (default 0.01). A render
// through no-op GL dispatch stubs reads back all black, and fails both.

#include "ImagePixels.h"

#include <osgDB/ReadFile>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace
{

// Two 8-bit steps: survives PNG quantisation, yet tells 0.2 from 0.
const float tolerance = 2.0f / 255.0f;

bool near(const osg::Vec4& a, const osg::Vec3& b)
{
    return std::fabs(a.r() - b.x()) <= tolerance && std::fabs(a.g() - b.y()) <= tolerance &&
           std::fabs(a.b() - b.z()) <= tolerance;
}

} // namespace

int main(int argc, char** argv)
{
    osg::Vec3 background;
    if ((argc != 3 && argc != 4) ||
        std::sscanf(argv[2], "%f,%f,%f", &background.x(), &background.y(), &background.z()) != 3)
    {
        std::cerr << "usage: " << argv[0] << " IMAGE R,G,B [MIN_FRACTION]" << std::endl;
        return 2;
    }
    const double minFraction = argc == 4 ? std::atof(argv[3]) : 0.01;

    osg::ref_ptr<osg::Image> image = osgDB::readRefImageFile(argv[1]);
    if (!image || image->s() <= 0 || image->t() <= 0)
    {
        std::cout << "FAIL: cannot read image '" << argv[1] << "'" << std::endl;
        return 1;
    }

    long backgroundPixels = 0, blackPixels = 0, foregroundPixels = 0;
    for (int t = 0; t < image->t(); ++t)
        for (int s = 0; s < image->s(); ++s)
        {
            const osg::Vec4 pixel = osgrt::test::readPixel(*image, s, t);
            if (near(pixel, background))
                ++backgroundPixels;
            else if (near(pixel, osg::Vec3(0.0f, 0.0f, 0.0f)))
                ++blackPixels;
            else
                ++foregroundPixels;
        }
    const double total = double(image->s()) * image->t();
    std::cout << argv[1] << ": " << image->s() << "x" << image->t() << ", background "
              << backgroundPixels / total << ", black " << blackPixels / total << ", foreground "
              << foregroundPixels / total << " (each needs >= " << minFraction << " but black)"
              << std::endl;

    const bool pass =
        backgroundPixels / total >= minFraction && foregroundPixels / total >= minFraction;
    std::cout << (pass ? "PASS" : "FAIL") << std::endl;
    return pass ? 0 : 1;
}
