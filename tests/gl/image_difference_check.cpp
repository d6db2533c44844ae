// image_difference_check EXPECTED ACTUAL TOLERANCE
//
// Passes when both images have the same size and no colour channel of any pixel differs by
// more than TOLERANCE. Alpha is ignored: a window's framebuffer may have none.

#include "ImagePixels.h"

#include <osgDB/ReadFile>

#include <cmath>
#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
    if (argc != 4)
    {
        std::cerr << "usage: " << argv[0] << " EXPECTED ACTUAL TOLERANCE" << std::endl;
        return 2;
    }
    const float tolerance = float(std::atof(argv[3]));
    osg::ref_ptr<osg::Image> expected = osgDB::readRefImageFile(argv[1]);
    osg::ref_ptr<osg::Image> actual = osgDB::readRefImageFile(argv[2]);
    if (!expected || !actual)
    {
        std::cout << "FAIL: cannot read '" << (expected ? argv[2] : argv[1]) << "'" << std::endl;
        return 1;
    }
    if (expected->s() != actual->s() || expected->t() != actual->t())
    {
        std::cout << "FAIL: sizes differ: " << expected->s() << "x" << expected->t() << " and "
                  << actual->s() << "x" << actual->t() << std::endl;
        return 1;
    }

    float worst = 0.0f;
    int worstS = 0, worstT = 0;
    long beyond = 0;
    for (int t = 0; t < expected->t(); ++t)
        for (int s = 0; s < expected->s(); ++s)
        {
            const osg::Vec4 a = osgrt::test::readPixel(*expected, s, t);
            const osg::Vec4 b = osgrt::test::readPixel(*actual, s, t);
            float difference = 0.0f;
            for (int c = 0; c < 3; ++c)
            {
                const float d = std::fabs(a[c] - b[c]);
                difference = std::isnan(d) ? INFINITY : std::max(difference, d);
            }
            if (difference > tolerance) ++beyond;
            if (difference > worst)
            {
                worst = difference;
                worstS = s;
                worstT = t;
            }
        }
    std::cout << expected->s() << "x" << expected->t() << " ("
              << osgrt::test::dataTypeName(expected->getDataType()) << " vs "
              << osgrt::test::dataTypeName(actual->getDataType()) << "): worst channel difference "
              << worst << " at (" << worstS << "," << worstT << "), " << beyond
              << " pixels beyond tolerance " << tolerance << std::endl;
    const bool pass = beyond == 0;
    std::cout << (pass ? "PASS" : "FAIL") << std::endl;
    return pass ? 0 : 1;
}
