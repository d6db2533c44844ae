// osgrt-mirror-measure's arithmetic on images and cameras whose answers are worked out by hand:
//
// - mirrorError over a mask: two 4x1 images differing by 0.1 in R, G, B at the two masked
//   pixels and by 1 elsewhere give RMSE 0.1 and p99 0.1 over the mask.
// - meanFrameChange: three 2x1 frames whose pixel 0 goes 0, 0.2, 0.5 (grey) and whose pixel 1
//   jumps by 1 but is outside the region of frame 1: the mean over the pixel pairs in both
//   regions is (0.2 + 0.3) / 2 = 0.25; and the error sequence GL - reference is constant when
//   both move alike (change 0).
// - panPath: camera i looks along the start direction turned about the eye's up axis by
//   atan(2 i s / (W P00)), with P00 = 1 / (0.26 W / H) by osgviewer's documented defaults (the
//   tangent of the vertical half-angle is 0.26, and the aspect ratio is the window's), i.e. by
//   atan(0.52 i s / H); it turns to the right (the scene slides left), keeps the eye and up.

#include "CollectTestSupport.h"

#include "measure/CameraPath.h"
#include "measure/MirrorMeasures.h"

#include <osg/Group>

#include <cmath>

using namespace osgrt::reference;

namespace
{

FloatImage grey(const std::vector<float>& values)
{
    FloatImage image(int(values.size()), 1, rgbaChannelNames());
    for (std::size_t x = 0; x < values.size(); ++x)
        for (int c = 0; c < 4; ++c)
            image.at(int(x), 0, c) = c == 3 ? 1.0f : values[x];
    return image;
}

void checkError()
{
    const FloatImage gl = grey({0.5f, 0.6f, 1.0f, 0.0f});
    const FloatImage reference = grey({0.4f, 0.7f, 0.0f, 1.0f});
    const FloatImage mask = grey({1.0f, 1.0f, 0.0f, 0.0f});
    const ErrorMetrics metrics = mirrorError(gl, reference, mask);
    CHECK_EQ(metrics.pixels, std::size_t(2));
    CHECK_NEAR(metrics.rmse, 0.1, 1e-6);
    CHECK_NEAR(metrics.p99Abs, 0.1, 1e-6);
}

void checkFrameChange()
{
    const std::vector<FloatImage> frames{grey({0.0f, 0.0f}), grey({0.2f, 1.0f}),
                                         grey({0.5f, 0.0f})};
    const std::vector<FloatImage> regions{grey({1.0f, 1.0f}), grey({1.0f, 0.0f}),
                                          grey({1.0f, 1.0f})};
    const FrameChange change = meanFrameChange(frames, regions);
    CHECK_EQ(change.pixelPairs, std::size_t(2));
    CHECK_NEAR(change.meanChange, 0.25, 1e-6);

    const std::vector<FloatImage> moved{grey({0.1f, 0.1f}), grey({0.3f, 1.1f}), grey({0.6f, 0.1f})};
    std::vector<FloatImage> errors;
    for (std::size_t i = 0; i < frames.size(); ++i)
        errors.push_back(differenceImage(moved[i], frames[i]));
    CHECK_NEAR(meanFrameChange(errors, regions).meanChange, 0.0, 1e-6);
}

void checkPanPath()
{
    const int width = 160, height = 120;
    osg::ref_ptr<osg::Group> scene = new osg::Group;
    CameraRequest request;
    request.home = false;
    request.width = width;
    request.height = height;
    request.eye = osg::Vec3d(1, 2, 3);
    request.center = osg::Vec3d(1, 7, 3);
    request.up = osg::Vec3d(0, 0, 1);
    ViewerCamera camera;
    std::string error;
    CHECK(ViewerCamera::create(*scene, request, camera, error));
    const double step = 0.25;
    const std::vector<LookAt> path = panPath(camera, 5.0, 16, step);
    CHECK_EQ(path.size(), std::size_t(16));
    for (int i = 0; i < int(path.size()); ++i)
    {
        CHECK_NEAR((path[i].eye - request.eye).length(), 0.0, 1e-12);
        CHECK_NEAR((path[i].up - request.up).length(), 0.0, 1e-12);
        const double angle = std::atan(0.52 * i * step / height);
        // Looking along +y with z up, turning right goes towards +x.
        const osg::Vec3d expected =
            request.eye + osg::Vec3d(std::sin(angle), std::cos(angle), 0.0) * 5.0;
        // 0.26 and 0.5 are floats in osg::DisplaySettings: 1e-7 is 1e-4 of one frame's turn.
        CHECK_NEAR((path[i].center - expected).length(), 0.0, 1e-7);
    }
}

} // namespace

int main()
{
    checkError();
    checkFrameChange();
    checkPanPath();
    return osgrt_test::finishChecks("mirror_measures_known_values");
}
