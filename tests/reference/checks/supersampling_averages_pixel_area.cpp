// osgrt-reference --spp: the box filter, the sub-pixel pattern and the interior mask, against
// values worked out by hand.
//
// 1. The pattern: N = n x n offsets in [0,1)^2, one in each stratum, the same on every call,
//    different from pixel to pixel; N = 1 is the pixel centre.
// 2. Coverage: an unlit square of colour q seen head-on from (0,0,5) against the clear colour c.
//    Its edge x = 0.5 lies, by osgviewer's documented defaults (tan of the vertical half-angle
//    0.26, aspect 1), at x_ndc = (0.5 / 5) / 0.26, i.e. at image column e = (x_ndc + 1) W / 2.
//    A pixel cut by that vertical edge must be the area average a q + (1 - a) c, a = e - column,
//    within 1/8 of |q - c| (one stratum column is cut: at most one sample in each of the 8
//    stratum rows falls on the wrong side); pixels wholly inside or outside equal q or c.
// 3. Interior: a mirror (k, unlit m) in z = 0 reflects towards two unlit walls in y = 3, split at
//    x = 0 (left l, right r). From eye (0,-5,5) the reflected ray of mirror point (x, y, 0) meets
//    the wall at x (8 / (y + 5)), so the split shows down the mirror's centre column. Pixels
//    wholly on the mirror and away from that column are interior and exactly (1 - k) m + k l
//    (or r); the centre column is not interior (its sub-samples reflect to both walls) and lies
//    between the two; pixels on the mirror's rim, whose colour mixes the mirror's with the clear
//    colour, are not interior either. The images other than the colour describe the pixel-centre
//    ray, as at 1 spp.

#include "ReferenceChecks.h"
#include "SceneBuilding.h"
#include "TestScenes.h"

#include "tracer/SubPixelPattern.h"

#include <cmath>
#include <set>
#include <utility>

namespace
{

using osgrt::reference::SubPixelPattern;

void checkPattern()
{
    CHECK(SubPixelPattern::isValidCount(1) && SubPixelPattern::isValidCount(64) &&
          SubPixelPattern::isValidCount(1024));
    CHECK(!SubPixelPattern::isValidCount(0) && !SubPixelPattern::isValidCount(2) &&
          !SubPixelPattern::isValidCount(63) && !SubPixelPattern::isValidCount(1089));
    const SubPixelPattern centre(1);
    CHECK(centre.count() == 1 && centre.offset(3, 7, 0) == osg::Vec2d(0.5, 0.5));

    const SubPixelPattern pattern(64);
    CHECK(pattern.count() == 64);
    for (int row = 0; row < 5; ++row)
        for (int x = 0; x < 5; ++x)
        {
            std::set<std::pair<int, int>> strata;
            for (int s = 0; s < 64; ++s)
            {
                const osg::Vec2d o = pattern.offset(x, row, s);
                CHECK(o.x() >= 0.0 && o.x() < 1.0 && o.y() >= 0.0 && o.y() < 1.0);
                CHECK(int(o.x() * 8) == s % 8 && int(o.y() * 8) == s / 8);
                strata.insert({int(o.x() * 8), int(o.y() * 8)});
                CHECK(o == pattern.offset(x, row, s));
            }
            CHECK(strata.size() == 64);
        }
    CHECK(pattern.offset(0, 0, 5) != pattern.offset(1, 0, 5));
    CHECK(pattern.offset(0, 0, 5) != pattern.offset(0, 1, 5));
}

void checkCoverage()
{
    const int size = 41;
    const osg::Vec4 square(0.9f, 0.6f, 0.1f, 1.0f);
    osg::ref_ptr<osg::Group> scene = new osg::Group;
    scene->addChild(osgrt_test::makeUnlitObject(
        "square",
        osgrt::scenes::makeQuad(osg::Vec3(-0.5f, -0.5f, 0), osg::Vec3(1, 0, 0), osg::Vec3(0, 1, 0))
            .get(),
        square));
    const osgrt::reference::CameraRequest request = osgrt_test::lookAt(
        osg::Vec3d(0, 0, 5), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 1, 0), size, size);
    const osgrt_test::InProcessRender one = osgrt_test::renderInProcess(*scene, request, 0, 1);
    const osgrt_test::InProcessRender many = osgrt_test::renderInProcess(*scene, request, 0, 64);

    const double edge = ((0.5 / 5.0) / 0.26 + 1.0) * size / 2.0; // 28.38...
    const int cut = int(std::floor(edge));
    const double covered = edge - cut;
    CHECK(covered > 0.2 && covered < 0.8);
    const osg::Vec4d q(square), c(osgrt_test::clearColour);
    for (int row = 18; row <= 22; ++row)
    {
        CHECK_COLOUR(osgrt_test::pixel(many.images.colour, cut - 1, row), q, 1e-7);
        CHECK_COLOUR(osgrt_test::pixel(many.images.colour, cut + 1, row), c, 1e-7);
        const osg::Vec4d expected = q * covered + c * (1.0 - covered);
        const osg::Vec4d got = osgrt_test::pixel(many.images.colour, cut, row);
        for (int channel = 0; channel < 3; ++channel)
            CHECK(std::abs(got[channel] - expected[channel]) <=
                  std::abs(q[channel] - c[channel]) / 8.0 + 1e-7);
        // One sample per pixel: the centre, which lies inside (covered > 1/2) or outside.
        CHECK_COLOUR(osgrt_test::pixel(one.images.colour, cut, row), covered > 0.5 ? q : c, 1e-7);
    }
}

