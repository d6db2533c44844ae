// A finely tessellated smooth sphere lit only by osgviewer's headlight, seen head on: at a
// pixel whose ray meets the true sphere at P the normal is n = (P - centre) / r, and with the
// headlight (eye-space (0,0,1,0): L = the direction to the eye) and the non-local viewer,
// h = L, so GL 2.1 spec 2.14.1 reduces to
//   c = a * 0.1 + (n . L) d * 0.8 + (n . L)^s * s * 1     (light ambient 0, diffuse 0.8,
//                                                          specular 1, LightModel ambient 0.1),
// clamped to 1 (GL clamps the lit colour).
// The reference intersects the flat facets and interpolates vertex normals; with 256 x 128
// facets their deviation from the true sphere is below 1e-4 radians, hence the tolerance.

#include "ReferenceChecks.h"
#include "SceneBuilding.h"

#include <algorithm>
#include <cmath>

namespace
{

const osg::Vec4 diffuse(0.7f, 0.6f, 0.5f, 1.0f); // makeMaterial: ambient = diffuse
const osg::Vec4 specular(0.4f, 0.4f, 0.4f, 1.0f);
const float shininess = 16.0f;
const double radius = 1.0;

} // namespace

int main()
{
    osg::ref_ptr<osg::Group> root = new osg::Group;
    root->addChild(osgrt::scenes::makeObject(
        "sphere", osgrt::scenes::makeSphere(osg::Vec3(0, 0, 0), float(radius), 256, 128).get(),
        osgrt::scenes::makeMaterial(diffuse, specular, shininess).get()));

    const osg::Vec3d eye(0.0, -6.0, 0.0);
    const osgrt::reference::CameraRequest request =
        osgrt_test::lookAt(eye, osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1), 61, 61);
    const osgrt_test::InProcessRender render = osgrt_test::renderInProcess(*root, request, 0);
    CHECK_EQ(render.collected.lights.size(), std::size_t(1)); // the headlight alone

    const osg::Vec3d towardsLight(0.0, -1.0, 0.0);
    // The sphere covers about 11 pixels of radius here; stay inside 0.8 of it.
    const int offsets[][2] = {{0, 0}, {3, 0}, {0, -4}, {-6, 2}, {5, 5}, {-2, -8}, {8, 0}};
    for (const auto& offset : offsets)
    {
        const int x = 30 + offset[0], row = 30 + offset[1];
        const osg::Vec3d d = osgrt_test::handRayDirection(request, x, row);
        // |eye + t d|^2 = r^2: the nearer root of t^2 + 2 (eye . d) t + |eye|^2 - r^2 = 0.
        const double b = eye * d, c = eye * eye - radius * radius;
        const double t = -b - std::sqrt(b * b - c);
        const osg::Vec3d normal = (eye + d * t) / radius;
        const double nDotL = normal * towardsLight;
        CHECK(nDotL > 0.3);

        osg::Vec4d expected;
        for (int k = 0; k < 3; ++k)
            expected[k] = std::min(1.0, diffuse[k] * 0.1 + nDotL * diffuse[k] * 0.8 +
                                            std::pow(nDotL, double(shininess)) * specular[k]);
        expected[3] = 1.0;
        CHECK_COLOUR(osgrt_test::pixel(render.images.colour, x, row), expected, 2e-3);
    }
    CHECK_COLOUR(osgrt_test::pixel(render.images.colour, 2, 2), osgrt_test::clearColour, 0.0);
    return osgrt_test::finishChecks("lit_sphere_matches_analytic_normals");
}
