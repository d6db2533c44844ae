// Two parallel mirrors facing each other, A (unlit red, z = 0) and B (unlit blue, z = 10),
// both with coefficient k; the eye sits between them looking straight at A. The centre pixel's
// ray (the image has odd size, so it is the view axis) bounces A, B, A, ... along the axis.
// With maxDepth = N the trace of docs/shading-model.md section 5 unrolls to
//   c_N = sum_{i=0}^{N-1} (1 - k) k^i L_i + k^N L_N,   L_i = red for even i, blue for odd i,
// so, with closed-form geometric sums (computed here independently of the recursion):
//   red  = (1 - k) (1 - k^(2 ceil(N/2))) / (1 - k^2)     + [N even] k^N
//   blue = (1 - k) k (1 - k^(2 floor(N/2))) / (1 - k^2)  + [N odd]  k^N
// and red + blue = 1 for every N, tending to red = 1 / (1 + k).

#include "ReferenceChecks.h"
#include "SceneBuilding.h"
#include "TestScenes.h"

#include <cmath>

namespace
{

osg::ref_ptr<osg::Group> makeScene(float k)
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Geode> a = osgrt_test::makeUnlitObject(
        "A",
        osgrt::scenes::makeQuad(osg::Vec3(-50, -50, 0), osg::Vec3(100, 0, 0), osg::Vec3(0, 100, 0))
            .get(),
        osg::Vec4(1, 0, 0, 1));
    // (0,100,0) x (100,0,0) points along -z: B faces A.
    osg::ref_ptr<osg::Geode> b = osgrt_test::makeUnlitObject(
        "B",
        osgrt::scenes::makeQuad(osg::Vec3(-50, -50, 10), osg::Vec3(0, 100, 0), osg::Vec3(100, 0, 0))
            .get(),
        osg::Vec4(0, 0, 1, 1));
    osgrt::scenes::setReflectionCoefficient(*a, k);
    osgrt::scenes::setReflectionCoefficient(*b, k);
    root->addChild(a);
    root->addChild(b);
    return root;
}

} // namespace

int main()
{
    const osgrt::reference::CameraRequest request =
        osgrt_test::lookAt(osg::Vec3d(0, 0, 5), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 1, 0), 33, 33);
    for (float storedK : {0.5f, 0.8f})
    {
        osg::ref_ptr<osg::Group> scene = makeScene(storedK);
        const double k = storedK;
        for (int n : {0, 1, 2, 3, 4, 7, 12})
        {
            const int evens = (n + 1) / 2, odds = n / 2;
            const double red = (1.0 - k) * (1.0 - std::pow(k, 2 * evens)) / (1.0 - k * k) +
                               (n % 2 == 0 ? std::pow(k, n) : 0.0);
            const double blue = (1.0 - k) * k * (1.0 - std::pow(k, 2 * odds)) / (1.0 - k * k) +
                                (n % 2 == 1 ? std::pow(k, n) : 0.0);
            const osgrt_test::InProcessRender render =
                osgrt_test::renderInProcess(*scene, request, n);
            const osg::Vec4d centre = osgrt_test::pixel(render.images.colour, 16, 16);
            const osg::Vec4d expected(red, 0.0, blue, n == 0 ? 1.0 : k * k + (1.0 - k));
            CHECK_COLOUR(centre, expected, 1e-6);
            if (!osgrt_test::nearColour(centre, expected, 1e-6))
                std::cerr << "  (k = " << k << ", depth " << n << ")" << std::endl;
        }
    }
    return osgrt_test::finishChecks("facing_mirrors_sum_geometric_series");
}
