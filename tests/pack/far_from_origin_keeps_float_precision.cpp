// Positions are rebased on the scene's centre in double before the float conversion, so the
// mixed scene moved 1e6 units away packs the same float positions (to within rounding of the
// double subtraction's result) as the scene at the origin, where converting world
// coordinates to float directly would be off by up to 1/32 unit (float spacing at 1e6 is 1/16).

#include "CollectTestSupport.h"
#include "PackTestScene.h"
#include "SceneLayoutDecoder.h"

#include <pack/ScenePacker.h>

#include <algorithm>
#include <cmath>

namespace
{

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
    const osg::Vec3d offset(1e6, -1e6, 1e6 + 0.5);
    const osgrt::CollectedScene nearScene = osgrt_test::makeMixedScene();
    const osgrt::CollectedScene farScene = osgrt_test::makeMixedScene(offset);
    osgrt::PackedScene nearPacked, farPacked;
    if (!pack(nearScene, nearPacked) || !pack(farScene, farPacked))
        return osgrt_test::finishChecks("far_from_origin_keeps_float_precision");

    CHECK_NEAR(farPacked.origin - nearPacked.origin, offset, 1e-9);

    const osgrt_test::SceneLayoutDecoder nearDecoder(nearPacked), farDecoder(farPacked);
    double worstRebased = 0.0, worstDirect = 0.0, largest = 0.0;
    int triangle = 0;
    for (const osgrt::CollectedDrawable& drawable : farScene.drawables)
        for (std::size_t t = 0; t < drawable.triangleCount(); ++t, ++triangle)
            for (int v = 0; v < 3; ++v)
            {
                const osg::Vec3 nearP = nearDecoder.position(triangle, v);
                const osg::Vec3 farP = farDecoder.position(triangle, v);
                const osg::Vec3d world = drawable.positions[3 * t + v];
                for (int c = 0; c < 3; ++c)
                {
                    largest = std::max(largest, double(std::fabs(nearP[c])));
                    worstRebased = std::max(worstRebased, double(std::fabs(farP[c] - nearP[c])));
                    // What float(world) would lose: its error against the exact world value.
                    worstDirect =
                        std::max(worstDirect, std::fabs(double(float(world[c])) - world[c]));
                }
            }
    // Rebased: the two packings differ by at most an ulp of the largest rebased coordinate (the
    // double subtraction leaves ~1e-10 of difference, which the float rounding can tip).
    const double ulp = std::ldexp(1.0, std::ilogb(largest) - 23);
    std::cout << "largest rebased coordinate " << largest << ", rebased difference " << worstRebased
              << " (ulp " << ulp << "), direct float error " << worstDirect << std::endl;
    CHECK(worstRebased <= ulp);
    // And the comparison means something: direct conversion is thousands of times worse.
    CHECK(worstDirect > 1000.0 * ulp);

    // Bounding-sphere centres and the world spot light move with the scene too.
    for (int d = 0; d < nearPacked.drawableCount; ++d)
        CHECK_NEAR(osg::Vec3d(farDecoder.drawable(d).boundCentre),
                   osg::Vec3d(nearDecoder.drawable(d).boundCentre), ulp);
    const osg::Vec4 nearSpot = nearDecoder.light(1).position,
                    farSpot = farDecoder.light(1).position;
    CHECK_NEAR(farSpot, nearSpot, ulp);
    // The eye-relative headlight is not rebased.
    CHECK_NEAR(farDecoder.light(0).position, osg::Vec4(0, 0, 1, 0), 0.0);
    return osgrt_test::finishChecks("far_from_origin_keeps_float_precision");
}