void checkInterior()
{
    const int size = 41;
    const float k = 0.6f;
    const osg::Vec4 m(0.2f, 0.3f, 0.1f, 1.0f), left(0.9f, 0.5f, 0.1f, 1.0f),
        right(0.1f, 0.4f, 0.8f, 1.0f);
    osg::ref_ptr<osg::Group> scene = new osg::Group;
    osg::ref_ptr<osg::Geode> mirror = osgrt_test::makeUnlitObject(
        "mirror",
        osgrt::scenes::makeQuad(osg::Vec3(-2, -2, 0), osg::Vec3(4, 0, 0), osg::Vec3(0, 4, 0)).get(),
        m);
    osgrt::scenes::setReflectionCoefficient(*mirror, k);
    scene->addChild(mirror);
    scene->addChild(osgrt_test::makeUnlitObject(
        "left wall",
        osgrt::scenes::makeQuad(osg::Vec3(-10, 3, 0), osg::Vec3(10, 0, 0), osg::Vec3(0, 0, 20))
            .get(),
        left));
    scene->addChild(osgrt_test::makeUnlitObject(
        "right wall",
        osgrt::scenes::makeQuad(osg::Vec3(0, 3, 0), osg::Vec3(10, 0, 0), osg::Vec3(0, 0, 20)).get(),
        right));
    const osgrt::reference::CameraRequest request = osgrt_test::lookAt(
        osg::Vec3d(0, -5, 5), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1), size, size);
    const osgrt_test::InProcessRender one = osgrt_test::renderInProcess(*scene, request, 1, 1);
    const osgrt_test::InProcessRender many = osgrt_test::renderInProcess(*scene, request, 1, 64);
    const auto& images = many.images;

    auto blend = [k, m](const osg::Vec4& wall)
    {
        osg::Vec4d colour = osg::Vec4d(m) * (1.0 - k) + osg::Vec4d(wall) * k;
        colour[3] = k * k + (1.0 - k);
        return colour;
    };
    auto onMirror = [&](int x, int row) { return images.reflectiveMask.at(x, row, 0) == 1.0f; };
    int interior = 0, centreColumn = 0, rim = 0;
    for (int row = 0; row < size; ++row)
        for (int x = 0; x < size; ++x)
        {
            // Diagnostics describe the pixel centre, as without supersampling.
            for (int channel = 0; channel < 3; ++channel)
                CHECK(images.firstHit.at(x, row, channel) ==
                      one.images.firstHit.at(x, row, channel));
            CHECK(images.reflectiveMask.at(x, row, 0) == one.images.reflectiveMask.at(x, row, 0));
            const bool isInterior = images.interiorMask.at(x, row, 0) == 1.0f;
            if (isInterior)
            {
                ++interior;
                CHECK(onMirror(x, row) && x != size / 2);
                CHECK_COLOUR(osgrt_test::pixel(images.colour, x, row),
                             blend(x < size / 2 ? left : right), 1e-6);
            }
            // A pixel whose colour is none of the pure ones mixes sub-samples that saw different
            // surfaces: it must not be interior. Off the centre column these are the rim's.
            const osg::Vec4d colour = osgrt_test::pixel(images.colour, x, row);
            const bool mixed = !osgrt_test::nearColour(colour, blend(left), 1e-6) &&
                               !osgrt_test::nearColour(colour, blend(right), 1e-6) &&
                               !osgrt_test::nearColour(colour, osgrt_test::clearColour, 1e-6);
            if (mixed && x != size / 2)
            {
                ++rim;
                CHECK(!isInterior);
            }
            if (!onMirror(x, row)) continue;
            const bool wholly = x > 0 && row > 0 && x < size - 1 && row < size - 1 &&
                                onMirror(x - 1, row) && onMirror(x + 1, row) &&
                                onMirror(x, row - 1) && onMirror(x, row + 1);
            if (!wholly) continue;
            if (x == size / 2)
            {
                ++centreColumn;
                CHECK(!isInterior);
                const double red = osgrt_test::pixel(images.colour, x, row)[0];
                CHECK(red < blend(left)[0] - 0.01 && red > blend(right)[0] + 0.01);
            }
            else if (x == size / 2 - 2 || x == size / 2 + 2)
                CHECK(isInterior);
        }
    CHECK(interior > 200 && centreColumn > 10 && rim > 20);
}

} // namespace

int main()
{
    checkPattern();
    checkCoverage();
    checkInterior();
    return osgrt_test::finishChecks("supersampling_averages_pixel_area");
}
